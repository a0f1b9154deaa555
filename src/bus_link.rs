//! `play --bus nats://HOST:PORT`: the Nucleus's scene-graph stream reaches Specus through a NATS
//! server instead of in process; with `--serve` it goes to the `ultraport watch` processes that
//! render it elsewhere.
//!
//! Each batch of envelopes a tick (or the start-up, a pick, an input) produced for Specus is
//! published on Specus's subject (`ermes.v<wire version>.specus`, [`ermes::nats`]) in the wire
//! encoding of the logs, and Specus applies what its subscription receives, in the order it
//! arrives — so what is drawn is what came over the network, and a lost, reordered, malformed or
//! foreign message is an error naming the frame and the server, never a silently different
//! picture. Tabula-to-tabula messages stay inside the Nucleus. Credentials come from
//! `ULTRAPORT_NATS_TOKEN` or `ULTRAPORT_NATS_USER`/`_PASSWORD` ([`ermes::nats::NatsAuth`]).
//!
//! A served world (`--serve`) is live: its frames' ticks go out at a fixed rate of wall-clock time
//! (`--rate`, 50 per second by default: the seed's display period, whatever simulation time a
//! frame stands for). A watcher that joins late (`ultraport watch --join`) subscribes to
//! Specus's subject, then asks on the Nucleus's subject for the session so far
//! (`SessionMark::Join`, with its reply subject); between two frames the world sends it its start
//! mark and a snapshot of its scene (`SceneGraph::snapshot`: the messages that rebuild it), then
//! `SessionMark::Joined` with their count and the last sequence number of each sender the
//! snapshot covers. The joiner builds the scene from those and goes on with the live envelopes
//! after those numbers, so it draws the following frames exactly as a watcher there from the
//! start does; the world keeps no history.
//!
//! A joiner that asks for an avatar (`watch --join --avatar`) becomes the world's next visitor:
//! before answering, the world receives it (`crate::visitors`: the Nucleus runs `_visitor_`,
//! whose new tabula is the avatar) and names the avatar and its
//! camera in `Joined`. A visitor asks and sends its input on subjects of its own name
//! (`crate::bus_visitors`); its tunnel input and its leaving are taken between frames and go to
//! its avatar alone.

use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use ermes::nats::{NatsAuth, NatsBus, NatsInbox};
use ermes::{Address, Avatar, Envelope, Message, SessionMark, TunnelInput};

use crate::session::{NUCLEUS, SPECUS};

/// How long Specus waits for a batch to come back before it calls it lost.
const TIMEOUT: Duration = Duration::from_secs(10);

/// The NATS leg between the Nucleus and Specus.
pub struct SpecusLink {
    bus: NatsBus,
    /// Specus's subscription in this process; `None` when serving other processes (`--serve`).
    inbox: Option<NatsInbox>,
    /// Envelopes sent and received (the frame statistics of the leg).
    pub relayed: u64,
    /// Marks sent (`--serve`).
    marks: u64,
    /// Serving: the world's side of late joins.
    served: Option<Served>,
}

/// What a served world keeps for watchers that join late, and its clock.
struct Served {
    /// Join requests arrive on the Nucleus's subject.
    joins: NatsInbox,
    /// The start mark, for joiners.
    start: Option<Envelope>,
    /// The last sequence number published on Specus's subject by each sender (the world's marks,
    /// its Nucleus, its parts): what a joiner's snapshot covers.
    last_seq: std::collections::BTreeMap<Address, u64>,
    /// Late joins answered.
    answered: u64,
    /// Frames per wall-clock second (0: as fast as it can).
    rate: f64,
    /// The wall-clock time of the start mark.
    started: Option<Instant>,
    /// The visitors' subjects and who is here (`crate::bus_visitors`).
    door: crate::bus_visitors::VisitorDoor,
    /// Visitors received so far (the next is numbered one more).
    arrived: u32,
    /// Late joins that came while the world waited for its parts, answered at the first frame.
    deferred: Vec<ermes::nats::Incoming>,
    /// The Nucleus's parts in other processes (`--delegate`).
    parts: Option<crate::bus_parts::WorldParts>,
}

impl Served {
    /// Notes an envelope published on Specus's subject.
    fn took(&mut self, e: &Envelope) {
        let last = self.last_seq.entry(e.from).or_insert(0);
        *last = (*last).max(e.seq);
    }
}

/// What came for a served world since the last frame, in the order it is handled.
#[derive(Debug, Clone, PartialEq)]
pub enum WorldRequest {
    /// A watcher joining: answer it with the session so far on `reply`; `visitor`: it comes as a
    /// visitor of this name with an avatar of its own (asked on its own subjects).
    Join {
        reply: String,
        visitor: Option<String>,
    },
    /// A visitor's tunnel input, for its avatar alone.
    Input { avatar: Avatar, input: TunnelInput },
    /// A visitor left: its avatar goes.
    Leave { avatar: Avatar },
}

impl std::fmt::Debug for SpecusLink {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SpecusLink")
            .field("url", &self.bus.url())
            .field("relayed", &self.relayed)
            .finish()
    }
}

impl std::fmt::Display for SpecusLink {
    /// The leg's summary line: how many scene-graph messages went through which server.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "bus: {} scene-graph messages {} through {}",
            self.relayed,
            if self.serving() {
                "published for watchers"
            } else {
                "reached Specus"
            },
            self.bus.url()
        )?;
        match &self.served {
            Some(s) => {
                write!(f, "; {} late joins answered", s.answered)?;
                if s.arrived > 0 {
                    write!(f, ", {} visitors with avatars", s.arrived)?;
                }
                if s.door.ignored > 0 {
                    write!(
                        f,
                        ", {} foreign packets on avatars' subjects ignored",
                        s.door.ignored
                    )?;
                }
                Ok(())
            }
            None => Ok(()),
        }
    }
}

impl SpecusLink {
    /// Connects to the server at `url` and subscribes Specus's subject.
    pub fn connect(url: &str) -> Result<SpecusLink> {
        let bus = NatsBus::connect(url, &NatsAuth::from_env(), "ermes")
            .with_context(|| format!("--bus {url}"))?;
        let inbox = bus
            .subscribe(SPECUS)
            .with_context(|| format!("--bus {url}: subscribing Specus"))?;
        Ok(SpecusLink {
            bus,
            inbox: Some(inbox),
            relayed: 0,
            marks: 0,
            served: None,
        })
    }

    /// Connects to the server at `url` to publish the world's scene graph for the Specus of other
    /// processes (`ultraport watch`).
    pub fn serve(url: &str, rate: f64) -> Result<SpecusLink> {
        if !(rate.is_finite() && rate >= 0.0) {
            bail!("--rate {rate}: give frames per second, 0 or more");
        }
        let bus = NatsBus::connect(url, &NatsAuth::from_env(), "ermes")
            .with_context(|| format!("--bus {url}"))?;
        let joins = bus
            .subscribe(NUCLEUS)
            .with_context(|| format!("--bus {url}: subscribing the Nucleus (late joins)"))?;
        let door = crate::bus_visitors::VisitorDoor::open(&bus)?;
        Ok(SpecusLink {
            bus,
            inbox: None,
            relayed: 0,
            marks: 0,
            served: Some(Served {
                joins,
                start: None,
                last_seq: Default::default(),
                answered: 0,
                rate,
                started: None,
                door,
                arrived: 0,
                deferred: Vec::new(),
                parts: None,
            }),
        })
    }

    /// Whether the scene graph goes to other processes (`--serve`).
    pub fn serving(&self) -> bool {
        self.inbox.is_none()
    }

    /// Publishes `body` to Specus (a session mark or a frame's tick) and waits until the server
    /// has it. A served world's clock starts at its start mark ([`SpecusLink::pace`]).
    pub fn mark(&mut self, body: Message) -> Result<()> {
        if let Some(served) = self.served.as_mut()
            && let Message::Session(start) = &body
            && matches!(**start, SessionMark::Start { .. })
        {
            served.started = Some(Instant::now());
        }
        // From Specus's own address, which no scene-graph message has, numbered on their own.
        self.marks += 1;
        let e = Envelope {
            seq: self.marks,
            from: SPECUS,
            to: SPECUS,
            body,
        };
        let url = self.bus.url().to_string();
        self.bus
            .publish(&e)
            .with_context(|| format!("sending to {url}"))?;
        if let Some(served) = self.served.as_mut() {
            served.took(&e);
            if matches!(&e.body, Message::Session(m) if matches!(**m, SessionMark::Start { .. })) {
                served.start = Some(e);
            }
        }
        self.bus
            .flush()
            .with_context(|| format!("sending to {url}"))?;
        Ok(())
    }

    /// Sends the scene-graph envelopes of `envelopes` to Specus through the server and returns them
    /// as Specus received them; `what` names the batch in errors (`frame 12`, `start-up`).
    pub fn relay(&mut self, envelopes: &[Envelope], what: &str) -> Result<Vec<Envelope>> {
        let url = self.bus.url().to_string();
        let sent: Vec<&Envelope> = envelopes
            .iter()
            .filter(|e| e.to == SPECUS && matches!(e.body, Message::Sg(_)))
            .collect();
        for e in &sent {
            self.bus
                .publish(e)
                .with_context(|| format!("{what}: sending Ermes message #{} to {url}", e.seq))?;
        }
        self.bus.flush().with_context(|| format!("{what}: {url}"))?;
        let Some(inbox) = self.inbox.as_mut() else {
            // Serving: this process draws its own copy (for picks), others draw what they receive.
            self.relayed += sent.len() as u64;
            let sent: Vec<Envelope> = sent.into_iter().cloned().collect();
            if let Some(served) = self.served.as_mut() {
                sent.iter().for_each(|e| served.took(e));
            }
            return Ok(sent);
        };
        let mut got = Vec::with_capacity(sent.len());
        while got.len() < sent.len() {
            let Some(incoming) = self.bus.recv(inbox, TIMEOUT)? else {
                bail!(
                    "{what}: {} of {} scene-graph messages did not come back from {url} within {} s",
                    sent.len() - got.len(),
                    sent.len(),
                    TIMEOUT.as_secs()
                );
            };
            let e = incoming.envelope;
            let want = sent[got.len()];
            if e.seq != want.seq || e.body != want.body {
                bail!(
                    "{what}: from {url} came Ermes message #{} where #{} was sent next",
                    e.seq,
                    want.seq
                );
            }
            got.push(e);
        }
        if inbox.rejected() > 0 {
            bail!(
                "{what}: {} malformed or foreign packets on Specus's subject at {url} ({})",
                inbox.rejected(),
                inbox.last_rejection().unwrap_or("")
            );
        }
        self.relayed += got.len() as u64;
        Ok(got)
    }

    /// Serving: waits until frame `frame` is due by the wall clock (`--rate`).
    pub fn pace(&self, frame: u64) {
        if let Some(served) = &self.served
            && let Some(t0) = served.started.filter(|_| served.rate > 0.0)
        {
            let due = t0 + Duration::from_secs_f64(frame as f64 / served.rate);
            std::thread::sleep(due.saturating_duration_since(Instant::now()));
        }
    }

    /// Serving: what came since the last call — joins on the Nucleus's subject, then each
    /// visitor's input and leaving on its own subjects (`crate::bus_visitors`). Anything else is ignored
    /// (malformed packets are counted by the inboxes and never acted on; foreign ones here).
    pub fn requests(&mut self) -> Result<Vec<WorldRequest>> {
        let Some(served) = self.served.as_mut() else {
            return Ok(Vec::new());
        };
        let mut out = Vec::new();
        let mut came = std::mem::take(&mut served.deferred);
        while let Some(incoming) = self.bus.recv(&mut served.joins, Duration::ZERO)? {
            came.push(incoming);
        }
        for incoming in came {
            // Here only plain joins: an avatar is asked for on the visitor's own subjects.
            if let (Some(reply), Message::Session(mark)) = (incoming.reply, &incoming.envelope.body)
                && let SessionMark::Join { avatar } = **mark
            {
                if avatar {
                    eprintln!(
                        "a join asked for an avatar on the Nucleus's subject: an avatar is asked for on the visitor's own subject; joined without one"
                    );
                }
                out.push(WorldRequest::Join {
                    reply,
                    visitor: None,
                });
            }
        }
        served.door.take(&self.bus, &mut out)?;
        Ok(out)
    }

    /// Serving: waits for `count` Nucleus parts and answers each with `start` (`crate::bus_parts`).
    pub fn gather_parts(
        &mut self,
        count: u16,
        start: &SessionMark,
        timeout: Duration,
    ) -> Result<()> {
        let Some(served) = self.served.as_mut() else {
            bail!("a Nucleus spread over processes needs --serve");
        };
        let parts = crate::bus_parts::WorldParts::gather(
            &self.bus,
            &mut served.joins,
            &mut served.deferred,
            count,
            start,
            timeout,
        )?;
        served.parts = Some(parts);
        Ok(())
    }

    /// Serving with parts: one step of theirs (`crate::bus_parts`); what they published is kept for
    /// late joiners. `None` without parts.
    pub fn parts_step(
        &mut self,
        hosts: Vec<ermes::HostCellula>,
        mail: Vec<crate::bus_parts::Mail>,
        tick: Option<(ermes::Tick, Option<[f64; 3]>)>,
    ) -> Result<Option<crate::bus_parts::PartsStep>> {
        let Some(served) = self.served.as_mut() else {
            return Ok(None);
        };
        let Some(parts) = served.parts.as_mut() else {
            return Ok(None);
        };
        let step = parts.step(&self.bus, hosts, mail, tick)?;
        self.relayed += step.envelopes.len() as u64;
        step.envelopes.iter().for_each(|e| served.took(e));
        Ok(Some(step))
    }

    /// Serving with parts: gives a lost part's `instances` to the others (`crate::bus_parts`);
    /// what they publish is kept for late joiners. `None` when no part is left.
    pub fn reassign(
        &mut self,
        instances: &[ermes::InstanceId],
    ) -> Result<Option<crate::bus_parts::PartsStep>> {
        let Some(served) = self.served.as_mut() else {
            return Ok(None);
        };
        let Some(parts) = served.parts.as_mut() else {
            return Ok(None);
        };
        let Some(step) = parts.reassign(&self.bus, instances)? else {
            return Ok(None);
        };
        self.relayed += step.envelopes.len() as u64;
        step.envelopes.iter().for_each(|e| served.took(e));
        Ok(Some(step))
    }

    /// Serving with parts: how many still answer.
    pub fn live_parts(&self) -> usize {
        self.served
            .as_ref()
            .and_then(|s| s.parts.as_ref())
            .map_or(0, |p| p.live().len())
    }

    /// Serving with parts: tells them the world has ended.
    pub fn end_parts(&mut self) -> Result<()> {
        match self.served.as_mut().and_then(|s| s.parts.as_mut()) {
            Some(parts) => parts.end(&self.bus),
            None => Ok(()),
        }
    }

    /// Serving: the number the next visitor gets (from 1).
    pub fn next_visitor(&mut self) -> u32 {
        match self.served.as_mut() {
            Some(served) => {
                served.arrived += 1;
                served.arrived
            }
            None => 0,
        }
    }

    /// Serving: whether a visitor of this name is here.
    pub fn visitor_here(&self, name: &str) -> bool {
        self.served.as_ref().is_some_and(|s| s.door.is_here(name))
    }

    /// Serving: visitor `name`'s input goes to `avatar` from now on.
    pub fn welcome(&mut self, avatar: Avatar, name: String) {
        if let Some(served) = self.served.as_mut() {
            served.door.welcome(avatar, name);
        }
    }

    /// Serving: `avatar`'s visitor has left.
    pub fn farewell(&mut self, avatar: Avatar) {
        if let Some(served) = self.served.as_mut() {
            served.door.farewell(avatar);
        }
    }

    /// Serving: sends a joiner the session so far on `reply` — the start mark and the world's
    /// scene as the messages that rebuild it ([`SceneGraph::snapshot`]) — then `Joined` with their
    /// count, the last sequence number of each sender they cover, and the joiner's avatar.
    pub fn answer_join(
        &mut self,
        reply: &str,
        avatar: Option<Avatar>,
        scene: &specus::SceneGraph,
    ) -> Result<()> {
        let Some(served) = self.served.as_mut() else {
            return Ok(());
        };
        let url = self.bus.url().to_string();
        let what = || format!("answering a late join at {url}");
        let mut sent = 0u64;
        if let Some(start) = &served.start {
            self.bus.respond(reply, start).with_context(what)?;
            sent += 1;
        }
        // Numbered on their own (the reply inbox drops a sender's number seen again).
        let mut seq = 0u64;
        for m in scene.snapshot() {
            seq += 1;
            let e = Envelope {
                seq,
                from: NUCLEUS,
                to: SPECUS,
                body: Message::Sg(m),
            };
            self.bus.respond(reply, &e).with_context(what)?;
            sent += 1;
        }
        let joined = Envelope {
            seq: seq + 1,
            from: NUCLEUS,
            to: SPECUS,
            body: Message::Session(Box::new(SessionMark::Joined {
                envelopes: sent,
                upto: served.last_seq.iter().map(|(&a, &s)| (a, s)).collect(),
                avatar,
            })),
        };
        self.bus.respond(reply, &joined).with_context(what)?;
        served.answered += 1;
        self.bus.flush().with_context(what)?;
        Ok(())
    }
}
