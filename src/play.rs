//! Scripted channel playback: the Nucleus runs the channel's tabulae tick by tick, their scene-graph
//! messages go through Ermes to the Specus scene graph, and each frame is rendered off-screen to a PNG.
//! `--record` also writes the session to an Ermes log for `ultraport replay`; `--video` encodes the
//! frames into an H.264 video, and a run ends with a summary (see [`crate::play_output`]).
//! `--from`/`--to` (or `--frames`) choose the frames written; the ones before are played, their
//! ticks run, but not rendered.
//!
//! `--tabula legion/name [--db PATH]` plays a tabula from the local store instead of a channel: the
//! tabula and everything it references are loaded (`Store::tabularium_for`) and it is started as the
//! root cellula, at 640x480 and 2 frames per second of simulation time unless told otherwise. An
//! imported model plays through its view tabula (`<legion>/View`). `--record` records such a session
//! too: its start names the store and the tabula (`stored-tabula:PATH`), and `replay` loads them
//! again from there.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use ermes::SessionMark;
use nucleus::Channel;
use nucleus::generation::MachineProbe;

use ultraport::session::{self, Output, Recorder, Session};

use crate::play_output::{FrameSink, VideoWriter};

/// Simulation time per played frame of a tabula from the store (as channel 1's).
const TABULA_FPS: f64 = 2.0;

#[derive(Debug, clap::Args)]
pub struct PlayArgs {
    /// The channel: its folder (holding channel.toml), e.g. channels/001-boxes, or its number, e.g.
    /// 2, to play it from the store (see `legion build`).
    #[arg(required_unless_present = "tabula", conflicts_with = "tabula")]
    pub channel: Option<String>,
    /// Play this tabula (`legion/name`) from the store instead of a channel.
    #[arg(long)]
    pub tabula: Option<String>,
    /// The store file for --tabula or a channel number (default:
    /// $XDG_DATA_HOME/ultraport/tabularium.redb).
    #[arg(long)]
    pub db: Option<PathBuf>,
    /// With a channel number: first fetch what the store lacks of the channel from this Primum
    /// Tabularium (`tabularium serve`); it then plays offline too.
    #[arg(long, value_name = "URL")]
    pub remote: Option<String>,
    /// Send the scene-graph messages from the Nucleus to Specus through this NATS server
    /// (`nats://HOST:PORT`; credentials from `ULTRAPORT_NATS_TOKEN` or `ULTRAPORT_NATS_USER` and
    /// `_PASSWORD`) instead of in process; what is drawn is what came back from the server.
    #[arg(long, value_name = "URL")]
    pub bus: Option<String>,
    /// With --bus: run only the world, publishing its scene graph for `ultraport watch` processes
    /// (which render it; started before, or joining later with `watch --join`); nothing is
    /// rendered here. The world is live: its frames go out at --rate per wall-clock second; a
    /// watcher more than 8 192 messages behind loses messages, which its end check reports.
    #[arg(long, requires = "bus", conflicts_with_all = ["out", "video"])]
    pub serve: bool,
    /// With --serve: frames per wall-clock second (default 50, the seed's 20 ms display period;
    /// independent of --fps, the simulation time a frame stands for). 0: as fast as it can.
    #[arg(long, default_value_t = 50.0, requires = "serve")]
    pub rate: f64,
    /// With --serve: spread the Nucleus over processes — the instances of this tabula
    /// (`legion/name`, repeatable) and their cellula subtrees run in `ultraport nucleus --part K`
    /// processes instead of this one (round robin over --parts).
    #[arg(long = "delegate", value_name = "LEGION/NAME", requires = "serve")]
    pub delegate: Vec<String>,
    /// With --delegate: how many Nucleus parts to wait for before the world starts.
    #[arg(long, default_value_t = 1, requires = "delegate")]
    pub parts: u16,
    /// With --delegate: seconds to wait for the parts to come, and for each part at each frame
    /// before it is called lost (its cellulae then marked unavailable).
    #[arg(long, default_value_t = 10.0, requires = "delegate")]
    pub part_timeout: f64,
    /// The tier that runs the tabulae's Carmina C: the interpreter, or native code compiled
    /// with Cranelift (the same messages, traps and instruction counts; a recording replays the
    /// same on either).
    #[arg(long, value_enum, default_value_t = crate::carmina::TierArg::Interpreter)]
    pub tier: crate::carmina::TierArg,
    /// How many frames to write, from --from on (the frames before it are played, not rendered).
    #[arg(long, default_value_t = 3, conflicts_with = "to")]
    pub frames: u64,
    /// The first frame to write (frame numbers count from 0 at the channel's start).
    #[arg(long, default_value_t = 0)]
    pub from: u64,
    /// The last frame to write (instead of --frames).
    #[arg(long)]
    pub to: Option<u64>,
    /// Frames per second of simulation time (default: the channel's), also the video's rate.
    #[arg(long)]
    pub fps: Option<f64>,
    /// Where to write frame-NNNN.png.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Also encode the written frames into this H.264 video (needs `ffmpeg` on PATH).
    #[arg(long, value_name = "FILE.mp4")]
    pub video: Option<PathBuf>,
    /// Image size, WIDTHxHEIGHT (default: the channel's).
    #[arg(long, value_name = "WxH", value_parser = parse_size, conflicts_with_all = ["width", "height"])]
    pub size: Option<(u32, u32)>,
    /// Image width (default: the channel's).
    #[arg(long)]
    pub width: Option<u32>,
    /// Image height (default: the channel's).
    #[arg(long)]
    pub height: Option<u32>,
    /// Record the session (inputs and scene-graph messages) to this Ermes log.
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// Adapt the generation budget to each period's timings against the 50 Hz target (as the viewer
    /// does); the timings are then inputs and are recorded, so replay reproduces the run. Off by
    /// default, so that frames do not depend on the machine's speed.
    #[arg(long)]
    pub adaptive: bool,
    /// Pick pixel X,Y of frame FRAME (FRAME:X:Y, repeatable): the tabula under it gets a
    /// PickReply and runs `_pick_(u32 node, u32 x, u32 y)`; recorded, so replay repeats it.
    #[arg(long = "pick", value_name = "FRAME:X:Y")]
    pub picks: Vec<ultraport::session::PickAt>,
    /// Feed the timed key and pointer events of this script (one per line: `FRAME key CODE
    /// down|up` or `FRAME pointer X Y BUTTONS`; see `src/input_script.rs`); recorded, so replay
    /// repeats them.
    #[arg(long, value_name = "FILE")]
    pub input: Option<PathBuf>,
    /// Where transforms are composed: `camera` (the default: along the tree path from the camera's
    /// group, seed C5) or `root` (through the root's coordinates, as naive engines do; only to show
    /// the precision that loses, e.g. on channels/003-orrery).
    #[arg(long, value_enum, default_value_t = Compose::Camera)]
    pub compose: Compose,
    /// Where finished SH precomputation is kept between runs, so that a second run of the same
    /// world starts refined (default: $XDG_CACHE_HOME/ultraport/sh).
    #[arg(long, value_name = "DIR", conflicts_with = "no_sh_store")]
    pub sh_store: Option<PathBuf>,
    /// Neither read nor write the SH store (always precompute).
    #[arg(long)]
    pub no_sh_store: bool,
}

/// `--size WxH`: two sizes within 1..=16384.
fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("{s:?} is not WIDTHxHEIGHT, e.g. 1920x1080"))?;
    let side = |v: &str| -> Result<u32, String> {
        match v.trim().parse::<u32>() {
            Ok(n) if (1..=16384).contains(&n) => Ok(n),
            _ => Err(format!("{v:?} in {s:?} is not a size within 1..16384")),
        }
    };
    Ok((side(w)?, side(h)?))
}

impl PlayArgs {
    /// The image size asked for: `--size`, else `--width` / `--height`.
    fn size(&self) -> (Option<u32>, Option<u32>) {
        match self.size {
            Some((w, h)) => (Some(w), Some(h)),
            None => (self.width, self.height),
        }
    }

    /// The frames written, first and last (inclusive).
    fn range(&self) -> Result<(u64, u64)> {
        let last = match self.to {
            Some(to) if to < self.from => bail!("--to {to} is before --from {}", self.from),
            Some(to) => to,
            None if self.frames == 0 => bail!("--frames 0 writes nothing"),
            None => self.from + self.frames - 1,
        };
        Ok((self.from, last))
    }

    fn fps(&self) -> Result<Option<f64>> {
        match self.fps {
            Some(f) if !(f.is_finite() && f > 0.0 && f <= 1000.0) => {
                bail!("--fps {f} is not within (0, 1000]")
            }
            f => Ok(f),
        }
    }
}

/// `play --compose`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Compose {
    Camera,
    Root,
}

impl Compose {
    fn anchoring(self) -> specus::scene::Anchoring {
        match self {
            Compose::Camera => specus::scene::Anchoring::Camera,
            Compose::Root => specus::scene::Anchoring::Root,
        }
    }
}

pub fn play(args: &PlayArgs) -> Result<()> {
    if args.out.is_none() && args.video.is_none() && args.record.is_none() && !args.serve {
        anyhow::bail!(
            "nothing to do: give --out DIR to write frames, --video FILE.mp4, --record FILE to record, --bus URL --serve to serve watchers, or several"
        );
    }
    let range = args.range()?;
    let fps = args.fps()?;
    if let Some(tabula) = &args.tabula {
        if !args.delegate.is_empty() {
            bail!(
                "--delegate spreads a channel's Nucleus over processes; give a channel, not --tabula"
            );
        }
        return play_tabula(args, tabula, range, fps);
    }
    let Some(channel_arg) = &args.channel else {
        bail!("give a channel folder or --tabula legion/name");
    };
    // Load first, so a bad channel fails before any GPU or file work.
    let folder = PathBuf::from(channel_arg);
    let channel = match channel_arg.parse::<u32>() {
        Ok(number) if !folder.is_dir() => {
            let db = crate::legion_cmd::db_path(args.db.as_ref())?;
            crate::stored_channel::load(&db, number, args.remote.as_deref())?
        }
        _ => {
            if !folder.is_dir() {
                bail!("no such channel folder: {channel_arg}");
            }
            if args.remote.is_some() {
                bail!("--remote fetches a channel by number; {channel_arg} is a folder");
            }
            Channel::load(&folder)?
        }
    };
    let mut channel = channel;
    if let Some(f) = fps {
        channel.config.fps = f;
    }
    let channel_dir = channel.dir.clone();
    let channel_dir = &channel_dir;
    let config = channel.config.clone();
    let size = args.size();
    let (width, height) = (
        size.0.unwrap_or(config.width),
        size.1.unwrap_or(config.height),
    );
    let mut sink = frame_sink(args, (width, height), config.fps, range)?;
    let mut recorder = args.record.as_deref().map(Recorder::create).transpose()?;
    let mut record = |e| match recorder.as_mut() {
        Some(r) => r.write(&e),
        None => Ok(()),
    };
    let machine = machine(sink.output.as_ref());
    let played = range.1 + 1;
    session::play_session(
        channel_dir,
        channel,
        played,
        size,
        session::PlayOptions {
            adaptive: args.adaptive,
            picks: args.picks.clone(),
            inputs: inputs(args)?,
            machine,
            bus: args.bus.clone(),
            serve: args.serve.then_some(args.rate),
            delegate: args.delegate.clone(),
            parts: args.parts,
            part_timeout: part_timeout(args.part_timeout)?,
            tier: args.tier.tier(),
        },
        &mut record,
        &mut |frame, scene, budget| sink.frame(frame, scene, budget),
    )?;
    if let Some(r) = recorder {
        r.finish()?;
    }
    sink.finish(played)
}

/// `--part-timeout`: positive seconds.
fn part_timeout(s: f64) -> Result<std::time::Duration> {
    if !(s.is_finite() && s > 0.0 && s <= 3600.0) {
        bail!("--part-timeout {s}: give seconds within (0, 3600]");
    }
    Ok(std::time::Duration::from_secs_f64(s))
}

/// The events of `--input`, if given (a bad script fails before anything is played).
fn inputs(args: &PlayArgs) -> Result<Vec<ultraport::input_script::InputAt>> {
    match &args.input {
        Some(path) => Ok(ultraport::input_script::load(path)?),
        None => Ok(Vec::new()),
    }
}

/// The machine the generation budget is probed from: this host, and the GPU when rendering.
fn machine(output: Option<&Output>) -> MachineProbe {
    let host = MachineProbe::host();
    match output {
        Some(o) => host.with_gpu(o.gpu_limits()),
        None => host,
    }
}

/// Where the frames of `args` go as they are played: rendered when there is `--out` or `--video`,
/// written from the range's first frame on. The video (and so a missing `ffmpeg`) is started
/// before anything is played.
fn frame_sink(
    args: &PlayArgs,
    (width, height): (u32, u32),
    fps: f64,
    range: (u64, u64),
) -> Result<FrameSink> {
    if let Some(dir) = &args.out {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let video = args
        .video
        .as_deref()
        .map(|v| VideoWriter::start(v, width, height, fps))
        .transpose()?;
    let output = if args.out.is_some() || video.is_some() {
        let mut output = Output::new(width, height, args.compose.anchoring())?;
        output.set_sh_store(ultraport::sh_store::store_dir(
            args.sh_store.as_deref(),
            args.no_sh_store,
        ));
        Some(output)
    } else {
        None
    };
    FrameSink::new(output, args.out.clone(), video, range)
}

/// `play --tabula legion/name`: a tabula and its references from the store.
fn play_tabula(
    args: &PlayArgs,
    qualified: &str,
    range: (u64, u64),
    fps: Option<f64>,
) -> Result<()> {
    let path = crate::legion_cmd::db_path(args.db.as_ref())?;
    // Load everything before any GPU work.
    let (tabularium, serial) = crate::stored_channel::load_tabula(&path, qualified)?;
    let size = args.size();
    let (width, height) = (size.0.unwrap_or(640), size.1.unwrap_or(480));
    let fps = fps.unwrap_or(TABULA_FPS);
    let mut sink = frame_sink(args, (width, height), fps, range)?;
    let machine = machine(sink.output.as_ref());
    let (mut session, startup) = Session::start_tabula(
        tabularium,
        serial,
        qualified,
        fps,
        machine.budget(),
        args.tier.tier(),
    )?;
    session.adaptive = args.adaptive;
    session.picks = args.picks.clone();
    session.inputs = inputs(args)?;
    if let Some(url) = &args.bus {
        session.link = Some(if args.serve {
            ultraport::bus_link::SpecusLink::serve(url, args.rate)?
        } else {
            ultraport::bus_link::SpecusLink::connect(url)?
        });
    }
    let start = SessionMark::Start {
        // Absolute, so that `replay` finds the store from any folder.
        channel: format!(
            "{}{}",
            crate::replay::STORED_TABULA,
            std::fs::canonicalize(&path)
                .unwrap_or(path.clone())
                .display()
        ),
        root: qualified.to_string(),
        width,
        height,
        fps,
        budget: session.budget.0,
    };
    let played = range.1 + 1;
    let mut recorder = args.record.as_deref().map(Recorder::create).transpose()?;
    session::play_started(
        session,
        startup,
        start,
        played,
        &mut |e| match recorder.as_mut() {
            Some(r) => r.write(&e),
            None => Ok(()),
        },
        &mut |frame, scene, budget| sink.frame(frame, scene, budget),
    )?;
    if let Some(r) = recorder {
        r.finish()?;
    }
    sink.finish(played)
}
