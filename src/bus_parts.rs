//! The world's side of a Nucleus spread over processes, on the NATS server (`play --serve
//! --delegate legion/Name --parts N`; `nucleus::nucleus` parts has the model).
//!
//! Before it starts, the world waits for its parts: each `ultraport nucleus --part K` asks on the
//! Nucleus's subject (`PartMessage::Hello`) and is answered with the world's start mark, from which
//! it loads the same channel. Then, in steps: the world sends each part the delegated instancings
//! assigned to it (round robin, `PartMessage::Host`) and, at a frame, the tick with the ultranaut's
//! eye, then `Sync { step }`; each part publishes what that produced on Specus's subject (the
//! watchers draw it as they draw the world's), then `Done { step }` there. The world takes those
//! messages into its own scene (for its end hash and for late joiners) until every part is done.
//! A part that is not done within the timeout is lost: the world stops waiting for it, and its
//! cellulae go to the parts left, which host them anew ([`WorldParts::reassign`]), or are marked
//! unavailable when none is left (`crate::parts`).

use std::collections::{BTreeMap, BTreeSet};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use ermes::nats::{NatsBus, NatsInbox};
use ermes::{
    Address, Envelope, HostCellula, InstanceId, Message, PartMessage, SessionMark, Subsystem, Tick,
};

use crate::session::{NUCLEUS, SPECUS};

/// The address of part `k`.
pub fn part_address(k: u16) -> Address {
    Address::Subsystem(Subsystem::NucleusPart(k))
}

/// The parts of a world and what each hosts.
#[derive(Debug)]
pub struct WorldParts {
    /// Specus's subject: what the parts publish.
    inbox: NatsInbox,
    /// Parts that answer, in the order they came.
    live: Vec<u16>,
    /// What each part was given.
    hosted: BTreeMap<u16, Vec<InstanceId>>,
    /// Every delegated instancing, to give it to another part when its own is lost.
    given: BTreeMap<InstanceId, HostCellula>,
    /// The next part to give an instancing to (round robin over the live ones).
    next: usize,
    /// Steps synchronised so far.
    step: u64,
    /// How long the world waits for a part at a step.
    timeout: Duration,
    /// Envelopes sent to parts, numbered.
    sent: u64,
    /// Tabula messages from one part to another, sent on at the next step.
    forward: Vec<Mail>,
}

/// A tabula message: (sender, receiver, kind, value) instance ids as `ALI_SendMessage` gives them.
pub type Mail = (u32, u32, u32, f64);

/// What one step brought from the parts.
#[derive(Debug, Default)]
pub struct PartsStep {
    /// The scene-graph envelopes the parts published, in arrival order.
    pub envelopes: Vec<Envelope>,
    /// Parts lost at this step, with what they hosted.
    pub lost: Vec<(u16, Vec<InstanceId>)>,
    /// Tabula messages from the parts for the world's instances.
    pub mail: Vec<Mail>,
}

impl WorldParts {
    /// Waits on `joins` (the Nucleus's subject) for `count` parts, answering each with `start`;
    /// late joins of watchers that come meanwhile are kept in `deferred`.
    pub fn gather(
        bus: &NatsBus,
        joins: &mut NatsInbox,
        deferred: &mut Vec<ermes::nats::Incoming>,
        count: u16,
        start: &SessionMark,
        timeout: Duration,
    ) -> Result<WorldParts> {
        let url = bus.url().to_string();
        let inbox = bus
            .subscribe(SPECUS)
            .with_context(|| format!("--bus {url}: subscribing Specus for the parts"))?;
        let mut live = Vec::new();
        let mut offered: Vec<(u16, String)> = Vec::new();
        let begun = Instant::now();
        eprintln!(
            "waiting at {url} for {count} Nucleus parts (`ultraport nucleus --bus {url} --part K`)"
        );
        while live.len() < usize::from(count) {
            let left = timeout.saturating_sub(begun.elapsed());
            let Some(incoming) = bus.recv(joins, left)? else {
                bail!(
                    "{} of {count} Nucleus parts came to {url} within {:.0} s",
                    live.len(),
                    timeout.as_secs_f64()
                );
            };
            let Message::Part(p) = &incoming.envelope.body else {
                deferred.push(incoming);
                continue;
            };
            let (PartMessage::Hello { part }, Some(reply)) = (&**p, &incoming.reply) else {
                continue;
            };
            // A second process offering a number already taken is not answered (it gives up
            // naming the world it found no place in).
            if let Some((_, first)) = offered.iter().find(|(k, _)| k == part) {
                if first != reply {
                    eprintln!("a second Nucleus part {part} offered itself; it is not taken");
                    continue;
                }
            } else {
                offered.push((*part, reply.clone()));
                live.push(*part);
            }
            let welcome = Envelope {
                seq: 0,
                from: NUCLEUS,
                to: part_address(*part),
                body: Message::Part(Box::new(PartMessage::Welcome(Box::new(start.clone())))),
            };
            bus.respond(reply, &welcome)
                .with_context(|| format!("{url}: answering part {part}"))?;
            bus.flush()
                .with_context(|| format!("{url}: answering part {part}"))?;
        }
        eprintln!("parts {live:?} joined");
        Ok(WorldParts {
            inbox,
            live,
            hosted: BTreeMap::new(),
            given: BTreeMap::new(),
            next: 0,
            step: 0,
            timeout,
            sent: 0,
            forward: Vec::new(),
        })
    }

    /// The parts still answering.
    pub fn live(&self) -> &[u16] {
        &self.live
    }

    fn send(&mut self, bus: &NatsBus, part: u16, body: PartMessage) -> Result<()> {
        self.sent += 1;
        let e = Envelope {
            seq: self.sent,
            from: NUCLEUS,
            to: part_address(part),
            body: Message::Part(Box::new(body)),
        };
        bus.publish(&e)
            .with_context(|| format!("{}: sending to part {part}", bus.url()))
    }

    /// The part that has instance `id`: one made in part `k`'s id range, or a delegated one.
    fn owner(&self, id: u32) -> Option<u16> {
        let k = id / nucleus::nucleus::PART_ID_BASE;
        if k > 0 {
            return u16::try_from(k).ok();
        }
        self.hosted
            .iter()
            .find(|(_, ids)| ids.contains(&InstanceId(id)))
            .map(|(&k, _)| k)
    }

    /// One step (module doc): `hosts` given out, the world's tabula messages `mail` for the
    /// parts' instances and `tick` (with the ultranaut's eye) sent, then what the parts produced
    /// taken until each is done or lost.
    pub fn step(
        &mut self,
        bus: &NatsBus,
        hosts: Vec<HostCellula>,
        mail: Vec<Mail>,
        tick: Option<(Tick, Option<[f64; 3]>)>,
    ) -> Result<PartsStep> {
        let mut out = PartsStep::default();
        if self.live.is_empty() {
            // (The world's messages for the parts' instances go nowhere.)
            // Every part is lost: what would go to one is unavailable at once.
            if !hosts.is_empty() {
                out.lost
                    .push((0, hosts.iter().map(|h| h.instance).collect()));
            }
            return Ok(out);
        }
        for h in hosts {
            let part = self.live[self.next % self.live.len()];
            self.next += 1;
            self.hosted.entry(part).or_default().push(h.instance);
            self.given.insert(h.instance, h.clone());
            self.send(bus, part, PartMessage::Host(Box::new(h)))?;
        }
        let mut mail = mail;
        mail.append(&mut self.forward);
        for (from, to, kind, value) in mail {
            // One for a lost part, or for no part at all, is dropped.
            if let Some(part) = self.owner(to).filter(|k| self.live.contains(k)) {
                self.send(
                    bus,
                    part,
                    PartMessage::Mail {
                        from,
                        to,
                        kind,
                        value,
                    },
                )?;
            }
        }
        self.step += 1;
        let step = self.step;
        for part in self.live.clone() {
            if let Some((tick, eye)) = tick {
                self.send(bus, part, PartMessage::Tick { tick, eye })?;
            }
            self.send(bus, part, PartMessage::Sync { step })?;
        }
        bus.flush()
            .with_context(|| format!("{}: sending to the parts", bus.url()))?;
        let mut waiting: BTreeSet<u16> = self.live.iter().copied().collect();
        let deadline = Instant::now() + self.timeout;
        while !waiting.is_empty() {
            let left = deadline.saturating_duration_since(Instant::now());
            let Some(incoming) = bus.recv(&mut self.inbox, left)? else {
                break;
            };
            let e = incoming.envelope;
            let Address::Subsystem(Subsystem::NucleusPart(k)) = e.from else {
                continue; // the world's own, echoed
            };
            match &e.body {
                Message::Sg(_) => out.envelopes.push(e),
                Message::Part(p) => match **p {
                    PartMessage::Done { part, step: s } if part == k && s == step => {
                        waiting.remove(&k);
                    }
                    PartMessage::Mail {
                        from,
                        to,
                        kind,
                        value,
                    } => match self.owner(to) {
                        Some(_) => self.forward.push((from, to, kind, value)),
                        None => out.mail.push((from, to, kind, value)),
                    },
                    _ => {}
                },
                _ => {}
            }
        }
        for k in waiting {
            self.live.retain(|&p| p != k);
            out.lost
                .push((k, self.hosted.remove(&k).unwrap_or_default()));
        }
        Ok(out)
    }

    /// Gives the delegated `instances` of a lost part to the live ones (round robin), which host
    /// them anew from their instancing (their tabulae start again from their constructors), and
    /// takes what that produces as a step does. `None` when no part is left.
    pub fn reassign(
        &mut self,
        bus: &NatsBus,
        instances: &[InstanceId],
    ) -> Result<Option<PartsStep>> {
        if self.live.is_empty() {
            return Ok(None);
        }
        let hosts = instances
            .iter()
            .filter_map(|i| self.given.get(i).cloned())
            .collect();
        self.step(bus, hosts, Vec::new(), None).map(Some)
    }

    /// Tells every live part the world has ended.
    pub fn end(&mut self, bus: &NatsBus) -> Result<()> {
        for part in self.live.clone() {
            self.send(bus, part, PartMessage::End)?;
        }
        bus.flush()
            .with_context(|| format!("{}: ending the parts", bus.url()))
    }
}
