//! `ultraport view [CHANNEL]`: the desktop ultranaut viewer (seed ch. 1, *Ultravisione*).
//!
//! A window (winit 0.30) over the same playback session as `play`: each displayed frame is a tick of
//! the live Nucleus at the wall-clock time since the channel started, then the input that arrived
//! since the last frame (keys for the tabulae, clicks, the ultranaut's view), then the frame rendered
//! off-screen by the Specus renderer exactly as `play` renders it — at the window's resolution, in the
//! channel's aspect — and shown through egui (egui-wgpu 0.38 on wgpu 30) beside the panels of
//! [`panels`].
//!
//! Channels are listed as on a television ([`catalogue`]) and switch without restarting. Tab takes
//! the camera: the [`ultranaut`] flies (W A S D, E, Q, Shift) and looks (drag) at a speed set by the
//! distance to the nearest surface, and Tab again eases back to the scripted camera. A click picks
//! through Specus; the tabula under it is described by the Nucleus (`DescribeTabula`) in the
//! inspector. F12 writes the current frame to a PNG; Escape quits.
//!
//! `--record FILE` records the session in the grammar of [`ultraport::session_log`] — ticks, keys,
//! picks and the ultranaut's views are its inputs — so `replay --check` repeats a viewer session
//! headless. `--frames N` quits after N frames and `--screenshot FILE` writes the last frame there (for
//! scripted runs, e.g. under Xvfb). With no display, or no adapter, it says so and points to `play`.

mod catalogue;
mod display;
mod panels;
pub(crate) mod ultranaut;

use std::path::PathBuf;
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};
use ermes::{Message, SessionMark, SgMessage, TabulaDescription, Tick, TunnelInput};
use ultraport::session::{NUCLEUS, Output, SPECUS, Session, record_outputs};
use ultraport::session_log::SessionLog;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{KeyCode, PhysicalKey};
use winit::window::WindowId;

use catalogue::{ChannelEntry, ChannelSource};
use display::{Display, GpuMemory};
use ultranaut::{Controls, Ultranaut};

/// The width of the side panel, physical pixels, when sizing the first window.
const PANEL_PX: u32 = 310;
/// Radians of look per point dragged.
const LOOK_PER_POINT: f64 = 0.004;

#[derive(Debug, clap::Args)]
pub struct ViewArgs {
    /// The channel to open: its folder (e.g. channels/003-orrery) or its number in the store
    /// (default: the first channel listed).
    pub channel: Option<String>,
    /// The folder of channel folders to list (default: the opened folder's parent, else ./channels).
    #[arg(long)]
    pub channels: Option<PathBuf>,
    /// The local store whose channels are listed (default: $XDG_DATA_HOME/ultraport/tabularium.redb).
    #[arg(long)]
    pub db: Option<PathBuf>,
    /// Also list the channels of this Primum Tabularium (`tabularium serve`), fetched when chosen.
    #[arg(long, value_name = "URL")]
    pub remote: Option<String>,
    /// Record the session (inputs and messages) to this Ermes log; `replay --check` repeats it.
    #[arg(long)]
    pub record: Option<PathBuf>,
    /// Quit after this many frames (default: when the window closes).
    #[arg(long)]
    pub frames: Option<u64>,
    /// Write the last frame shown to this PNG when quitting.
    #[arg(long)]
    pub screenshot: Option<PathBuf>,
}

/// The key code a tabula's `_key_` receives: ASCII capitals for letters and digits, 32 for space,
/// the arrows 37..40 as on the web; other keys are not sent.
fn key_code(key: KeyCode) -> Option<u32> {
    use KeyCode::*;
    let letters = [
        KeyA, KeyB, KeyC, KeyD, KeyE, KeyF, KeyG, KeyH, KeyI, KeyJ, KeyK, KeyL, KeyM, KeyN, KeyO,
        KeyP, KeyQ, KeyR, KeyS, KeyT, KeyU, KeyV, KeyW, KeyX, KeyY, KeyZ,
    ];
    let digits = [
        Digit0, Digit1, Digit2, Digit3, Digit4, Digit5, Digit6, Digit7, Digit8, Digit9,
    ];
    if let Some(i) = letters.iter().position(|k| *k == key) {
        return Some(65 + i as u32);
    }
    if let Some(i) = digits.iter().position(|k| *k == key) {
        return Some(48 + i as u32);
    }
    match key {
        Space => Some(32),
        ArrowLeft => Some(37),
        ArrowUp => Some(38),
        ArrowRight => Some(39),
        ArrowDown => Some(40),
        _ => None,
    }
}

/// Input that arrived between two frames, delivered after the next frame's tick (as `play`
/// delivers scripted input), so a replay renders the same frame.
#[derive(Debug, Clone, Copy)]
enum Pending {
    Key { code: u32, pressed: bool },
    Pick { x: u32, y: u32 },
}

/// The movement keys held while flying.
#[derive(Debug, Default, Clone, Copy)]
struct Held {
    forward: bool,
    back: bool,
    left: bool,
    right: bool,
    up: bool,
    down: bool,
    fast: bool,
}

impl Held {
    /// Sets the key's state; false when it is not a flying key.
    fn set(&mut self, key: KeyCode, down: bool) -> bool {
        let slot = match key {
            KeyCode::KeyW | KeyCode::ArrowUp => &mut self.forward,
            KeyCode::KeyS | KeyCode::ArrowDown => &mut self.back,
            KeyCode::KeyA | KeyCode::ArrowLeft => &mut self.left,
            KeyCode::KeyD | KeyCode::ArrowRight => &mut self.right,
            KeyCode::KeyE | KeyCode::PageUp => &mut self.up,
            KeyCode::KeyQ | KeyCode::PageDown => &mut self.down,
            KeyCode::ShiftLeft | KeyCode::ShiftRight => &mut self.fast,
            _ => return false,
        };
        *slot = down;
        true
    }

    fn controls(&self, look: (f64, f64)) -> Controls {
        let axis = |p: bool, n: bool| f64::from(u8::from(p)) - f64::from(u8::from(n));
        Controls {
            forward: axis(self.forward, self.back),
            right: axis(self.right, self.left),
            up: axis(self.up, self.down),
            fast: self.fast,
            yaw: look.0,
            pitch: look.1,
        }
    }
}

/// The channel playing: its session and renderer, and what the panels show of it.
struct Live {
    entry: ChannelEntry,
    session: Session,
    output: Output,
    title: String,
    /// The channel's image size: picks are recorded in its pixels.
    channel_size: (u32, u32),
    started: Instant,
    frame: u64,
    last: Option<specus::FrameImage>,
    frame_ms: Vec<f32>,
    tick_ms: f32,
    render_ms: f32,
}

impl Live {
    /// Starts `entry`; returns it with its start mark and start-up messages.
    fn start(entry: ChannelEntry) -> Result<(Live, SessionMark, Vec<ermes::Envelope>)> {
        let channel = entry.load()?;
        let (width, height) = (channel.config.width, channel.config.height);
        let mut output = Output::new(width, height, specus::scene::Anchoring::Camera).map_err(|e| {
            anyhow!(
                "the viewer has no GPU to render on: {e:#}\n(`ultraport play` renders the same channel \
                 headless to images once a driver is there; the software one is Debian's \
                 mesa-vulkan-drivers)"
            )
        })?;
        // The viewer shows SH precomputation as it goes (playback waits for it), and keeps the
        // finished result for the next run.
        output.set_sh_progressive(true);
        output.set_sh_store(ultraport::sh_store::store_dir(None, false));
        let machine = nucleus::generation::MachineProbe::host().with_gpu(output.gpu_limits());
        let (session, config, startup) = Session::start(channel, &machine)?;
        let start = SessionMark::Start {
            channel: entry.recording_name(),
            root: config.root.clone(),
            width,
            height,
            fps: config.fps,
            budget: session.budget.0,
        };
        let live = Live {
            entry,
            session,
            output,
            title: format!("channel {}: {}", config.number, config.title),
            channel_size: (width, height),
            started: Instant::now(),
            frame: 0,
            last: None,
            frame_ms: Vec::new(),
            tick_ms: 0.0,
            render_ms: 0.0,
        };
        Ok((live, start, startup))
    }
}

/// The viewer: the channel list, the live channel, its recording, the ultranaut and the window.
struct Viewer {
    args: ViewArgs,
    channels: Vec<ChannelEntry>,
    problems: Vec<String>,
    live: Live,
    log: Option<SessionLog>,
    seq: u64,
    display: Option<Display>,
    pending: Vec<Pending>,
    ultranaut: Option<Ultranaut>,
    held: Held,
    look: (f64, f64),
    speed: Option<f64>,
    inspected: Option<Result<TabulaDescription, String>>,
    status: String,
    last_step: Instant,
    /// The world's area in the window, physical pixels (the renderer follows it).
    world_area: (u32, u32),
    frames_shown: u64,
    /// Print the GPU memory after this many more frames (the world was resized).
    report_memory: Option<u32>,
    failure: Option<anyhow::Error>,
}

impl Viewer {
    fn emit(&mut self, from: ermes::Address, to: ermes::Address, body: Message) -> Result<()> {
        if let Some(log) = self.log.as_mut() {
            let e = ermes::Envelope {
                seq: self.seq,
                from,
                to,
                body,
            };
            log.write(&e)?;
        }
        self.seq += 1;
        Ok(())
    }

    /// Records what the Nucleus produced and applies it to the scene.
    fn take_outputs(&mut self, produced: &[ermes::Envelope]) -> Result<()> {
        self.record(produced)?;
        let frame = self.live.frame;
        self.live.session.apply(Some(frame), produced)
    }

    /// Records what the Nucleus produced (the tabula messages, then the scene-graph messages).
    fn record(&mut self, produced: &[ermes::Envelope]) -> Result<()> {
        let mut out = Vec::new();
        record_outputs(
            &mut |from, to, body| {
                out.push((from, to, body));
                Ok(())
            },
            produced,
        )?;
        for (from, to, body) in out {
            self.emit(from, to, body)?;
        }
        Ok(())
    }

    /// One displayed frame: the tick at the wall-clock time, the input since the last frame, the
    /// ultranaut's view, the world rendered off-screen.
    fn step(&mut self) -> Result<()> {
        let t0 = Instant::now();
        let dt = (t0 - self.last_step).as_secs_f64().min(0.25);
        self.last_step = t0;
        let live = &mut self.live;
        let tick = Tick {
            frame: live.frame,
            time_s: if live.frame == 0 {
                0.0
            } else {
                live.started.elapsed().as_secs_f64()
            },
        };
        let produced = live.session.tick(tick)?;
        self.emit(NUCLEUS, NUCLEUS, Message::Tick(tick))?;
        self.take_outputs(&produced)?;
        for p in std::mem::take(&mut self.pending) {
            self.deliver(p)?;
        }
        self.move_ultranaut(dt)?;
        let t1 = Instant::now();
        let live = &mut self.live;
        let image = match live.output.render(&live.session.scene) {
            Ok(image) => image,
            // A toggle the scene cannot take (e.g. LiSPSM under a spot light): back to the
            // scene's own settings, and say why.
            Err(e) if live.output.overrides() != specus::ViewOverrides::default() => {
                self.status = format!("{e:#}; the scene's own settings are back");
                live.output.set_overrides(specus::ViewOverrides::default());
                live.output
                    .render(&live.session.scene)
                    .with_context(|| format!("rendering frame {}", live.frame))?
            }
            Err(e) => return Err(e.context(format!("rendering frame {}", live.frame))),
        };
        live.output.report_sh_store_errors();
        let t2 = Instant::now();
        live.tick_ms = (t1 - t0).as_secs_f32() * 1e3;
        live.render_ms = (t2 - t1).as_secs_f32() * 1e3;
        live.frame_ms.push((t2 - t0).as_secs_f32() * 1e3);
        if live.frame_ms.len() > panels::HISTORY {
            live.frame_ms.remove(0);
        }
        live.last = Some(image);
        live.frame += 1;
        self.frames_shown += 1;
        self.report_memory = self.report_memory.map(|n| n.saturating_sub(1));
        if self.report_memory == Some(0) {
            self.report_memory = None;
            let (w, h) = self.live.output.size();
            let world = GpuMemory::of(&self.live.output.gpu().device);
            let window = self
                .display
                .as_ref()
                .map_or(0, |d| GpuMemory::of(&d.device).bytes);
            println!(
                "world {w}x{h}: GPU memory {} bytes ({world}) for the world, {window} bytes for the window",
                world.bytes
            );
        }
        Ok(())
    }

    /// Delivers one queued input, recorded as `play` records its scripted input and picks.
    fn deliver(&mut self, p: Pending) -> Result<()> {
        match p {
            Pending::Key { code, pressed } => {
                let input = TunnelInput::Key { code, pressed };
                self.emit(NUCLEUS, NUCLEUS, Message::Input(Box::new(input.clone())))?;
                self.live.session.nucleus.input(input)?;
                let produced = self.live.session.nucleus.drain_outputs();
                self.take_outputs(&produced)
            }
            Pending::Pick { x, y } => {
                let request = Message::PickRequest {
                    x,
                    y,
                    reply_to: NUCLEUS,
                };
                self.emit(SPECUS, SPECUS, request)?;
                let (w, h) = self.live.channel_size;
                let (reply, produced) = self.live.session.pick(x, y, w, h)?;
                self.emit(SPECUS, NUCLEUS, reply.clone())?;
                self.take_outputs(&produced)?;
                self.inspect(&reply);
                Ok(())
            }
        }
    }

    /// The inspector's answer to a pick: the Nucleus describes the tabula under it.
    fn inspect(&mut self, reply: &Message) {
        let Message::PickReply { x, y, node, tabula } = reply else {
            return;
        };
        let answer = match (node, tabula) {
            (None, _) => Err(format!("nothing under ({x}, {y})")),
            (Some(n), None) => Err(format!("{n} at ({x}, {y}) belongs to the Nucleus")),
            (Some(_), Some(id)) => match self.live.session.nucleus.describe(*id) {
                Ok(Message::TabulaDescription(d)) => Ok(*d),
                Ok(other) => Err(format!("unexpected answer {}", other.kind_name())),
                Err(e) => Err(e.to_string()),
            },
        };
        match &answer {
            Ok(d) => println!(
                "inspect ({x}, {y}): {}/{} serial {:#x}, {} parameter(s)",
                d.legion,
                d.name,
                d.serial,
                d.params.len()
            ),
            Err(e) => println!("inspect: {e}"),
        }
        self.inspected = Some(answer);
    }

    /// Sends the ultranaut's view to Specus (recorded as an input).
    fn send_view(&mut self, view: Option<ermes::CameraDesc>) -> Result<()> {
        let msg = SgMessage::SetUltranautView {
            view: view.map(Box::new),
        };
        self.live
            .session
            .scene
            .apply(&msg)
            .context("the ultranaut's view")?;
        self.emit(NUCLEUS, SPECUS, Message::Sg(msg))
    }

    /// Tab: takes the camera from the scripted path, or starts the way back to it.
    fn toggle_camera(&mut self) -> Result<()> {
        match &mut self.ultranaut {
            Some(u) => {
                u.start_return();
                Ok(())
            }
            None => {
                let Some((_, scripted)) = self.live.session.scene.active_camera() else {
                    self.status = "this channel has no camera to take".into();
                    return Ok(());
                };
                let u = Ultranaut::take(scripted);
                let view = u.view();
                self.ultranaut = Some(u);
                println!("ultranaut takes the view");
                self.send_view(Some(view))
            }
        }
    }

    /// A frame of the ultranaut: flying with the keys held and the mouse dragged, or a step of the
    /// way back. The speed follows the distance to the nearest surface picked in five directions.
    fn move_ultranaut(&mut self, dt: f64) -> Result<()> {
        let Some(mut u) = self.ultranaut.take() else {
            self.speed = None;
            return Ok(());
        };
        let controls = self.held.controls(std::mem::take(&mut self.look));
        let view = if u.is_returning() && controls.is_idle() {
            let scripted = self.live.session.scene.active_camera().map(|(_, c)| *c);
            match scripted.and_then(|c| u.step_return(&c, dt)) {
                Some(v) => Some(v),
                None => {
                    println!("ultranaut gives the view back");
                    self.speed = None;
                    return self.send_view(None);
                }
            }
        } else if controls.is_idle() {
            None
        } else {
            let (w, h) = self.live.channel_size;
            let probes = ultranaut::speed_probes(w, h);
            let surface = self
                .live
                .session
                .scene
                .pick_many(&probes, w, h)?
                .iter()
                .flatten()
                .map(|p| p.distance)
                .reduce(f64::min);
            let v = u.fly(&controls, dt, surface);
            self.speed = Some(Ultranaut::speed(
                surface.unwrap_or_else(|| {
                    let eye = glam::DVec3::from(v.eye);
                    eye.distance(glam::DVec3::from(v.target))
                }),
                controls.fast,
            ));
            Some(v)
        };
        self.ultranaut = Some(u);
        match view {
            Some(v) => self.send_view(Some(v)),
            None => Ok(()),
        }
    }

    fn screenshot(&self, path: &std::path::Path) -> Result<()> {
        let Some(img) = &self.live.last else {
            bail!("no frame to write yet");
        };
        image::save_buffer(
            path,
            &img.rgba8,
            img.width,
            img.height,
            image::ExtendedColorType::Rgba8,
        )
        .with_context(|| format!("writing {}", path.display()))
    }

    /// The GPU memory of both devices, the renderer's and the window's.
    fn memory(&self) -> GpuMemory {
        let world = GpuMemory::of(&self.live.output.gpu().device);
        match &self.display {
            Some(d) => world.plus(GpuMemory::of(&d.device)),
            None => world,
        }
    }

    /// Switches to channel `i` of the list (the current one ends; nothing restarts).
    fn switch(&mut self, i: usize) -> Result<()> {
        if self.log.is_some() {
            self.status = "recording: the channel stays until the viewer quits".into();
            return Ok(());
        }
        let entry = self.channels[i].clone();
        match Live::start(entry) {
            Ok((mut live, _start, startup)) => {
                live.session.apply(None, &startup)?;
                live.output.set_overrides(self.live.output.overrides());
                println!("switched to {}", live.title);
                self.live = live;
                self.ultranaut = None;
                self.inspected = None;
                self.status.clear();
                if let Some(d) = &self.display {
                    d.window
                        .set_title(&format!("Ultraport — {}", self.live.title));
                }
                self.fit_world()
            }
            Err(e) => {
                self.status = format!("{e:#}");
                Ok(())
            }
        }
    }

    /// Renders the world at the largest size of the channel's aspect that fits its area.
    fn fit_world(&mut self) -> Result<()> {
        let (aw, ah) = self.world_area;
        let (cw, ch) = self.live.channel_size;
        if aw < 16 || ah < 16 {
            return Ok(());
        }
        let aspect = f64::from(cw) / f64::from(ch);
        let w = f64::from(aw).min(f64::from(ah) * aspect).floor().max(16.0);
        let size = (w as u32, (w / aspect).round().max(16.0) as u32);
        if size != self.live.output.size() {
            self.live.output.resize(size.0, size.1)?;
            // A few frames on, once every target of that size exists and the window's texture of
            // the old size is freed.
            self.report_memory = Some(3);
        }
        Ok(())
    }

    /// Draws the panels and the world into the window; carries out what was asked there.
    fn paint(&mut self) -> Result<()> {
        let memory = self.memory();
        let Some(d) = self.display.as_mut() else {
            return Ok(());
        };
        if let Some(img) = &self.live.last {
            d.set_world(img);
        }
        let live = &self.live;
        let (budget, spent) = live.session.nucleus.detail().spent();
        let view = panels::PanelView {
            title: &live.title,
            frame: live.frame,
            channels: &self.channels,
            current: self.channels.iter().position(|c| *c == live.entry),
            problems: &self.problems,
            recording: self.log.is_some(),
            frame_ms: &live.frame_ms,
            tick_ms: live.tick_ms,
            render_ms: live.render_ms,
            stats: live.output.stats(),
            cellulae: live.session.nucleus.instance_count(),
            budget: (budget.0, spent.0),
            memory,
            flying: self.ultranaut.is_some(),
            returning: self.ultranaut.as_ref().is_some_and(Ultranaut::is_returning),
            speed: self.speed,
            inspected: self.inspected.as_ref(),
            status: &self.status,
            world_size: live.output.size(),
            overrides: live.output.overrides(),
            has_wireframe: live.output.has_wireframe(),
        };
        let input = d.egui.take_egui_input(&d.window);
        let ctx = d.egui.egui_ctx().clone();
        let world = d.world.clone();
        let mut actions = panels::Actions::default();
        let output = ctx.run_ui(input, |ui| {
            actions = panels::draw(ui, &view, world.as_ref());
        });
        d.present(output);
        // Clicks are in the shown image's pixels; picks are recorded in the channel's.
        if let Some((x, y)) = actions.click {
            let (sw, sh) = self.live.output.size();
            let (cw, ch) = self.live.channel_size;
            let x = (u64::from(x) * u64::from(cw) / u64::from(sw.max(1))) as u32;
            let y = (u64::from(y) * u64::from(ch) / u64::from(sh.max(1))) as u32;
            self.pending.push(Pending::Pick {
                x: x.min(cw - 1),
                y: y.min(ch - 1),
            });
        }
        if actions.drag != (0.0, 0.0) && self.ultranaut.is_some() {
            self.look.0 += f64::from(actions.drag.0) * LOOK_PER_POINT;
            self.look.1 -= f64::from(actions.drag.1) * LOOK_PER_POINT;
        }
        if let Some(o) = actions.overrides {
            self.live.output.set_overrides(o);
            self.status.clear();
        }
        if actions.close_inspector {
            self.inspected = None;
        }
        if actions.toggle_camera {
            self.toggle_camera()?;
        }
        if actions.world_area != self.world_area {
            self.world_area = actions.world_area;
            self.fit_world()?;
        }
        if let Some(i) = actions.switch_to {
            self.switch(i)?;
        }
        Ok(())
    }

    fn fail(&mut self, event_loop: &ActiveEventLoop, e: anyhow::Error) {
        self.failure = Some(e);
        event_loop.exit();
    }

    fn key(&mut self, event_loop: &ActiveEventLoop, key: KeyCode, event: &winit::event::KeyEvent) {
        let pressed = event.state == ElementState::Pressed;
        let result = match key {
            KeyCode::Escape if pressed => {
                event_loop.exit();
                Ok(())
            }
            KeyCode::F12 if pressed => {
                let path = PathBuf::from(format!("ultraport-{:04}.png", self.live.frame));
                self.screenshot(&path)
                    .map(|()| println!("{}", path.display()))
            }
            KeyCode::Tab if pressed && !event.repeat => self.toggle_camera(),
            _ if self.ultranaut.is_some() && self.held.set(key, pressed) => Ok(()),
            _ if !event.repeat => {
                if let Some(code) = key_code(key) {
                    self.pending.push(Pending::Key { code, pressed });
                }
                Ok(())
            }
            _ => Ok(()),
        };
        if let Err(e) = result {
            self.fail(event_loop, e);
        }
    }
}

impl ApplicationHandler for Viewer {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.display.is_some() {
            return;
        }
        let (w, h) = self.live.channel_size;
        let title = format!("Ultraport — {}", self.live.title);
        match Display::open(event_loop, &title, (w + PANEL_PX, h.max(560))) {
            Ok(d) => self.display = Some(d),
            Err(e) => self.fail(event_loop, e),
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        // The panels have no text fields: every key is the viewer's, whatever egui has focused.
        if let Some(d) = self.display.as_mut() {
            let response = d.egui.on_window_event(&d.window, &event);
            if response.repaint {
                d.window.request_redraw();
            }
        }
        let result = match event {
            WindowEvent::CloseRequested => {
                event_loop.exit();
                Ok(())
            }
            WindowEvent::Resized(size) => {
                if let Some(d) = self.display.as_mut() {
                    d.resize(size.width, size.height);
                }
                Ok(())
            }
            WindowEvent::KeyboardInput { event, .. } => {
                if let PhysicalKey::Code(k) = event.physical_key {
                    self.key(event_loop, k, &event);
                }
                Ok(())
            }
            WindowEvent::RedrawRequested => self.step().and_then(|()| self.paint()).map(|()| {
                if self.args.frames.is_some_and(|n| self.frames_shown >= n) {
                    event_loop.exit();
                }
            }),
            _ => Ok(()),
        };
        if let Err(e) = result {
            self.fail(event_loop, e);
        }
    }

    fn about_to_wait(&mut self, _event_loop: &ActiveEventLoop) {
        if let Some(d) = &self.display {
            d.window.request_redraw();
        }
    }
}

/// The channel `view` opens, and the folder whose channels it lists.
fn opening(args: &ViewArgs) -> Result<(Option<ChannelEntry>, Option<PathBuf>, Option<PathBuf>)> {
    let db = crate::legion_cmd::db_path(args.db.as_ref()).ok();
    let folders = args.channels.clone();
    let Some(given) = &args.channel else {
        return Ok((None, folders.or_else(|| Some("channels".into())), db));
    };
    if let Ok(number) = given.parse::<u32>() {
        let db = db.context("no home folder for the default store; pass --db PATH")?;
        let entry = ChannelEntry {
            number,
            title: format!("channel {number}"),
            source: ChannelSource::Stored {
                db: db.clone(),
                number,
                remote: args.remote.clone(),
            },
        };
        return Ok((
            Some(entry),
            folders.or_else(|| Some("channels".into())),
            Some(db),
        ));
    }
    let dir = PathBuf::from(given);
    let config = nucleus::Channel::load(&dir)?.config;
    let parent = dir.parent().map(std::path::Path::to_path_buf);
    let entry = ChannelEntry {
        number: config.number,
        title: config.title,
        source: ChannelSource::Folder(dir),
    };
    Ok((Some(entry), folders.or(parent), db))
}

pub fn view(args: ViewArgs) -> Result<()> {
    let (given, folders, db) = opening(&args)?;
    let (mut channels, problems) =
        catalogue::catalogue(folders.as_deref(), db.as_deref(), args.remote.as_deref());
    for c in &channels {
        println!("channel {:03} {} ({})", c.number, c.title, c.origin());
    }
    for p in &problems {
        eprintln!("channel list: {p}");
    }
    let entry = match given {
        Some(e) => {
            // The list shows the opened channel as listed (same folder), or adds it.
            let same = |c: &ChannelEntry| match (&c.source, &e.source) {
                (ChannelSource::Folder(a), ChannelSource::Folder(b)) => {
                    a.canonicalize().ok() == b.canonicalize().ok()
                }
                (a, b) => a == b,
            };
            match channels.iter().position(same) {
                Some(i) => channels[i].clone(),
                None => {
                    channels.push(e.clone());
                    e
                }
            }
        }
        None => channels.first().cloned().with_context(|| {
            format!(
                "no channel to open: none under {} nor in the store; give a channel folder",
                folders
                    .as_deref()
                    .unwrap_or(std::path::Path::new("channels"))
                    .display()
            )
        })?,
    };
    let event_loop = EventLoop::new().map_err(|e| {
        anyhow!("no display to open a window on ({e}); `ultraport play` renders headless")
    })?;
    event_loop.set_control_flow(ControlFlow::Poll);
    let (mut live, start, startup) = Live::start(entry)?;
    let log = args.record.as_deref().map(SessionLog::create).transpose()?;
    live.session.apply(None, &startup)?;
    let mut viewer = Viewer {
        args,
        channels,
        problems,
        live,
        log,
        seq: 0,
        display: None,
        pending: Vec::new(),
        ultranaut: None,
        held: Held::default(),
        look: (0.0, 0.0),
        speed: None,
        inspected: None,
        status: String::new(),
        last_step: Instant::now(),
        world_area: (0, 0),
        frames_shown: 0,
        report_memory: None,
        failure: None,
    };
    viewer.emit(NUCLEUS, NUCLEUS, Message::Session(Box::new(start)))?;
    viewer.record(&startup)?;
    event_loop
        .run_app(&mut viewer)
        .map_err(|e| anyhow!("the window's event loop failed: {e}"))?;
    if let Some(e) = viewer.failure.take() {
        return Err(e);
    }
    if let Some(path) = viewer.args.screenshot.clone() {
        viewer.screenshot(&path)?;
    }
    let frames = viewer.live.frame;
    let scene_hash = viewer.live.session.scene.scene_hash();
    viewer.emit(
        NUCLEUS,
        NUCLEUS,
        Message::Session(Box::new(SessionMark::End { frames, scene_hash })),
    )?;
    if let Some(log) = viewer.log.take() {
        log.finish()?;
    }
    println!("viewed {frames} frame(s) of {}", viewer.live.title);
    Ok(())
}
