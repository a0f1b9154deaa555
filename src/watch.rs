//! `ultraport watch --bus URL --out DIR`: the Specus side of a world served by another process
//! (`ultraport play CHANNEL --bus URL --serve`): it subscribes to Specus's subject on the NATS
//! server, builds the scene graph from the messages that arrive, and writes each frame when the
//! world says its scene graph is complete (a `Tick` mark), until the world's end mark. Any number of
//! watchers may follow one world (NATS delivers to every subscriber). A watcher started before the
//! world sees it from its start; one started while the world runs joins it with `--join`: it asks
//! the world for the session so far, builds the scene from it, and writes the frames from then on
//! (`crate::bus_link` has the protocol).
//!
//! With `--avatar` the joiner comes as a visitor with an ultranaut of its own: the world makes it an
//! avatar (`_visitor_` in the world's tabulae), the watcher draws the world through the avatar's
//! camera ([`SceneGraph::set_viewpoint`]), and the keys and pointer of `--input` (the script of
//! `play --input`, its frame numbers counted from the first frame this watcher draws) go on the
//! visitor's own input subject (`--name`, `ultraport::bus_visitors`) after that frame is drawn; the others see the avatar move in the scene graph
//! the world publishes. `--frames N` leaves after N frames, and the world deletes the avatar.

use std::collections::HashMap;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use ermes::nats::{NatsAuth, NatsBus};
use ermes::{Address, Avatar, Envelope, Message, SessionMark};
use specus::scene::SceneGraph;
use ultraport::session::{NUCLEUS, Output, SPECUS, write_frame};

#[derive(Debug, clap::Args)]
pub struct WatchArgs {
    /// The NATS server the world publishes on (`nats://HOST:PORT`; credentials from
    /// `ULTRAPORT_NATS_TOKEN` or `ULTRAPORT_NATS_USER` and `_PASSWORD`).
    #[arg(long, value_name = "URL")]
    pub bus: String,
    /// Where to write frame-NNNN.png.
    #[arg(long)]
    pub out: PathBuf,
    /// How long to wait for the world to start, and for each message after (seconds).
    #[arg(long, default_value_t = 60.0)]
    pub timeout: f64,
    /// Join a world that is already running: ask it for the session so far, then write the frames
    /// that follow.
    #[arg(long)]
    pub join: bool,
    /// With --join: come as a visitor with an avatar of your own, and draw the world through its
    /// camera.
    #[arg(long, requires = "join")]
    pub avatar: bool,
    /// With --avatar: send the avatar the timed keys and pointer of this script (the format of
    /// `play --input`; frame 0 is the first frame this watcher draws).
    #[arg(long, value_name = "FILE", requires = "avatar")]
    pub input: Option<PathBuf>,
    /// With --avatar: the visitor's name (default: $ULTRAPORT_NATS_USER): its join and its input
    /// go on subjects of this name (`ermes.v<version>.visitor.NAME.*`), which a server's
    /// permissions can reserve to the user of that name.
    #[arg(long, requires = "avatar")]
    pub name: Option<String>,
    /// Leave after drawing this many frames (with --avatar, the world then deletes the avatar).
    #[arg(long)]
    pub frames: Option<u64>,
}

/// What the watcher has built from the messages so far.
struct Watcher<'a> {
    url: &'a str,
    out: &'a std::path::Path,
    scene: SceneGraph,
    output: Option<Output>,
    written: u64,
    messages: u64,
    /// The last frame whose tick came: frames come once each, in order.
    last_frame: Option<u64>,
}

impl Watcher<'_> {
    /// Takes one envelope; `past` for the session so far of a late join (its frames are not
    /// drawn). Returns the end mark's frame count once the world has ended.
    fn take(&mut self, e: Envelope, past: bool) -> Result<Option<u64>> {
        let url = self.url;
        match e.body {
            Message::Session(mark) => match *mark {
                SessionMark::Start {
                    width,
                    height,
                    channel,
                    ..
                } => {
                    println!("watch: {channel} at {width}x{height}");
                    self.output = Some(Output::new(
                        width,
                        height,
                        specus::scene::Anchoring::Camera,
                    )?);
                    self.scene = SceneGraph::new();
                    self.last_frame = None;
                }
                SessionMark::End { frames, scene_hash } => {
                    if self.scene.scene_hash() != scene_hash {
                        bail!(
                            "the scene graph built from {url} differs from the world's at its end (hash {:016x}, the world's {scene_hash:016x})",
                            self.scene.scene_hash()
                        );
                    }
                    return Ok(Some(frames));
                }
                SessionMark::Join { .. }
                | SessionMark::Joined { .. }
                | SessionMark::Visit { .. }
                | SessionMark::Leave { .. }
                | SessionMark::Parts { .. }
                | SessionMark::PartLost { .. }
                | SessionMark::Hosting { .. } => {}
            },
            Message::Sg(msg) => {
                self.messages += 1;
                self.scene
                    .apply(&msg)
                    .with_context(|| format!("Ermes message #{} from {url}", e.seq))?;
            }
            Message::Tick(tick) => {
                match self.last_frame {
                    Some(last) if tick.frame <= last => {
                        bail!(
                            "frame {} came again from {url} after frame {last}",
                            tick.frame
                        )
                    }
                    Some(last) if tick.frame > last + 1 => bail!(
                        "frames {} to {} never came from {url} (lost on the way)",
                        last + 1,
                        tick.frame - 1
                    ),
                    _ => self.last_frame = Some(tick.frame),
                }
                if past {
                    return Ok(None);
                }
                let Some(out) = self.output.as_mut() else {
                    bail!("a frame came from {url} before the world's start");
                };
                let image = out.render(&self.scene)?;
                write_frame(self.out, tick.frame, &image)?;
                self.written += 1;
            }
            _ => {}
        }
        Ok(None)
    }
}

pub fn watch(args: &WatchArgs) -> Result<()> {
    let url = &args.bus;
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("creating {}", args.out.display()))?;
    let bus = NatsBus::connect(url, &NatsAuth::from_env(), "ermes")
        .with_context(|| format!("--bus {url}"))?;
    let mut inbox = bus
        .subscribe(SPECUS)
        .with_context(|| format!("--bus {url}: subscribing Specus"))?;
    // Said once the subscription is in place, so that a script may start the world after it.
    println!("watch: listening on {url}");
    let timeout = Duration::from_secs_f64(args.timeout.max(0.1));
    let mut w = Watcher {
        url,
        out: &args.out,
        scene: SceneGraph::new(),
        output: None,
        written: 0,
        messages: 0,
        last_frame: None,
    };
    let started = Instant::now();
    // The last sequence number of each sender in the session so far (a late join): live envelopes
    // up to it were already taken.
    let mut had: HashMap<Address, u64> = HashMap::new();
    let script = match &args.input {
        Some(path) => ultraport::input_script::load(path)?,
        None => Vec::new(),
    };
    let mut avatar = None;
    let name = match (&args.name, args.avatar) {
        (Some(n), _) => Some(n.clone()),
        (None, true) => Some(std::env::var("ULTRAPORT_NATS_USER").map_err(|_| {
            anyhow::anyhow!("--avatar: give the visitor's --name (or ULTRAPORT_NATS_USER)")
        })?),
        (None, false) => None,
    };
    // A visitor's own subjects: where it asks for its avatar and sends its input.
    let subjects = match &name {
        Some(n) => Some((
            bus.visitor_subject(n, "join")
                .with_context(|| format!("--name {n}"))?,
            bus.visitor_subject(n, "input")
                .with_context(|| format!("--name {n}"))?,
        )),
        None => None,
    };
    if args.join {
        let ask_on = subjects.as_ref().map(|(j, _)| j.as_str());
        let joined = join(&bus, &mut w, timeout, ask_on)?;
        had = joined.0;
        avatar = joined.1;
        if let Some(a) = avatar {
            w.scene.set_viewpoint(a.camera);
            println!(
                "watch: visitor {} with avatar tabula {}{}",
                a.visitor,
                a.tabula.0,
                a.camera.map_or(
                    " (no camera of its own: the world's view)".into(),
                    |c| format!(", seeing through camera {c}")
                )
            );
        } else if args.avatar {
            println!("watch: the world made no avatar (it has no _visitor_); watching only");
        }
    }
    let mut visitor = avatar.zip(subjects).map(|(a, (_, input))| VisitorLink {
        avatar: a,
        subject: input,
        sent: 0,
    });
    loop {
        let Some(incoming) = bus.recv(&mut inbox, timeout)? else {
            bail!(
                "nothing came from {url} for {:.0} s ({} frames written)",
                timeout.as_secs_f64(),
                w.written
            );
        };
        if inbox.rejected() > 0 {
            bail!(
                "{} malformed or foreign packets on Specus's subject at {url} ({})",
                inbox.rejected(),
                inbox.last_rejection().unwrap_or("")
            );
        }
        let e = incoming.envelope;
        if had.get(&e.from).is_some_and(|&last| e.seq <= last) {
            continue;
        }
        let written = w.written;
        let ended = w.take(e, false)?;
        if w.written > written {
            // Frame `drawn` of this watcher is written: its script's events go out now.
            let drawn = w.written - 1;
            if let Some(v) = visitor.as_mut() {
                for event in script.iter().filter(|i| i.frame == drawn) {
                    v.send(&bus, Message::Input(Box::new(event.input.clone())))?;
                }
            }
            if args.frames.is_some_and(|n| w.written >= n) {
                if let Some(v) = visitor.as_mut() {
                    let leave = SessionMark::Leave {
                        visitor: v.avatar.visitor,
                    };
                    v.send(&bus, Message::Session(Box::new(leave)))?;
                }
                println!(
                    "watched {} frames, {} scene-graph messages in {:.1} s; left",
                    w.written,
                    w.messages,
                    started.elapsed().as_secs_f64()
                );
                return Ok(());
            }
        }
        if let Some(frames) = ended {
            println!(
                "watched {} of {frames} frames, {} scene-graph messages in {:.1} s; the scene graph matches the world's",
                w.written,
                w.messages,
                started.elapsed().as_secs_f64()
            );
            return Ok(());
        }
    }
}

/// How long a joiner waits for the world's answer to start before it asks again.
const ASK_AGAIN: Duration = Duration::from_secs(1);

/// A visitor's leg to its avatar: what it sends goes on the visitor's input subject, from the
/// avatar's address, numbered.
struct VisitorLink {
    avatar: Avatar,
    subject: String,
    sent: u64,
}

impl VisitorLink {
    fn send(&mut self, bus: &NatsBus, body: Message) -> Result<()> {
        self.sent += 1;
        let e = Envelope {
            seq: self.sent,
            from: Address::Tabula(self.avatar.tabula),
            to: NUCLEUS,
            body,
        };
        let url = bus.url().to_string();
        bus.publish_on(&self.subject, &e, None)
            .with_context(|| format!("{url}: sending to avatar {}", self.avatar.tabula.0))?;
        bus.flush()
            .with_context(|| format!("{url}: sending to avatar {}", self.avatar.tabula.0))?;
        Ok(())
    }
}

/// What a join brought: each sender's last sequence number in the session so far, and the
/// avatar the world made (with `avatar`).
type Joined = (HashMap<Address, u64>, Option<Avatar>);

/// Asks the running world for the session so far and takes it; `visitor`: asked on this
/// visitor's join subject, for an avatar.
fn join(
    bus: &NatsBus,
    w: &mut Watcher<'_>,
    timeout: Duration,
    visitor: Option<&str>,
) -> Result<Joined> {
    let avatar = visitor.is_some();
    let url = w.url;
    let (reply, mut answers) = bus
        .reply_inbox(SPECUS)
        .with_context(|| format!("--bus {url}: a reply subject for the join"))?;
    let ask = Envelope {
        seq: 0,
        from: SPECUS,
        to: NUCLEUS,
        body: Message::Session(Box::new(SessionMark::Join { avatar })),
    };
    let mut had = HashMap::new();
    let mut taken = 0u64;
    // Asked again each second until the answer starts, in case the world is not running yet;
    // the same request (its reply subject) is taken once by the world.
    let started = Instant::now();
    let mut asked: Option<Instant> = None;
    loop {
        if taken == 0 && asked.is_none_or(|t| t.elapsed() >= ASK_AGAIN) {
            match visitor {
                Some(subject) => bus.publish_on(subject, &ask, Some(&reply)),
                None => bus.publish_request(&ask, &reply),
            }
            .with_context(|| format!("--bus {url}: asking to join"))?;
            asked = Some(Instant::now());
        }
        let wait = if taken == 0 {
            ASK_AGAIN.min(timeout.saturating_sub(started.elapsed()))
        } else {
            timeout
        };
        let Some(incoming) = bus.recv(&mut answers, wait)? else {
            if taken == 0 && started.elapsed() < timeout {
                continue;
            }
            bail!(
                "no world running at {url} answered the join within {:.0} s ({taken} envelopes came)",
                timeout.as_secs_f64()
            );
        };
        let e = incoming.envelope;
        if let Message::Session(mark) = &e.body
            && let SessionMark::Joined {
                envelopes,
                ref upto,
                avatar: made,
            } = **mark
        {
            if envelopes != taken || answers.rejected() > 0 {
                bail!(
                    "joining at {url}: the world sent {envelopes} envelopes of its session so far, {taken} came ({} rejected)",
                    answers.rejected()
                );
            }
            println!("watch: joined after {taken} envelopes");
            had.extend(upto.iter().copied());
            return Ok((had, made));
        }
        taken += 1;
        if w.take(e, true)?.is_some() {
            bail!("joining at {url}: the world had already ended");
        }
    }
}
