//! A served world's door for visitors with avatars, on the NATS server: each visitor has subjects
//! of its own name (`ermes.v<version>.visitor.<name>.join` and `.input`,
//! [`ermes::nats::NatsBus::visitor_subject`]), so a server whose permissions let each user publish
//! only on its own name's subjects makes the name authentic: the world takes who sent a join or an
//! input from the subject it came on, and a visitor cannot move another's avatar. What comes on a
//! visitor's input subject goes to that visitor's avatar alone; anything else there (a name
//! without an avatar, a message that is not input or that visitor's leaving) is counted, never
//! acted on.

use std::time::Duration;

use anyhow::{Context, Result};
use ermes::nats::{NatsBus, NatsInbox};
use ermes::{Address, Avatar, Message, SessionMark};

use crate::bus_link::WorldRequest;
use crate::session::NUCLEUS;

/// The visitors' subjects and who is here.
#[derive(Debug)]
pub struct VisitorDoor {
    joins: NatsInbox,
    inputs: NatsInbox,
    /// The visitors here: their avatars and names.
    here: Vec<(Avatar, String)>,
    /// Packets on visitors' subjects that were not acted on.
    pub ignored: u64,
}

impl VisitorDoor {
    /// Subscribes every visitor's join and input subjects.
    pub fn open(bus: &NatsBus) -> Result<VisitorDoor> {
        let url = bus.url().to_string();
        let what = || format!("--bus {url}: subscribing the visitors' subjects");
        let joins = bus
            .subscribe_pattern(&bus.visitor_subject("*", "join")?, NUCLEUS)
            .with_context(what)?;
        let inputs = bus
            .subscribe_pattern(&bus.visitor_subject("*", "input")?, NUCLEUS)
            .with_context(what)?;
        Ok(VisitorDoor {
            joins,
            inputs,
            here: Vec::new(),
            ignored: 0,
        })
    }

    /// What came since the last call: joins with an avatar, then inputs and leavings.
    pub fn take(&mut self, bus: &NatsBus, out: &mut Vec<WorldRequest>) -> Result<()> {
        while let Some(incoming) = bus.recv(&mut self.joins, Duration::ZERO)? {
            let name = bus.visitor_of(&incoming.subject);
            match (incoming.reply, &incoming.envelope.body, name) {
                (Some(reply), Message::Session(mark), Some(name))
                    if matches!(**mark, SessionMark::Join { .. }) =>
                {
                    out.push(WorldRequest::Join {
                        reply,
                        visitor: Some(name),
                    });
                }
                _ => self.ignored += 1,
            }
        }
        while let Some(incoming) = bus.recv(&mut self.inputs, Duration::ZERO)? {
            let Some(name) = bus.visitor_of(&incoming.subject) else {
                self.ignored += 1;
                continue;
            };
            let Some((avatar, _)) = self.here.iter().find(|(_, n)| *n == name) else {
                self.ignored += 1;
                continue;
            };
            let avatar = *avatar;
            let e = incoming.envelope;
            let own = e.from == Address::Tabula(avatar.tabula);
            match e.body {
                Message::Input(input) if own => out.push(WorldRequest::Input {
                    avatar,
                    input: *input,
                }),
                Message::Session(mark)
                    if own
                        && *mark
                            == (SessionMark::Leave {
                                visitor: avatar.visitor,
                            }) =>
                {
                    out.push(WorldRequest::Leave { avatar });
                }
                _ => self.ignored += 1,
            }
        }
        Ok(())
    }

    /// Whether a visitor of this name is here.
    pub fn is_here(&self, name: &str) -> bool {
        self.here.iter().any(|(_, n)| n == name)
    }

    /// Visitor `name` has `avatar` from now on.
    pub fn welcome(&mut self, avatar: Avatar, name: String) {
        self.here.push((avatar, name));
    }

    /// `avatar`'s visitor has left.
    pub fn farewell(&mut self, avatar: Avatar) {
        self.here.retain(|(a, _)| *a != avatar);
    }
}
