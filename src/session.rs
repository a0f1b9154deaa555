//! A playback session: the Nucleus driven by ticks, its scene-graph messages applied to a Specus scene
//! graph, optionally rendered and optionally recorded to an Ermes log.
//!
//! A recording holds, in order: `SessionStart` (channel, root, settings), the scene-graph messages of
//! the start-up, then for each frame its `Tick` (the input) followed by the scene-graph messages it
//! produced, and finally `SessionEnd` with the frame count and the hash of the final scene graph. In a
//! log, an envelope's `seq` is its record index.
//!
//! Frames run on the time base ([`nucleus::timebase::TimeBase`], seed R1–R3): in each period the
//! Nucleus creates frame N+1 on a worker thread while this thread renders frame N; frame N+1's
//! messages are applied after both finish (the scene state is double-buffered by the messages). The
//! images and messages are the same as one-after-the-other, only overlapped. With
//! [`Session::adaptive`] each period's timings go to the Nucleus as an Ermes `Stats` message and adapt
//! its generation budget; they are then inputs, so they are recorded after the period's messages and
//! replay feeds them back at the same place. Without it (the default for scripted playback) the
//! budget stays the machine's, and output does not depend on how fast the machine is.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use ermes::{Address, Envelope, FrameStats, Message, SessionMark, Subsystem, Tick};
use nucleus::channel::ChannelConfig;
use nucleus::generation::{CostVector, GpuLimits, MachineProbe, Resource};
use nucleus::timebase::{TimeBase, TimeBaseConfig};
use nucleus::{Channel, Nucleus, NucleusLimits, sg_messages};
use specus::{FrameImage, Gpu, RenderSettings, Renderer, SceneGraph};

pub const NUCLEUS: Address = Address::Subsystem(Subsystem::Nucleus);
pub const SPECUS: Address = Address::Subsystem(Subsystem::Specus);

/// Writes the records of a session: [`SessionLog`](crate::session_log::SessionLog).
pub type Recorder = crate::session_log::SessionLog;

/// A rendering back end for a session.
#[derive(Debug)]
pub struct Output {
    gpu: Gpu,
    renderer: Renderer,
}

impl Output {
    /// What the Nucleus' machine probe learns of the GPU: the adapter's limits, whether it is a
    /// software rasteriser, and its memory — which wgpu does not report, so it is estimated as the
    /// largest buffer the adapter accepts, at most 8 GiB (0 for a software rasteriser).
    pub fn gpu_limits(&self) -> GpuLimits {
        let limits = self.gpu.adapter.limits();
        let software = self.gpu.adapter_info().device_type == "Cpu";
        GpuLimits {
            memory_bytes: if software {
                0
            } else {
                limits.max_buffer_size.min(8 << 30)
            },
            max_buffer_bytes: limits.max_buffer_size,
            max_texture_dimension_2d: limits.max_texture_dimension_2d,
            software,
        }
    }

    /// A headless output of `width` x `height`, composing transforms as `anchoring` says (the
    /// camera's group: path-relative, seed C5; the root only to show what that costs).
    pub fn new(width: u32, height: u32, anchoring: specus::scene::Anchoring) -> Result<Output> {
        let gpu = Gpu::headless()?;
        let settings = RenderSettings {
            anchoring,
            ..RenderSettings::new(width, height)
        };
        let renderer = Renderer::with_settings(&gpu, settings)?;
        Ok(Output { gpu, renderer })
    }

    /// Shows SH precomputation as it progresses (the viewer), or makes each frame wait for it (the
    /// default: playback frames do not depend on the machine's speed).
    pub fn set_sh_progressive(&mut self, on: bool) {
        self.renderer.set_sh_progressive(on);
    }

    /// Keeps finished SH precomputation in `dir` between runs and reads it back (see
    /// [`crate::sh_store::store_dir`]; `None`: nothing stored), and shows a progress bar while a
    /// frame waits for the precompute.
    pub fn set_sh_store(&mut self, dir: Option<PathBuf>) {
        self.renderer.set_sh_store(dir);
        self.renderer
            .set_sh_observer(Some(crate::sh_store::progress_observer()));
    }

    /// Reports on stderr the SH store files that could not be read (computed again) or written.
    pub fn report_sh_store_errors(&mut self) {
        for e in self.renderer.take_sh_store_errors() {
            eprintln!("warning: SH store: {e}");
        }
    }

    /// The device it renders with.
    pub fn gpu(&self) -> &Gpu {
        &self.gpu
    }

    /// The size it renders at.
    pub fn size(&self) -> (u32, u32) {
        let s = self.renderer.settings();
        (s.width, s.height)
    }

    /// Renders at `width` x `height` from the next frame on (node resources are kept).
    pub fn resize(&mut self, width: u32, height: u32) -> Result<()> {
        Ok(self.renderer.resize(&self.gpu, width, height)?)
    }

    /// A viewer's overrides of the scene's shadowers and fog and its debug views, from the next
    /// frame on.
    pub fn set_overrides(&mut self, overrides: specus::ViewOverrides) {
        self.renderer.set_overrides(overrides);
    }

    pub fn overrides(&self) -> specus::ViewOverrides {
        self.renderer.overrides()
    }

    /// Whether the wireframe debug view can be drawn on this GPU.
    pub fn has_wireframe(&self) -> bool {
        self.renderer.has_wireframe()
    }

    /// The renderer's counters for the last frame.
    pub fn stats(&self) -> specus::render::RenderStats {
        self.renderer.stats()
    }

    pub fn render(&mut self, scene: &SceneGraph) -> Result<FrameImage> {
        Ok(self.renderer.render(&self.gpu, scene)?)
    }
}

/// Writes a frame as `DIR/frame-NNNN.png`; returns the path.
pub fn write_frame(dir: &Path, frame: u64, image: &FrameImage) -> Result<PathBuf> {
    let path = dir.join(format!("frame-{frame:04}.png"));
    image::save_buffer(
        &path,
        &image.rgba8,
        image.width,
        image.height,
        image::ExtendedColorType::Rgba8,
    )
    .with_context(|| format!("writing {}", path.display()))?;
    Ok(path)
}

/// The Nucleus of a channel, started, with the scene graph its messages build.
#[derive(Debug)]
pub struct Session {
    pub nucleus: Nucleus,
    pub scene: SceneGraph,
    pub fps: f64,
    /// Send each period's timings to the Nucleus (see the module doc).
    pub adaptive: bool,
    /// Picks to make during playback.
    pub picks: Vec<PickAt>,
    /// Scripted input to deliver during playback (`play --input`).
    pub inputs: Vec<crate::input_script::InputAt>,
    /// The generation budget the Nucleus distributes (recorded in the start mark).
    pub budget: CostVector,
    /// `--bus`: scene-graph messages reach Specus through this NATS server.
    pub link: Option<crate::bus_link::SpecusLink>,
    /// The tabulae whose instances go to the Nucleus's parts (`--delegate`), and how many parts
    /// the world waited for.
    pub delegated: Vec<String>,
    pub parts: u16,
}

/// How a playback runs besides its channel: [`Session::adaptive`] and [`Session::picks`].
#[derive(Debug, Clone)]
pub struct PlayOptions {
    pub adaptive: bool,
    pub picks: Vec<PickAt>,
    pub inputs: Vec<crate::input_script::InputAt>,
    /// The machine the budget is probed from (the renderer's GPU included when there is one).
    pub machine: MachineProbe,
    /// `--bus URL`: Specus receives the scene graph through this NATS server.
    pub bus: Option<String>,
    /// `--serve`: with `bus`, the scene graph goes to `ultraport watch` processes instead, at
    /// this many frames per wall-clock second (`--rate`).
    pub serve: Option<f64>,
    /// `--delegate`: the tabulae whose instances `parts` Nucleus processes host.
    pub delegate: Vec<String>,
    pub parts: u16,
    /// How long the world waits for its parts to come, and for one at each step.
    pub part_timeout: std::time::Duration,
    /// `--tier`: what runs the tabulae's code.
    pub tier: psaltria::Tier,
}

impl Default for PlayOptions {
    fn default() -> Self {
        PlayOptions {
            adaptive: false,
            picks: Vec::new(),
            inputs: Vec::new(),
            machine: MachineProbe::host(),
            bus: None,
            serve: None,
            delegate: Vec::new(),
            parts: 0,
            part_timeout: std::time::Duration::from_secs(10),
            tier: psaltria::Tier::Interpreter,
        }
    }
}

/// A pick made during playback: at `frame` (after its messages are applied, before it is rendered),
/// pixel `(x, y)` of the played image. Recorded as `PickRequest` and `PickReply`, so replay repeats it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PickAt {
    pub frame: u64,
    pub x: u32,
    pub y: u32,
}

impl std::str::FromStr for PickAt {
    type Err = String;
    fn from_str(s: &str) -> Result<PickAt, String> {
        let parts: Vec<&str> = s.split(':').collect();
        let [f, x, y] = parts[..] else {
            return Err(format!("`{s}`: give a pick as FRAME:X:Y"));
        };
        let num = |v: &str| v.parse::<u64>().map_err(|e| format!("`{s}`: {v}: {e}"));
        let px = |v: &str| v.parse::<u32>().map_err(|e| format!("`{s}`: {v}: {e}"));
        Ok(PickAt {
            frame: num(f)?,
            x: px(x)?,
            y: px(y)?,
        })
    }
}

impl Session {
    /// Starts the channel's root tabula; returns the session, the channel's configuration and the
    /// start-up messages. The channel's Tabularium moves into the Nucleus.
    pub fn start(
        channel: Channel,
        machine: &MachineProbe,
    ) -> Result<(Session, ChannelConfig, Vec<Envelope>)> {
        let budget = channel.config.budget.apply(machine.budget());
        Self::start_budgeted(channel, budget)
    }

    /// As [`Session::start`], with the generation budget given (a recording's).
    pub fn start_budgeted(
        channel: Channel,
        budget: CostVector,
    ) -> Result<(Session, ChannelConfig, Vec<Envelope>)> {
        Self::start_delegating(channel, budget, &[], psaltria::Tier::Interpreter)
    }

    /// As [`Session::start_budgeted`], the instances of the tabulae `delegated` (`legion/name`)
    /// handed to the Nucleus's parts in other processes (`play --delegate`).
    pub fn start_delegating(
        channel: Channel,
        budget: CostVector,
        delegated: &[String],
        tier: psaltria::Tier,
    ) -> Result<(Session, ChannelConfig, Vec<Envelope>)> {
        let Channel {
            config, tabularium, ..
        } = channel;
        let root = tabularium.by_name(&config.root)?.serial;
        let limits = NucleusLimits {
            generation_budget: Some(budget),
            vm: psaltria::Limits {
                tier,
                ..psaltria::Limits::default()
            },
            ..NucleusLimits::default()
        };
        let serials = delegated
            .iter()
            .map(|name| Ok(tabularium.by_name(name)?.serial))
            .collect::<Result<Vec<_>>>()
            .context("--delegate")?;
        let mut nucleus = Nucleus::new(tabularium, limits);
        nucleus.delegate(serials);
        nucleus
            .start(root)
            .with_context(|| format!("starting channel {} ({})", config.number, config.title))?;
        let produced = nucleus.drain_outputs();
        let session = Session {
            nucleus,
            scene: SceneGraph::new(),
            fps: config.fps,
            adaptive: false,
            picks: Vec::new(),
            inputs: Vec::new(),
            budget,
            link: None,
            delegated: delegated.to_vec(),
            parts: 0,
        };
        Ok((session, config, produced))
    }

    /// Starts tabula `root` of `tabularium` (e.g. loaded from the store) as the root cellula; `what`
    /// names it in errors.
    pub fn start_tabula(
        tabularium: tabularium::Tabularium,
        root: tabularium::Serial,
        what: &str,
        fps: f64,
        budget: CostVector,
        tier: psaltria::Tier,
    ) -> Result<(Session, Vec<Envelope>)> {
        let limits = NucleusLimits {
            generation_budget: Some(budget),
            vm: psaltria::Limits {
                tier,
                ..psaltria::Limits::default()
            },
            ..NucleusLimits::default()
        };
        let mut nucleus = Nucleus::new(tabularium, limits);
        nucleus
            .start(root)
            .with_context(|| format!("starting tabula {what}"))?;
        let produced = nucleus.drain_outputs();
        let session = Session {
            nucleus,
            scene: SceneGraph::new(),
            fps,
            adaptive: false,
            picks: Vec::new(),
            inputs: Vec::new(),
            budget,
            link: None,
            delegated: Vec::new(),
            parts: 0,
        };
        Ok((session, produced))
    }

    pub fn tick_for(&self, frame: u64) -> Tick {
        Tick {
            frame,
            time_s: frame as f64 / self.fps,
        }
    }

    /// Runs one tick; returns the messages it produced (not yet applied).
    pub fn tick(&mut self, tick: Tick) -> Result<Vec<Envelope>> {
        self.nucleus
            .tick(tick)
            .with_context(|| format!("frame {}", tick.frame))?;
        Ok(self.nucleus.drain_outputs())
    }

    /// Picks pixel `(x, y)` of a `width x height` image of the current scene (its centre) and delivers
    /// the answer to the tabula under it; returns the reply and the messages its `_pick_` produced
    /// (not yet applied).
    pub fn pick(
        &mut self,
        x: u32,
        y: u32,
        width: u32,
        height: u32,
    ) -> Result<(Message, Vec<Envelope>)> {
        let hit = self
            .scene
            .pick(f64::from(x) + 0.5, f64::from(y) + 0.5, width, height)
            .with_context(|| format!("picking ({x}, {y})"))?;
        let reply = self.nucleus.pick_reply(x, y, hit.map(|h| h.mesh))?;
        Ok((reply, self.nucleus.drain_outputs()))
    }

    /// Applies scene-graph messages to the scene graph (with `--bus`, the ones that came back
    /// through the NATS server).
    pub fn apply(&mut self, frame: Option<u64>, envelopes: &[Envelope]) -> Result<()> {
        let relayed;
        let envelopes = match self.link.as_mut() {
            Some(link) => {
                let what = frame.map_or_else(|| "start-up".to_string(), |f| format!("frame {f}"));
                relayed = link.relay(envelopes, &what)?;
                &relayed[..]
            }
            None => envelopes,
        };
        for envelope in envelopes {
            if let Message::Sg(msg) = &envelope.body {
                self.scene.apply(msg).with_context(|| {
                    let when = frame
                        .map(|f| format!("frame {f}"))
                        .unwrap_or_else(|| "start-up".into());
                    format!(
                        "{when}: Ermes message #{} ({})",
                        envelope.seq,
                        msg.kind_name()
                    )
                })?;
            }
        }
        Ok(())
    }
}

/// Records what the Nucleus produced: the tabula messages delivered, from and to their tabulae,
/// then the scene-graph messages for Specus.
pub fn record_outputs(
    emit: &mut dyn FnMut(Address, Address, Message) -> Result<()>,
    produced: &[Envelope],
) -> Result<()> {
    for e in produced {
        if matches!(e.body, Message::User { .. }) {
            emit(e.from, e.to, e.body.clone())?;
        }
    }
    for m in sg_messages(produced) {
        emit(NUCLEUS, SPECUS, Message::Sg(m.clone()))?;
    }
    Ok(())
}

/// What the generation pass that produced a frame's scene had and spent (seed 4.1: two-pass
/// generation within the machine's resources).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct BudgetUse {
    pub budget: CostVector,
    pub spent: CostVector,
}

impl BudgetUse {
    /// The resource most used, as a fraction of its budget (resources with no budget left out);
    /// `None` when nothing has a budget.
    pub fn worst(&self) -> Option<(Resource, f64)> {
        Resource::ALL
            .iter()
            .filter(|r| self.budget.get(**r) > 0)
            .map(|r| (*r, self.spent.get(*r) as f64 / self.budget.get(*r) as f64))
            .max_by(|a, b| a.1.total_cmp(&b.1))
    }
}

/// Called after each frame's messages are applied: the frame, the scene, and the generation's
/// budget use.
pub type OnFrame<'a> = dyn FnMut(u64, &SceneGraph, BudgetUse) -> Result<()> + 'a;

/// Plays `frames` frames of `channel`, loaded from `channel_dir`: every record of the session goes to `record`
/// (in log order, numbered), and after each frame's messages are applied `on_frame` sees the scene.
/// `size` overrides the channel's image size; `options` as [`PlayOptions`]. Returns the final
/// scene-graph hash.
pub fn play_session(
    channel_dir: &Path,
    channel: Channel,
    frames: u64,
    size: (Option<u32>, Option<u32>),
    options: PlayOptions,
    record: &mut dyn FnMut(Envelope) -> Result<()>,
    on_frame: &mut OnFrame<'_>,
) -> Result<u64> {
    let budget = channel.config.budget.apply(options.machine.budget());
    let config = channel.config.clone();
    let start = SessionMark::Start {
        channel: channel_dir.display().to_string(),
        root: config.root.clone(),
        width: size.0.unwrap_or(config.width),
        height: size.1.unwrap_or(config.height),
        fps: config.fps,
        budget: budget.0,
    };
    // The link first: a world spread over processes waits for its parts before it starts.
    let link = match (&options.bus, options.serve) {
        (Some(url), Some(rate)) => Some(crate::bus_link::SpecusLink::serve(url, rate)?),
        (Some(url), None) => Some(crate::bus_link::SpecusLink::connect(url)?),
        (None, _) => None,
    };
    let mut link = link;
    if !options.delegate.is_empty() {
        match link.as_mut().filter(|l| l.serving()) {
            Some(l) if options.parts > 0 => {
                l.gather_parts(options.parts, &start, options.part_timeout)?
            }
            Some(_) => anyhow::bail!("--delegate needs --parts N (1 or more)"),
            None => anyhow::bail!(
                "--delegate spreads the Nucleus over processes: give --bus URL --serve"
            ),
        }
    }
    let (mut session, _, startup) =
        Session::start_delegating(channel, budget, &options.delegate, options.tier)?;
    session.adaptive = options.adaptive;
    session.picks = options.picks;
    session.inputs = options.inputs;
    session.link = link;
    session.parts = if options.delegate.is_empty() {
        0
    } else {
        options.parts
    };
    play_started(session, startup, start, frames, record, on_frame)
}

/// Plays `frames` frames of a started session: `start` (a `SessionMark::Start`) and the start-up
/// messages, then each frame's tick and messages, then the end mark, all to `record`. Returns the
/// final scene-graph hash.
pub fn play_started(
    mut session: Session,
    startup: Vec<Envelope>,
    start: SessionMark,
    frames: u64,
    record: &mut dyn FnMut(Envelope) -> Result<()>,
    on_frame: &mut OnFrame<'_>,
) -> Result<u64> {
    let mut seq = 0u64;
    let mut emit = |from, to, body| {
        let e = Envelope {
            seq,
            from,
            to,
            body,
        };
        seq += 1;
        record(e)
    };
    let size = match &start {
        SessionMark::Start { width, height, .. } => (*width, *height),
        _ => (0, 0),
    };
    if let Some(link) = session.link.as_mut().filter(|l| l.serving()) {
        link.mark(Message::Session(Box::new(start.clone())))?;
    }
    emit(NUCLEUS, NUCLEUS, Message::Session(Box::new(start)))?;
    if !session.delegated.is_empty() {
        let parts = Message::Session(Box::new(SessionMark::Parts {
            delegated: session.delegated.clone(),
            parts: session.parts,
        }));
        emit(NUCLEUS, NUCLEUS, parts)?;
    }
    // The picks and the scripted input of a frame, once its messages are applied.
    let picks = std::mem::take(&mut session.picks);
    let inputs = std::mem::take(&mut session.inputs);
    let pick_at = |session: &mut Session,
                   frame: u64,
                   emit: &mut dyn FnMut(Address, Address, Message) -> Result<()>|
     -> Result<()> {
        for i in inputs.iter().filter(|i| i.frame == frame) {
            emit(NUCLEUS, NUCLEUS, Message::Input(Box::new(i.input.clone())))?;
            session
                .nucleus
                .input(i.input.clone())
                .with_context(|| format!("frame {frame}: scripted input"))?;
            let produced = session.nucleus.drain_outputs();
            record_outputs(emit, &produced)?;
            session.apply(Some(frame), &produced)?;
        }
        for p in picks.iter().filter(|p| p.frame == frame) {
            emit(
                SPECUS,
                SPECUS,
                Message::PickRequest {
                    x: p.x,
                    y: p.y,
                    reply_to: NUCLEUS,
                },
            )?;
            let (reply, produced) = session.pick(p.x, p.y, size.0, size.1)?;
            emit(SPECUS, NUCLEUS, reply)?;
            record_outputs(emit, &produced)?;
            session.apply(Some(frame), &produced)?;
        }
        Ok(())
    };
    record_outputs(&mut emit, &startup)?;
    session.apply(None, &startup)?;
    crate::parts::step(&mut session, None, None, &mut emit)?;
    let mut time_base = TimeBase::new(TimeBaseConfig::default());
    if frames > 0 {
        let tick = session.tick_for(0);
        let produced = session.tick(tick)?;
        emit(NUCLEUS, NUCLEUS, Message::Tick(tick))?;
        record_outputs(&mut emit, &produced)?;
        session.apply(Some(0), &produced)?;
        pick_at(&mut session, 0, &mut emit)?;
        crate::parts::step(&mut session, Some(0), Some(tick), &mut emit)?;
    }
    for frame in 0..frames {
        // Create frame + 1 while rendering frame.
        let next = (frame + 1 < frames).then(|| session.tick_for(frame + 1));
        let (budget, spent) = session.nucleus.detail().spent();
        let budget_use = BudgetUse { budget, spent };
        let tick_now = session.tick_for(frame);
        // Serving: at the frame's wall-clock time, its visitors' requests, then the frame's scene
        // graph is complete and watchers draw it.
        crate::visitors::serve_visitors(&mut session, frame, &mut emit)?;
        crate::parts::step(&mut session, Some(frame), None, &mut emit)?;
        if let Some(link) = session.link.as_mut().filter(|l| l.serving()) {
            link.mark(Message::Tick(tick_now))?;
        }
        let Session { nucleus, scene, .. } = &mut session;
        let (created, rendered, stats) = time_base.run_period(
            || -> Result<Option<Vec<Envelope>>> {
                match next {
                    Some(tick) => {
                        nucleus
                            .tick(tick)
                            .with_context(|| format!("frame {}", tick.frame))?;
                        Ok(Some(nucleus.drain_outputs()))
                    }
                    None => Ok(None),
                }
            },
            || on_frame(frame, scene, budget_use),
        );
        rendered?;
        if let (Some(tick), Some(produced)) = (next, created?) {
            emit(NUCLEUS, NUCLEUS, Message::Tick(tick))?;
            record_outputs(&mut emit, &produced)?;
            session.apply(Some(tick.frame), &produced)?;
            pick_at(&mut session, tick.frame, &mut emit)?;
            crate::parts::step(&mut session, Some(tick.frame), Some(tick), &mut emit)?;
        }
        if session.adaptive {
            let stats = FrameStats {
                draw_calls: 0,
                triangles: 0,
                ..stats
            };
            emit(SPECUS, NUCLEUS, Message::Stats(Box::new(stats)))?;
            session.nucleus.post_stats(stats)?;
        }
    }
    if session.adaptive {
        eprintln!(
            "time base: {} of {frames} periods overran the {:.0} ms target; generation budget scale {:.2}",
            time_base.overruns(),
            time_base.config().period_s * 1e3,
            session.nucleus.detail().scale()
        );
    }
    let scene_hash = session.scene.scene_hash();
    if let Some(link) = session.link.as_mut() {
        if link.serving() {
            link.end_parts()?;
            link.mark(Message::Session(Box::new(SessionMark::End {
                frames,
                scene_hash,
            })))?;
        }
        eprintln!("{link}");
    }
    emit(
        NUCLEUS,
        NUCLEUS,
        Message::Session(Box::new(SessionMark::End { frames, scene_hash })),
    )?;
    Ok(scene_hash)
}
