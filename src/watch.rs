//! `ultraport watch --bus URL --out DIR`: the Specus side of a world served by another process
//! (`ultraport play CHANNEL --bus URL --serve`): it subscribes to Specus's subject on the NATS
//! server, builds the scene graph from the messages that arrive, and writes each frame when the
//! world says its scene graph is complete (a `Tick` mark), until the world's end mark. Any number of
//! watchers may follow one world (NATS delivers to every subscriber); a watcher must be listening
//! before the world starts (a late joiner has no scene to build on).

use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use ermes::nats::{NatsAuth, NatsBus};
use ermes::{Message, SessionMark};
use specus::scene::SceneGraph;
use ultraport::session::{Output, SPECUS, write_frame};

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
    let mut scene = SceneGraph::new();
    let mut output: Option<Output> = None;
    let (mut written, mut messages) = (0u64, 0u64);
    let started = Instant::now();
    loop {
        let Some(incoming) = bus.recv(&mut inbox, timeout)? else {
            bail!(
                "nothing came from {url} for {:.0} s ({written} frames written)",
                timeout.as_secs_f64()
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
        match e.body {
            Message::Session(mark) => match *mark {
                SessionMark::Start {
                    width,
                    height,
                    channel,
                    ..
                } => {
                    println!("watch: {channel} at {width}x{height}");
                    output = Some(Output::new(
                        width,
                        height,
                        specus::scene::Anchoring::Camera,
                    )?);
                    scene = SceneGraph::new();
                }
                SessionMark::End { frames, scene_hash } => {
                    if scene.scene_hash() != scene_hash {
                        bail!(
                            "the scene graph built from {url} differs from the world's at its end (hash {:016x}, the world's {scene_hash:016x})",
                            scene.scene_hash()
                        );
                    }
                    println!(
                        "watched {written} of {frames} frames, {messages} scene-graph messages in {:.1} s; the scene graph matches the world's",
                        started.elapsed().as_secs_f64()
                    );
                    return Ok(());
                }
            },
            Message::Sg(msg) => {
                messages += 1;
                scene
                    .apply(&msg)
                    .with_context(|| format!("Ermes message #{} from {url}", e.seq))?;
            }
            Message::Tick(tick) => {
                let Some(out) = output.as_mut() else {
                    bail!("a frame came from {url} before the world's start");
                };
                let image = out.render(&scene)?;
                write_frame(&args.out, tick.frame, &image)?;
                written += 1;
            }
            _ => {}
        }
    }
}
