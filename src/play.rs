//! Scripted channel playback: the Nucleus runs the channel's tabulae tick by tick, their scene-graph
//! messages go through Ermes to the Specus scene graph, and each frame is rendered off-screen to a PNG.
//! `--record` also writes the session to an Ermes log for `ultraport replay`.
//!
//! `--tabula legion/name [--db PATH]` plays a tabula from the local store instead of a channel: the
//! tabula and everything it references are loaded (`Store::tabularium_for`) and it is started as the
//! root cellula, at 640x480 and 2 frames per second of simulation time unless told otherwise. An
//! imported model plays through its view tabula (`<legion>/View`). Such sessions are not recorded yet
//! (replay re-creates a session from a channel folder).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use ermes::SessionMark;
use nucleus::Channel;
use nucleus::generation::MachineProbe;
use tabularium::Store;

use ultraport::session::{self, Output, Recorder, Session};

/// Simulation time per played frame of a tabula from the store (as channel 1's).
const TABULA_FPS: f64 = 2.0;

#[derive(Debug, clap::Args)]
pub struct PlayArgs {
    /// The channel: its folder (holding channel.toml), e.g. channels/001-boxes, or its number, e.g.
    /// 2, to play it from the store (see `legion build`).
    #[arg(required_unless_present = "tabula", conflicts_with = "tabula")]
    pub channel: Option<String>,
    /// Play this tabula (`legion/name`) from the store instead of a channel.
    #[arg(long, conflicts_with = "record")]
    pub tabula: Option<String>,
    /// The store file for --tabula or a channel number (default:
    /// $XDG_DATA_HOME/ultraport/tabularium.redb).
    #[arg(long)]
    pub db: Option<PathBuf>,
    /// With a channel number: first fetch what the store lacks of the channel from this Primum
    /// Tabularium (`tabularium serve`); it then plays offline too.
    #[arg(long, value_name = "URL")]
    pub remote: Option<String>,
    /// How many frames to play.
    #[arg(long, default_value_t = 3)]
    pub frames: u64,
    /// Where to write frame-NNNN.png.
    #[arg(long)]
    pub out: Option<PathBuf>,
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
    if args.out.is_none() && args.record.is_none() {
        anyhow::bail!(
            "nothing to do: give --out DIR to write frames, --record FILE to record, or both"
        );
    }
    if let Some(tabula) = &args.tabula {
        return play_tabula(args, tabula);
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
    let channel_dir = channel.dir.clone();
    let channel_dir = &channel_dir;
    let config = channel.config.clone();
    let (width, height) = (
        args.width.unwrap_or(config.width),
        args.height.unwrap_or(config.height),
    );
    let mut output = frame_writer(args, width, height)?;
    let mut recorder = args.record.as_deref().map(Recorder::create).transpose()?;
    let mut record = |e| match recorder.as_mut() {
        Some(r) => r.write(&e),
        None => Ok(()),
    };
    let machine = machine(output.as_ref());
    let mut on_frame = |frame, scene: &specus::SceneGraph| -> Result<()> {
        if let (Some(out), Some(dir)) = (output.as_mut(), &args.out) {
            let image = out
                .render(scene)
                .with_context(|| format!("rendering frame {frame}"))?;
            out.report_sh_store_errors();
            println!("{}", session::write_frame(dir, frame, &image)?.display());
        }
        Ok(())
    };
    session::play_session(
        channel_dir,
        channel,
        args.frames,
        (args.width, args.height),
        session::PlayOptions {
            adaptive: args.adaptive,
            picks: args.picks.clone(),
            inputs: inputs(args)?,
            machine,
        },
        &mut record,
        &mut on_frame,
    )?;
    if let Some(r) = recorder {
        r.finish()?;
    }
    if let Some(out) = &output {
        report_sh(out);
    }
    Ok(())
}

/// One line on the SH lighting of the run, if it had any.
fn report_sh(output: &Output) {
    let s = output.stats();
    if s.sh_vertices > 0 {
        eprintln!(
            "SH lighting: {} vertices, {} read from the store",
            s.sh_vertices, s.sh_stored
        );
    }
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

/// Renders the frames of `args` to `--out` as they are played.
fn frame_writer(args: &PlayArgs, width: u32, height: u32) -> Result<Option<Output>> {
    match &args.out {
        Some(dir) => {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
            let mut output = Output::new(width, height, args.compose.anchoring())?;
            output.set_sh_store(ultraport::sh_store::store_dir(
                args.sh_store.as_deref(),
                args.no_sh_store,
            ));
            Ok(Some(output))
        }
        None => Ok(None),
    }
}

/// `play --tabula legion/name`: a tabula and its references from the store.
fn play_tabula(args: &PlayArgs, qualified: &str) -> Result<()> {
    let path = crate::legion_cmd::db_path(args.db.as_ref())?;
    if !path.exists() {
        bail!(
            "no tabularium store at {} (import a model or build a legion first, or pass --db)",
            path.display()
        );
    }
    let (legion, name) = qualified
        .split_once('/')
        .with_context(|| format!("--tabula {qualified}: give it as legion/name"))?;
    let serial = tabularium::legion::serial_for(legion, name);
    // Load everything before any GPU work, from a read-only open that never writes the file.
    let (store, _repaired) = Store::open_read_only_repairing(&path)?;
    match store.get(serial, tabularium::Version::Latest)? {
        Some(r) if r.legion == legion && r.name == name => {}
        _ => bail!("no tabula `{qualified}` in {}", path.display()),
    }
    let tabularium = store
        .tabularium_for(serial)
        .with_context(|| format!("loading {qualified} from {}", path.display()))?;
    drop(store);
    let (width, height) = (args.width.unwrap_or(640), args.height.unwrap_or(480));
    let mut output = frame_writer(args, width, height)?;
    let machine = machine(output.as_ref());
    let (mut session, startup) =
        Session::start_tabula(tabularium, serial, qualified, TABULA_FPS, machine.budget())?;
    session.adaptive = args.adaptive;
    session.picks = args.picks.clone();
    session.inputs = inputs(args)?;
    let start = SessionMark::Start {
        channel: format!("tabularium:{}", path.display()),
        root: qualified.to_string(),
        width,
        height,
        fps: TABULA_FPS,
        budget: session.budget.0,
    };
    let mut on_frame = |frame, scene: &specus::SceneGraph| -> Result<()> {
        if let (Some(out), Some(dir)) = (output.as_mut(), &args.out) {
            let image = out
                .render(scene)
                .with_context(|| format!("rendering frame {frame}"))?;
            out.report_sh_store_errors();
            println!("{}", session::write_frame(dir, frame, &image)?.display());
        }
        Ok(())
    };
    session::play_started(
        session,
        startup,
        start,
        args.frames,
        &mut |_| Ok(()),
        &mut on_frame,
    )?;
    if let Some(out) = &output {
        report_sh(out);
    }
    Ok(())
}
