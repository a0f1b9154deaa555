//! The world's steps with the parts of its Nucleus in other processes (`play --serve --delegate
//! legion/Name --parts N`; the protocol is `crate::bus_parts`, the model `nucleus::nucleus` parts).
//!
//! After the start-up and after each frame's tick (and whenever the world's tabulae instanced a
//! delegated tabula), the delegated instancings go to the parts with the tick and the ultranaut's
//! eye, and what the parts publish is taken into the world's own scene and recorded as remote
//! input, so that `replay` of the world's log repeats it without the parts. A part lost at a step
//! has its nodes removed and its cellulae given to the parts left, which host them anew (their
//! tabulae start again from their constructors); with no part left they are marked unavailable
//! (their stand-ins hidden). Either is recorded where it happened, and the world goes on.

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
    take(session, frame, step, emit)
}

/// Takes what one step brought (module doc); a part lost then has its cellulae given to the
/// parts left, or marked unavailable when none is left.
fn take(
    session: &mut Session,
    frame: Option<u64>,
    step: crate::bus_parts::PartsStep,
    emit: &mut dyn FnMut(Address, Address, Message) -> Result<()>,
) -> Result<()> {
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
        let left = session.link.as_ref().map_or(0, |l| l.live_parts());
        // With parts left, the subtrees are hosted anew (the mark names none unavailable);
        // without, the mark names them, and replay hides their stand-ins as playback did.
        let rehost = left > 0 && !instances.is_empty();
        let n = instances.len();
        if rehost {
            eprintln!(
                "{when}: Nucleus part {part} stopped answering; its {n} cellula subtrees go to the {left} parts left (starting again from their constructors)"
            );
        } else {
            eprintln!(
                "{when}: Nucleus part {part} stopped answering; its {n} cellula subtrees are marked unavailable"
            );
        }
        let unavailable = if rehost {
            Vec::new()
        } else {
            instances.clone()
        };
        emit(
            NUCLEUS,
            NUCLEUS,
            Message::Session(Box::new(SessionMark::PartLost {
                part,
                instances: unavailable,
            })),
        )?;
        if rehost {
            remove_nodes_of(session, part, &instances, emit)?;
            let again = match session.link.as_mut() {
                Some(link) => link.reassign(&instances)?,
                None => None,
            };
            if let Some(again) = again {
                take(session, frame, again, emit)?;
            }
        } else {
            session.nucleus.mark_unavailable(&instances)?;
            let produced = session.nucleus.drain_outputs();
            record_outputs(emit, &produced)?;
            session.apply(frame, &produced)?;
        }
    }
    Ok(())
}

/// Deletes what lost part `part` made under the stand-ins of `instances` (the nodes hanging
/// from them), for the watchers and in the world's scene; recorded as the part's own messages
/// (inputs), so that replay deletes them too.
fn remove_nodes_of(
    session: &mut Session,
    part: u16,
    instances: &[ermes::InstanceId],
    emit: &mut dyn FnMut(Address, Address, Message) -> Result<()>,
) -> Result<()> {
    let stand_ins: Vec<ermes::NodeId> = session
        .nucleus
        .delegations()
        .iter()
        .filter(|d| instances.contains(&d.instance))
        .map(|d| d.stand_in)
        .collect();
    let doomed: Vec<ermes::NodeId> = stand_ins
        .iter()
        .filter_map(|s| session.scene.node(*s))
        .flat_map(|n| n.children().to_vec())
        .collect();
    let from = crate::bus_parts::part_address(part);
    for id in doomed {
        let msg = ermes::SgMessage::DeleteSgNode { id };
        emit(from, SPECUS, Message::Sg(msg.clone()))?;
        session
            .scene
            .apply(&msg)
            .with_context(|| format!("removing lost part {part}'s {id}"))?;
        if let Some(link) = session.link.as_mut() {
            link.mark(Message::Sg(msg))?;
        }
    }
    Ok(())
}
