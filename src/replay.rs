//! `ultraport replay FILE.ermes`: re-runs a recorded session from its inputs.
//!
//! `--check` re-runs the Nucleus from the recorded ticks and compares every scene-graph message it
//! produces, in order, with the recorded ones, then the hash of the final scene graph; the first
//! divergence is reported with its frame, message index, and the expected and produced messages.
//! `--dump` prints a listing of the log. `--out DIR` renders the replayed frames to PNG.

use std::collections::VecDeque;
use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use ermes::listing::describe;
use ermes::{Envelope, Message, SessionMark, SgMessage};

use ultraport::session::{self, Output, Session};
use ultraport::session_log::{SessionEvent, SessionLog};

#[derive(Debug, clap::Args)]
pub struct ReplayArgs {
    /// The Ermes log written by `ultraport play --record`.
    pub log: PathBuf,
    /// Re-run the Nucleus and verify the message stream and the final scene hash.
    #[arg(long)]
    pub check: bool,
    /// Print a readable listing of the log.
    #[arg(long)]
    pub dump: bool,
    /// Render the replayed frames to DIR/frame-NNNN.png.
    #[arg(long)]
    pub out: Option<PathBuf>,
}

/// Reads every record of a log; a bad log is an error naming the byte offset and record index.
pub fn read_log(path: &std::path::Path) -> Result<Vec<Envelope>> {
    SessionLog::records(path)
}

/// The listing `--dump` prints: one line per record.
pub fn dump(records: &[Envelope]) -> String {
    let mut out = String::new();
    let mut frame: Option<u64> = None;
    for e in records {
        match &e.body {
            Message::Tick(t) => frame = Some(t.frame),
            Message::Part(p) => {
                if let ermes::PartMessage::Tick { tick, .. } = **p {
                    frame = Some(tick.frame);
                }
            }
            _ => {}
        }
        let f = frame.map(|f| f.to_string()).unwrap_or_else(|| "-".into());
        out.push_str(&format!(
            "{:>6} {:>5} {:>7} -> {:<7} {}\n",
            e.seq,
            f,
            e.from.to_string(),
            e.to.to_string(),
            describe(&e.body)
        ));
    }
    out
}

/// Where a replay first differs from its recording.
#[derive(Debug, PartialEq)]
pub struct Divergence {
    /// `None` during start-up.
    pub frame: Option<u64>,
    /// Index of the scene-graph message within its frame (or start-up).
    pub index: usize,
    pub expected: Option<String>,
    pub got: Option<String>,
}

impl Divergence {
    /// The divergence of scene-graph message `index` of `frame`: the recorded one and the
    /// re-run's (`None`: there was none).
    pub fn of_sg(
        frame: Option<u64>,
        index: usize,
        expected: Option<&SgMessage>,
        got: Option<&SgMessage>,
    ) -> Divergence {
        Divergence {
            frame,
            index,
            expected: expected.map(ermes::listing::describe_sg),
            got: got.map(ermes::listing::describe_sg),
        }
    }
}

impl std::fmt::Display for Divergence {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let when = self
            .frame
            .map(|n| format!("frame {n}"))
            .unwrap_or_else(|| "start-up".into());
        let none = "(nothing)".to_string();
        write!(
            f,
            "replay diverges at {when}, scene-graph message {}:\n  expected: {}\n  got:      {}",
            self.index,
            self.expected.as_ref().unwrap_or(&none),
            self.got.as_ref().unwrap_or(&none)
        )
    }
}

/// How the start of a `play --tabula` session names the store it was played from
/// (`stored-tabula:/abs/path/store.redb`; the tabula is the start's root).
pub const STORED_TABULA: &str = "stored-tabula:";

/// The outcome of a checked replay.
#[derive(Debug)]
pub struct ReplayReport {
    pub frames: u64,
    pub messages: usize,
    pub scene_hash: u64,
}

/// Replays `records`; with `out`, renders each frame. Errors on the first divergence.
pub fn run(
    records: &[Envelope],
    mut out: Option<(&mut Output, &std::path::Path)>,
) -> Result<ReplayReport> {
    let log = SessionLog::decode(records)?;
    if let Some((_, SessionEvent::Hosting(part))) = log.events.first() {
        return crate::replay_part::run(&log, *part);
    }
    let SessionMark::Start {
        channel,
        root,
        width,
        height,
        fps,
        budget,
    } = &log.start
    else {
        bail!("record 0 is not a SessionStart: this log is not a recorded session");
    };
    let budget = nucleus::generation::CostVector(*budget);
    let (mut session, startup) = if let Some(db) = channel.strip_prefix(STORED_TABULA) {
        // `play --tabula`: the tabula and everything it references, from the store it was played
        // from.
        let (tabularium, serial) =
            crate::stored_channel::load_tabula(std::path::Path::new(db), root)
                .context("the recorded session's tabula")?;
        Session::start_tabula(
            tabularium,
            serial,
            root,
            *fps,
            budget,
            psaltria::Tier::Interpreter,
        )?
    } else {
        let channel = crate::replay_part::load_world(channel)?;
        // A world spread over processes delegated these tabulae (recorded right after the start).
        let delegated = match log.events.first() {
            Some((_, SessionEvent::Parts(names))) => names.clone(),
            _ => Vec::new(),
        };
        let (session, _, startup) =
            Session::start_delegating(channel, budget, &delegated, psaltria::Tier::Interpreter)?;
        (session, startup)
    };
    let mut pending: VecDeque<SgMessage> = nucleus::sg_messages(&startup).cloned().collect();
    // The tabula messages the re-run delivered, to compare with the recorded ones.
    let mut mail: VecDeque<Envelope> = user_messages(&startup).collect();
    session.apply(None, &startup)?;
    let size = (*width, *height);
    let mut pending_reply: Option<Message> = None;
    let mut frame: Option<u64> = None;
    let mut index = 0usize;
    let mut messages = 0usize;
    let produced_by = |session: &mut Session,
                       produced: Vec<Envelope>,
                       pending: &mut VecDeque<SgMessage>,
                       mail: &mut VecDeque<Envelope>,
                       frame: Option<u64>|
     -> Result<()> {
        mail.extend(user_messages(&produced));
        pending.extend(nucleus::sg_messages(&produced).cloned());
        session.apply(frame, &produced)
    };
    for (_, event) in &log.events {
        match event {
            SessionEvent::Sg(expected) => {
                let got = pending.pop_front();
                if got.as_ref() != Some(expected) {
                    bail!(
                        "{}",
                        Divergence::of_sg(frame, index, Some(expected), got.as_ref())
                    );
                }
                index += 1;
                messages += 1;
            }
            SessionEvent::Mail(record) => {
                let got = mail.pop_front();
                let same = got.as_ref().is_some_and(|g| {
                    (g.from, g.to, &g.body) == (record.from, record.to, &record.body)
                });
                if !same {
                    bail!("{}", mail_divergence(frame, Some(record), got.as_ref()));
                }
            }
            SessionEvent::Tick(tick) => {
                if let Some(extra) = pending.front() {
                    bail!("{}", Divergence::of_sg(frame, index, None, Some(extra)));
                }
                if let Some(extra) = mail.front() {
                    bail!("{}", mail_divergence(frame, None, Some(extra)));
                }
                // The frame before is complete: everything recorded for it is applied.
                if let (Some(f), Some((output, dir))) = (frame, out.as_mut()) {
                    render_frame(output, dir, &session, f)?;
                }
                frame = Some(tick.frame);
                index = 0;
                let produced = session.tick(*tick)?;
                produced_by(&mut session, produced, &mut pending, &mut mail, frame)?;
            }
            SessionEvent::View(view) => {
                let msg = SgMessage::SetUltranautView {
                    view: view.map(Box::new),
                };
                session.scene.apply(&msg).with_context(|| {
                    format!(
                        "frame {}: the ultranaut's view",
                        frame.map_or("start-up".into(), |f| f.to_string())
                    )
                })?;
            }
            // Recorded timings of an adaptive session are inputs: fed back where they were read.
            SessionEvent::Stats(stats) => session.nucleus.post_stats(*stats)?,
            SessionEvent::PickRequest { x, y } => {
                let (width, height) = size;
                let (reply, produced) = session.pick(*x, *y, width, height)?;
                pending_reply = Some(reply);
                produced_by(&mut session, produced, &mut pending, &mut mail, frame)?;
            }
            SessionEvent::PickReply(reply) => {
                let got = pending_reply.take();
                if got.as_ref() != Some(reply) {
                    bail!(
                        "replay diverges at frame {}: the pick was answered {}, recorded {}",
                        frame.map_or("start-up".into(), |f| f.to_string()),
                        got.map_or("never".into(), |g| ermes::listing::describe(&g)),
                        ermes::listing::describe(reply)
                    );
                }
            }
            SessionEvent::Input { to, input } => {
                match to {
                    Some(avatar) => session.nucleus.input_to(*avatar, input.clone())?,
                    None => session.nucleus.input(input.clone())?,
                }
                let produced = session.nucleus.drain_outputs();
                produced_by(&mut session, produced, &mut pending, &mut mail, frame)?;
            }
            SessionEvent::Visit(visitor) => {
                session.nucleus.visit(*visitor)?;
                let produced = session.nucleus.drain_outputs();
                produced_by(&mut session, produced, &mut pending, &mut mail, frame)?;
            }
            SessionEvent::Parts(_) => {}
            SessionEvent::Hosting(_) | SessionEvent::Host(_) | SessionEvent::PartTick { .. } => {
                bail!("{event:?}: only a Nucleus part's own log holds this")
            }
            SessionEvent::Remote(msg) => {
                session.scene.apply(msg).with_context(|| {
                    format!(
                        "frame {}: a Nucleus part's {}",
                        frame.map_or("start-up".into(), |f| f.to_string()),
                        msg.kind_name()
                    )
                })?;
            }
            SessionEvent::RemoteMail(from, to, kind, value) => {
                session.nucleus.post_mail((*from, *to, *kind, *value))?;
                let produced = session.nucleus.drain_outputs();
                produced_by(&mut session, produced, &mut pending, &mut mail, frame)?;
            }
            SessionEvent::PartLost(instances) => {
                session.nucleus.mark_unavailable(instances)?;
                let produced = session.nucleus.drain_outputs();
                produced_by(&mut session, produced, &mut pending, &mut mail, frame)?;
            }
            SessionEvent::Leave(visitor) => {
                session.nucleus.leave(*visitor)?;
                let produced = session.nucleus.drain_outputs();
                produced_by(&mut session, produced, &mut pending, &mut mail, frame)?;
            }
        }
    }
    if let Some(extra) = pending.front() {
        bail!("{}", Divergence::of_sg(frame, index, None, Some(extra)));
    }
    if let Some(extra) = mail.front() {
        bail!("{}", mail_divergence(frame, None, Some(extra)));
    }
    if let (Some(f), Some((output, dir))) = (frame, out.as_mut()) {
        render_frame(output, dir, &session, f)?;
    }
    let got = session.scene.scene_hash();
    if got != log.scene_hash {
        bail!(
            "replay diverges at the end: scene hash {got:016x}, recorded {:016x}",
            log.scene_hash
        );
    }
    Ok(ReplayReport {
        frames: log.frames,
        messages,
        scene_hash: got,
    })
}

pub fn replay(args: &ReplayArgs) -> Result<()> {
    let records = read_log(&args.log)?;
    if !(args.check || args.dump || args.out.is_some()) {
        bail!("nothing to do: give --check, --dump or --out DIR");
    }
    if args.dump {
        print!("{}", dump(&records));
    }
    if args.check || args.out.is_some() {
        let mut output = match (
            &args.out,
            records.first().and_then(|e| e.body.session_mark()),
        ) {
            (Some(dir), Some(SessionMark::Start { width, height, .. })) => {
                std::fs::create_dir_all(dir)
                    .with_context(|| format!("creating {}", dir.display()))?;
                Some(Output::new(
                    *width,
                    *height,
                    specus::scene::Anchoring::Camera,
                )?)
            }
            _ => None,
        };
        let out = match (output.as_mut(), &args.out) {
            (Some(o), Some(d)) => Some((o, d.as_path())),
            _ => None,
        };
        let report = run(&records, out)?;
        if args.check {
            println!(
                "replay matches: {} frames, {} scene-graph messages, scene hash {:016x}",
                report.frames, report.messages, report.scene_hash
            );
        }
    }
    Ok(())
}

/// Renders the replayed frame `frame` to `DIR/frame-NNNN.png` and prints the path.
fn render_frame(
    output: &mut Output,
    dir: &std::path::Path,
    session: &Session,
    frame: u64,
) -> Result<()> {
    let image = output.render(&session.scene)?;
    println!("{}", session::write_frame(dir, frame, &image)?.display());
    Ok(())
}

/// The tabula messages among what the Nucleus produced.
fn user_messages(produced: &[Envelope]) -> impl Iterator<Item = Envelope> + '_ {
    produced
        .iter()
        .filter(|e| matches!(e.body, Message::User { .. }))
        .cloned()
}

/// A divergence of the tabula messages: the recorded one and the re-run's.
pub(crate) fn mail_divergence(
    frame: Option<u64>,
    expected: Option<&Envelope>,
    got: Option<&Envelope>,
) -> String {
    let show = |e: Option<&Envelope>| {
        e.map_or("nothing".into(), |e| {
            format!(
                "{} from {} to {}",
                ermes::listing::describe(&e.body),
                e.from,
                e.to
            )
        })
    };
    format!(
        "replay diverges at frame {}: the tabula message recorded is {}, the re-run delivered {}",
        frame.map_or("start-up".into(), |f| f.to_string()),
        show(expected),
        show(got)
    )
}
