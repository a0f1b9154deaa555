//! `ultraport watch --bus URL --out DIR`: the Specus side of a world served by another process
//! (`ultraport play CHANNEL --bus URL --serve`): it subscribes to Specus's subject on the NATS
//! server, builds the scene graph from the messages that arrive, and writes each frame when the
//! world says its scene graph is complete (a `Tick` mark), until the world's end mark. Any number of
//! watchers may follow one world (NATS delivers to every subscriber). A watcher started before the
//! world sees it from its start; one started while the world runs joins it with `--join`: it asks
//! the world for the session so far, builds the scene from it, and writes the frames from then on
//! (`crate::bus_link` has the protocol).

use std::collections::HashMap;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use ermes::nats::{NatsAuth, NatsBus};
use ermes::{Address, Envelope, Message, SessionMark};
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
                SessionMark::Join | SessionMark::Joined { .. } => {}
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
    if args.join {
        had = join(&bus, &mut w, timeout)?;
    }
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
        if let Some(frames) = w.take(e, false)? {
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

/// Asks the running world for the session so far and takes it; returns each sender's last
/// sequence number in it.
fn join(bus: &NatsBus, w: &mut Watcher<'_>, timeout: Duration) -> Result<HashMap<Address, u64>> {
    let url = w.url;
    let (reply, mut answers) = bus
        .reply_inbox(SPECUS)
        .with_context(|| format!("--bus {url}: a reply subject for the join"))?;
    let ask = Envelope {
        seq: 0,
        from: SPECUS,
        to: NUCLEUS,
        body: Message::Session(Box::new(SessionMark::Join)),
    };
    bus.publish_request(&ask, &reply)
        .with_context(|| format!("--bus {url}: asking to join"))?;
    let mut had = HashMap::new();
    let mut taken = 0u64;
    loop {
        let Some(incoming) = bus.recv(&mut answers, timeout)? else {
            bail!(
                "no world running at {url} answered the join within {:.0} s ({taken} envelopes came)",
                timeout.as_secs_f64()
            );
        };
        let e = incoming.envelope;
        if let Message::Session(mark) = &e.body
            && let SessionMark::Joined { envelopes } = **mark
        {
            if envelopes != taken || answers.rejected() > 0 {
                bail!(
                    "joining at {url}: the world sent {envelopes} envelopes of its session so far, {taken} came ({} rejected)",
                    answers.rejected()
                );
            }
            println!("watch: joined after {taken} envelopes");
            return Ok(had);
        }
        taken += 1;
        had.insert(e.from, e.seq);
        if w.take(e, true)?.is_some() {
            bail!("joining at {url}: the world had already ended");
        }
    }
}
