//! `ultraport nucleus --bus URL --part K`: a part of a Nucleus spread over processes. It offers
//! itself to the world served at URL (`ultraport play CHANNEL --bus URL --serve --delegate
//! legion/Name --parts N`), loads the world's channel as the world's start mark names it (the same
//! folder, or the same store) with the generation budget of its own machine (its probe, with the
//! channel's caps: each process generates its subtrees within its own resources), and then hosts the cellula subtrees the world hands it: it runs
//! their tabulae, ticks when the world ticks, and publishes their scene-graph messages on
//! Specus's subject for the watchers, telling the world when each step is done
//! (`ultraport::bus_parts` has the protocol). It ends when the world does. `--record` keeps its
//! own log (`ultraport::session_log`'s part log), which `replay --check` repeats without the world.

use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use ermes::nats::{NatsAuth, NatsBus};
use ermes::{Envelope, Message, PartMessage, SessionMark};
use nucleus::{Nucleus, NucleusLimits};
use ultraport::bus_parts::part_address;
use ultraport::session::{NUCLEUS, SPECUS};

#[derive(Debug, clap::Args)]
pub struct NucleusPartArgs {
    /// The NATS server of the world (`nats://HOST:PORT`; credentials from `ULTRAPORT_NATS_TOKEN` or
    /// `ULTRAPORT_NATS_USER` and `_PASSWORD`).
    #[arg(long, value_name = "URL")]
    pub bus: String,
    /// This part's number, 1 to 255 (each part of a world has its own).
    #[arg(long)]
    pub part: u16,
    /// How long to wait for the world to answer, and for each of its messages after (seconds).
    #[arg(long, default_value_t = 60.0)]
    pub timeout: f64,
    /// Record this part's inputs (what the world sent it) and outputs to this Ermes log;
    /// `ultraport replay --check` re-runs it without the world.
    #[arg(long)]
    pub record: Option<std::path::PathBuf>,
}

/// How long a part waits for the world's welcome before it asks again.
const ASK_AGAIN: Duration = Duration::from_secs(1);

pub fn run(args: &NucleusPartArgs) -> Result<()> {
    let url = &args.bus;
    let me = part_address(args.part);
    let bus = NatsBus::connect(url, &NatsAuth::from_env(), "ermes")
        .with_context(|| format!("--bus {url}"))?;
    let mut inbox = bus
        .subscribe(me)
        .with_context(|| format!("--bus {url}: subscribing part {}", args.part))?;
    let timeout = Duration::from_secs_f64(args.timeout.max(0.1));
    let mut start = welcome(&bus, args.part, timeout)?;
    let SessionMark::Start {
        channel, budget, ..
    } = &mut start
    else {
        bail!("the world at {url} answered with no start mark");
    };
    let channel = channel.clone();
    let loaded = crate::replay_part::load_world(&channel)?;
    // This process's own machine: its generation budget is its probe's, with the channel's caps
    // (as the world's is its own), recorded in its log's start for replay.
    let own = loaded
        .config
        .budget
        .apply(nucleus::generation::MachineProbe::host().budget());
    *budget = own.0;
    let limits = NucleusLimits {
        generation_budget: Some(own),
        ..NucleusLimits::default()
    };
    let mut n = Nucleus::new(loaded.tabularium, limits);
    n.become_part(args.part)?;
    let mut log = PartLog::create(args.record.as_deref(), &start, args.part)?;
    println!("nucleus part {}: serving {channel} at {url}", args.part);
    let mut sent = 0u64;
    let mut publish = |body: Message| -> Result<()> {
        sent += 1;
        let e = Envelope {
            seq: sent,
            from: me,
            to: SPECUS,
            body,
        };
        bus.publish(&e)
            .with_context(|| format!("part {}: publishing to {url}", args.part))
    };
    let (mut hosted, mut frames) = (0u64, 0u64);
    loop {
        let Some(incoming) = bus.recv(&mut inbox, timeout)? else {
            bail!(
                "part {}: nothing came from the world at {url} for {:.0} s",
                args.part,
                timeout.as_secs_f64()
            );
        };
        let Message::Part(p) = incoming.envelope.body else {
            continue;
        };
        match *p {
            PartMessage::Host(h) => {
                log.input(Message::Part(Box::new(PartMessage::Host(h.clone()))))?;
                n.host(&h)
                    .with_context(|| format!("hosting instance {} for the world", h.instance.0))?;
                hosted += 1;
            }
            PartMessage::Tick { tick, eye } => {
                log.input(Message::Part(Box::new(PartMessage::Tick { tick, eye })))?;
                n.set_world_eye(eye);
                n.tick(tick)
                    .with_context(|| format!("frame {}", tick.frame))?;
                frames += 1;
            }
            PartMessage::Sync { step } => {
                publish(Message::Part(Box::new(PartMessage::Done {
                    part: args.part,
                    step,
                })))?;
                bus.flush()
                    .with_context(|| format!("part {}: publishing to {url}", args.part))?;
                continue;
            }
            PartMessage::Mail {
                from,
                to,
                kind,
                value,
            } => {
                log.input(Message::Part(p.clone()))?;
                n.post_mail((from, to, kind, value))
                    .with_context(|| format!("a tabula message for tabula#{to}"))?;
            }
            PartMessage::End => {
                log.finish(frames)?;
                println!(
                    "nucleus part {}: hosted {hosted} cellula subtrees ({} instances) for {frames} frames; the world ended",
                    args.part,
                    n.instance_count()
                );
                return Ok(());
            }
            PartMessage::Hello { .. } | PartMessage::Welcome(_) | PartMessage::Done { .. } => {
                continue;
            }
        }
        let produced = n.drain_outputs();
        log.outputs(&produced)?;
        for e in produced {
            if matches!(e.body, Message::Sg(_)) {
                publish(e.body)?;
            }
        }
        // Tabula messages for other processes go through the world.
        for (from, to, kind, value) in n.take_mail_out() {
            publish(Message::Part(Box::new(PartMessage::Mail {
                from,
                to,
                kind,
                value,
            })))?;
        }
    }
}

/// A part's own recording (`--record`), and the hash of its output stream.
struct PartLog {
    log: Option<ultraport::session::Recorder>,
    hash: ultraport::session_log::StreamHash,
    seq: u64,
}

impl PartLog {
    fn create(path: Option<&std::path::Path>, start: &SessionMark, part: u16) -> Result<PartLog> {
        let mut log = PartLog {
            log: path.map(ultraport::session::Recorder::create).transpose()?,
            hash: Default::default(),
            seq: 0,
        };
        log.input(Message::Session(Box::new(start.clone())))?;
        log.input(Message::Session(Box::new(SessionMark::Hosting { part })))?;
        Ok(log)
    }

    fn write(&mut self, from: ermes::Address, to: ermes::Address, body: Message) -> Result<()> {
        let e = Envelope {
            seq: self.seq,
            from,
            to,
            body,
        };
        self.seq += 1;
        match self.log.as_mut() {
            Some(l) => l.write(&e),
            None => Ok(()),
        }
    }

    fn input(&mut self, body: Message) -> Result<()> {
        self.write(NUCLEUS, NUCLEUS, body)
    }

    fn outputs(&mut self, produced: &[Envelope]) -> Result<()> {
        for m in nucleus::sg_messages(produced) {
            self.hash.add(m)?;
        }
        let mut emit = |from, to, body| self.write(from, to, body);
        ultraport::session::record_outputs(&mut emit, produced)
    }

    fn finish(mut self, frames: u64) -> Result<()> {
        let end = SessionMark::End {
            frames,
            scene_hash: self.hash.value(),
        };
        self.input(Message::Session(Box::new(end)))?;
        match self.log {
            Some(l) => l.finish(),
            None => Ok(()),
        }
    }
}

/// Offers part `part` to the world until it answers; returns the world's start mark.
fn welcome(bus: &NatsBus, part: u16, timeout: Duration) -> Result<SessionMark> {
    let url = bus.url().to_string();
    let (reply, mut answers) = bus
        .reply_inbox(part_address(part))
        .with_context(|| format!("--bus {url}: a reply subject"))?;
    let hello = Envelope {
        seq: 0,
        from: part_address(part),
        to: NUCLEUS,
        body: Message::Part(Box::new(PartMessage::Hello { part })),
    };
    let began = Instant::now();
    loop {
        bus.publish_request(&hello, &reply)
            .with_context(|| format!("--bus {url}: offering part {part}"))?;
        if let Some(incoming) = bus.recv(&mut answers, ASK_AGAIN)?
            && let Message::Part(p) = incoming.envelope.body
            && let PartMessage::Welcome(start) = *p
        {
            return Ok(*start);
        }
        if began.elapsed() >= timeout {
            bail!(
                "no world at {url} took part {part} within {:.0} s",
                timeout.as_secs_f64()
            );
        }
    }
}
