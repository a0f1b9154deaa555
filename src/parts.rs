//! The world's steps with the parts of its Nucleus in other processes (`play --serve --delegate
//! legion/Name --parts N`; the protocol is `crate::bus_parts`, the model `nucleus::nucleus` parts).
//!
//! After the start-up and after each frame's tick (and whenever the world's tabulae instanced a
//! delegated tabula), the delegated instancings go to the parts with the tick and the ultranaut's
//! eye, and what the parts publish is taken into the world's own scene and recorded as remote
//! input, so that `replay` of the world's log repeats it without the parts. A part lost at a step
//! has its cellulae marked unavailable (their stand-ins hidden), recorded where it happened, and
//! the world goes on without it.

use anyhow::{Context, Result};
use ermes::{Address, Message, SessionMark, Tick};

use crate::session::{NUCLEUS, SPECUS, Session, record_outputs};

/// One step with the parts (module doc): at `frame` (`None`: the start-up), with the parts' tick
/// of `tick`. Without parts, or with nothing to send and no tick, nothing happens.
pub fn step(
    session: &mut Session,
    frame: Option<u64>,
    tick: Option<Tick>,
    emit: &mut dyn FnMut(Address, Address, Message) -> Result<()>,
) -> Result<()> {
    let hosts = session.nucleus.take_delegations();
    let mail = session.nucleus.take_mail_out();
    if hosts.is_empty() && mail.is_empty() && tick.is_none() && frame.is_some() {
        return Ok(());
    }
    let eye = session.nucleus.ultranaut_eye();
    let Some(link) = session.link.as_mut() else {
        return Ok(());
    };
    let Some(step) = link.parts_step(hosts, mail, tick.map(|t| (t, eye)))? else {
        return Ok(());
    };
    let when = frame.map_or_else(|| "start-up".to_string(), |f| format!("frame {f}"));
    for e in &step.envelopes {
        if let Message::Sg(m) = &e.body {
            emit(e.from, SPECUS, e.body.clone())?;
            session
                .scene
                .apply(m)
                .with_context(|| format!("{when}: {}'s Ermes message #{}", e.from, e.seq))?;
        }
    }
    for (from, to, kind, value) in step.mail {
        let body = ermes::PartMessage::Mail {
            from,
            to,
            kind,
            value,
        };
        emit(NUCLEUS, NUCLEUS, Message::Part(Box::new(body)))?;
        session
            .nucleus
            .post_mail((from, to, kind, value))
            .with_context(|| {
                format!("{when}: a tabula message from tabula#{from} to tabula#{to}")
            })?;
        let produced = session.nucleus.drain_outputs();
        record_outputs(emit, &produced)?;
        session.apply(frame, &produced)?;
    }
    for (part, instances) in step.lost {
        eprintln!(
            "{when}: Nucleus part {part} stopped answering; its {} cellula subtrees are marked unavailable",
            instances.len()
        );
        emit(
            NUCLEUS,
            NUCLEUS,
            Message::Session(Box::new(SessionMark::PartLost {
                part,
                instances: instances.clone(),
            })),
        )?;
        session.nucleus.mark_unavailable(&instances)?;
        let produced = session.nucleus.drain_outputs();
        record_outputs(emit, &produced)?;
        session.apply(frame, &produced)?;
    }
    Ok(())
}
