//! A served world's visitors, between two frames: what came on the bus since the last frame
//! ([`crate::bus_link::WorldRequest`]) is carried out on the Nucleus, recorded where it happened
//! (so `replay` repeats it) and published like every other scene-graph change.
//!
//! In the order it came: a visitor's input goes to its avatar alone ([`nucleus::Nucleus::input_to`]);
//! a visitor that leaves has its avatar deleted; a joiner asking for an avatar becomes the next
//! visitor — the Nucleus runs `_visitor_` ([`nucleus::Nucleus::visit`]) and its avatar's
//! subject is listened on — and then every joiner gets the session so far, which holds its
//! avatar's making, with the avatar and its camera named in the answer.

use anyhow::{Context, Result};
use ermes::{Address, Avatar, Message, SessionMark};

use crate::bus_link::WorldRequest;
use crate::session::{NUCLEUS, Session, record_outputs};

/// Carries out what the visitors of a served world asked for since the last frame (module doc),
/// before frame `frame`'s tick mark goes out; `emit` records.
pub fn serve_visitors(
    session: &mut Session,
    frame: u64,
    emit: &mut dyn FnMut(Address, Address, Message) -> Result<()>,
) -> Result<()> {
    let Some(link) = session.link.as_mut().filter(|l| l.serving()) else {
        return Ok(());
    };
    link.pace(frame);
    let requests = link.requests()?;
    for request in requests {
        match request {
            WorldRequest::Input { avatar, input } => {
                let to = Address::Tabula(avatar.tabula);
                emit(to, to, Message::Input(Box::new(input.clone())))?;
                session
                    .nucleus
                    .input_to(avatar.tabula, input)
                    .with_context(|| {
                        format!("frame {frame}: visitor {}'s input", avatar.visitor)
                    })?;
                publish(session, frame, emit)?;
            }
            WorldRequest::Leave { avatar } => {
                let visitor = avatar.visitor;
                emit(NUCLEUS, NUCLEUS, mark(SessionMark::Leave { visitor }))?;
                session
                    .nucleus
                    .leave(visitor)
                    .with_context(|| format!("frame {frame}: visitor {visitor} leaving"))?;
                publish(session, frame, emit)?;
                if let Some(link) = session.link.as_mut() {
                    link.farewell(avatar);
                }
            }
            WorldRequest::Join { reply, visitor } => {
                let here =
                    |s: &Session, n: &str| s.link.as_ref().is_some_and(|l| l.visitor_here(n));
                let avatar = match visitor {
                    Some(name) if here(session, &name) => {
                        eprintln!("visitor {name} is already here: joined without another avatar");
                        None
                    }
                    Some(name) => visit(session, frame, name, emit)?,
                    None => None,
                };
                if let Some(link) = session.link.as_mut() {
                    link.answer_join(&reply, avatar, &session.scene)?;
                }
            }
        }
    }
    Ok(())
}

/// Receives the next visitor, `name`: its number, `_visitor_`, and its input taken from now on.
fn visit(
    session: &mut Session,
    frame: u64,
    name: String,
    emit: &mut dyn FnMut(Address, Address, Message) -> Result<()>,
) -> Result<Option<Avatar>> {
    let Some(link) = session.link.as_mut() else {
        return Ok(None);
    };
    let visitor = link.next_visitor();
    emit(NUCLEUS, NUCLEUS, mark(SessionMark::Visit { visitor }))?;
    let made = session
        .nucleus
        .visit(visitor)
        .with_context(|| format!("frame {frame}: receiving visitor {visitor}"))?;
    publish(session, frame, emit)?;
    let Some(made) = made else {
        eprintln!("visitor {visitor}: this world makes no avatars (no tabula has _visitor_)");
        return Ok(None);
    };
    let avatar = Avatar {
        visitor,
        tabula: made.tabula,
        camera: made.camera,
    };
    eprintln!("visitor {visitor} ({name}) arrived at frame {frame}");
    if let Some(link) = session.link.as_mut() {
        link.welcome(avatar, name);
    }
    Ok(Some(avatar))
}

/// Records and publishes what the Nucleus produced.
fn publish(
    session: &mut Session,
    frame: u64,
    emit: &mut dyn FnMut(Address, Address, Message) -> Result<()>,
) -> Result<()> {
    let produced = session.nucleus.drain_outputs();
    record_outputs(emit, &produced)?;
    session.apply(Some(frame), &produced)
}

fn mark(m: SessionMark) -> Message {
    Message::Session(Box::new(m))
}
