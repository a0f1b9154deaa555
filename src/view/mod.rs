//! `ultraport view CHANNEL`: the desktop ultranaut viewer (seed ch. 1, *Ultravisione*).
//!
//! A window (winit 0.30) over the same playback session as `play`: each displayed frame is a tick of
//! the live Nucleus at the wall-clock time since the channel started, its messages applied to the
//! Specus scene graph, rendered off-screen by the Specus renderer exactly as `play` renders and shown
//! in the window through egui (egui-wgpu 0.38 on wgpu 30), beside a panel of what a performance-minded
//! user watches: frame and tick times, the time-base processes, triangles, draw calls, visible and
//! culled objects, and a plot of the last frame times.
//!
//! Keys go to the tabulae as tunnel input (the channel's ultranaut moves through its `_key_`: in
//! channel 3, W A S D); F12 writes the current frame to a PNG; Escape quits. `--record FILE` records
//! the session in the grammar of [`ultraport::session_log`], so `replay --check` repeats a viewer
//! session headless. `--frames N` quits after N frames and `--screenshot FILE` writes the last frame
//! there (for scripted runs, e.g. under Xvfb). With no display, or no adapter, it says so and points
//! to `play`.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};
use ermes::{Message, SessionMark, Tick, TunnelInput};
use ultraport::session::{NUCLEUS, Output, Session, record_outputs};
use ultraport::session_log::SessionLog;
use winit::application::ApplicationHandler;
use winit::event::{ElementState, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop};
use winit::keyboard::{KeyCode, PhysicalKey};
use winit::window::{Window, WindowId};

#[derive(Debug, clap::Args)]
pub struct ViewArgs {
    /// The channel folder, e.g. channels/003-orrery.
    pub channel: PathBuf,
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
/// 27 for Escape, the arrows 37..40 as on the web; other keys are not sent.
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

/// The window and its GPU.
struct Display {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    device: wgpu::Device,
    queue: wgpu::Queue,
    egui: egui_winit::State,
    painter: egui_wgpu::Renderer,
    world: Option<egui::TextureHandle>,
}

/// The viewer: the session, its recording, and the window once it exists.
struct Viewer {
    args: ViewArgs,
    session: Session,
    output: Output,
    title: String,
    size: (u32, u32),
    log: Option<SessionLog>,
    seq: u64,
    display: Option<Display>,
    started: Instant,
    frame: u64,
    last: Option<specus::FrameImage>,
    frame_ms: Vec<f32>,
    tick_ms: f32,
    render_ms: f32,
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

    /// One displayed frame: the tick at the wall-clock time, its messages applied, the world
    /// rendered off-screen.
    fn step(&mut self) -> Result<()> {
        let t0 = Instant::now();
        let tick = Tick {
            frame: self.frame,
            time_s: if self.frame == 0 {
                0.0
            } else {
                self.started.elapsed().as_secs_f64()
            },
        };
        let produced = self.session.tick(tick)?;
        self.emit(NUCLEUS, NUCLEUS, Message::Tick(tick))?;
        self.record(&produced)?;
        self.session.apply(Some(tick.frame), &produced)?;
        let t1 = Instant::now();
        let image = self
            .output
            .render(&self.session.scene)
            .with_context(|| format!("rendering frame {}", self.frame))?;
        let t2 = Instant::now();
        self.tick_ms = (t1 - t0).as_secs_f32() * 1e3;
        self.render_ms = (t2 - t1).as_secs_f32() * 1e3;
        self.frame_ms.push((t2 - t0).as_secs_f32() * 1e3);
        if self.frame_ms.len() > 240 {
            self.frame_ms.remove(0);
        }
        self.last = Some(image);
        self.frame += 1;
        Ok(())
    }

    fn key(&mut self, code: u32, pressed: bool) -> Result<()> {
        let input = TunnelInput::Key { code, pressed };
        self.emit(NUCLEUS, NUCLEUS, Message::Input(Box::new(input.clone())))?;
        self.session.nucleus.input(input)?;
        let produced = self.session.nucleus.drain_outputs();
        self.record(&produced)?;
        self.session
            .apply(Some(self.frame.saturating_sub(1)), &produced)
    }

    fn screenshot(&self, path: &std::path::Path) -> Result<()> {
        let Some(img) = &self.last else {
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

    /// Draws the panels and the world into the window.
    fn paint(&mut self) -> Result<()> {
        let stats = self.output.stats();
        let Some(d) = self.display.as_mut() else {
            return Ok(());
        };
        let input = d.egui.take_egui_input(&d.window);
        let ctx = d.egui.egui_ctx().clone();
        if let Some(img) = &self.last {
            let color = egui::ColorImage::from_rgba_unmultiplied(
                [img.width as usize, img.height as usize],
                &img.rgba8,
            );
            match &mut d.world {
                Some(t) => t.set(color, egui::TextureOptions::LINEAR),
                None => {
                    d.world = Some(ctx.load_texture("world", color, egui::TextureOptions::LINEAR));
                }
            }
        }
        let (title, frame, size) = (self.title.clone(), self.frame, self.size);
        let (tick_ms, render_ms, history) = (self.tick_ms, self.render_ms, self.frame_ms.clone());
        let world = d.world.clone();
        let period_ms = 1000.0 / 50.0;
        let output = ctx.run_ui(input, |ui| {
            egui::Panel::right("stats").show(ui, |ui| {
                ui.heading(&title);
                ui.label(format!("frame {frame}"));
                ui.separator();
                ui.label(format!("state creation (tick) {tick_ms:.1} ms"));
                ui.label(format!("rendering {render_ms:.1} ms"));
                let overruns = history.iter().filter(|&&m| m > period_ms).count();
                ui.label(format!(
                    "overruns of the 20 ms period: {overruns} of {}",
                    history.len()
                ));
                ui.separator();
                ui.label(format!("triangles {}", stats.triangles));
                ui.label(format!("draw calls {}", stats.draws));
                ui.label(format!(
                    "objects {} visible, {} culled",
                    stats.visible_objects, stats.culled_objects
                ));
                ui.label(format!("shadow maps {}", stats.shadow_maps));
                ui.separator();
                ui.label("frame time, last frames (ms)");
                let (rect, _) =
                    ui.allocate_exact_size(egui::vec2(220.0, 80.0), egui::Sense::hover());
                let top = history.iter().copied().fold(period_ms * 1.5, f32::max);
                let points: Vec<egui::Pos2> = history
                    .iter()
                    .enumerate()
                    .map(|(i, &m)| {
                        let x = rect.left() + rect.width() * i as f32 / 240.0;
                        egui::pos2(x, rect.bottom() - rect.height() * (m / top).min(1.0))
                    })
                    .collect();
                ui.painter().rect_stroke(
                    rect,
                    0.0,
                    egui::Stroke::new(1.0, egui::Color32::GRAY),
                    egui::StrokeKind::Inside,
                );
                let budget = rect.bottom() - rect.height() * period_ms / top;
                ui.painter().hline(
                    rect.x_range(),
                    budget,
                    egui::Stroke::new(1.0, egui::Color32::DARK_RED),
                );
                ui.painter().add(egui::Shape::line(
                    points,
                    egui::Stroke::new(1.5, egui::Color32::LIGHT_GREEN),
                ));
                ui.separator();
                ui.label("keys go to the tabulae (channel 3: W A S D)");
                ui.label("F12: screenshot   Esc: quit");
            });
            egui::CentralPanel::default().show(ui, |ui| {
                if let Some(t) = &world {
                    let avail = ui.available_size();
                    let aspect = size.0 as f32 / size.1 as f32;
                    let w = avail.x.min(avail.y * aspect);
                    ui.image((t.id(), egui::vec2(w, w / aspect)));
                }
            });
        });
        let mut output = output;
        d.egui
            .handle_platform_output(&d.window, std::mem::take(&mut output.platform_output));
        // The texture deltas are applied (and cleared) whatever happens to this frame.
        let mut textures = std::mem::take(&mut output.textures_delta);
        for (id, deltas) in &textures.set {
            for delta in deltas {
                d.painter.update_texture(&d.device, &d.queue, *id, delta);
            }
        }
        let jobs = ctx.tessellate(output.shapes, output.pixels_per_point);
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [d.config.width, d.config.height],
            pixels_per_point: output.pixels_per_point,
        };
        match d.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(frame)
            | wgpu::CurrentSurfaceTexture::Suboptimal(frame) => {
                let view = frame.texture.create_view(&Default::default());
                let mut encoder =
                    d.device
                        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                            label: Some("viewer"),
                        });
                let commands =
                    d.painter
                        .update_buffers(&d.device, &d.queue, &mut encoder, &jobs, &screen);
                {
                    let pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                        label: Some("viewer egui"),
                        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                            view: &view,
                            depth_slice: None,
                            resolve_target: None,
                            ops: wgpu::Operations {
                                load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                                store: wgpu::StoreOp::Store,
                            },
                        })],
                        depth_stencil_attachment: None,
                        timestamp_writes: None,
                        occlusion_query_set: None,
                        multiview_mask: None,
                    });
                    let mut pass = pass.forget_lifetime();
                    d.painter.render(&mut pass, &jobs, &screen);
                }
                d.queue.submit(
                    commands
                        .into_iter()
                        .chain(std::iter::once(encoder.finish())),
                );
                d.queue.present(frame);
            }
            // Resized or lost under us: configure again and draw the next frame.
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                d.surface.configure(&d.device, &d.config);
            }
            // Minimised, occluded or timed out: skip this frame.
            _ => {}
        }
        for id in &textures.free {
            d.painter.free_texture(id);
        }
        textures.clear();
        Ok(())
    }

    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<()> {
        let attrs = Window::default_attributes()
            .with_title(format!("Ultraport — {}", self.title))
            .with_inner_size(winit::dpi::PhysicalSize::new(
                self.size.0 + 260,
                self.size.1 + 20,
            ));
        let window = Arc::new(
            event_loop
                .create_window(attrs)
                .context("opening the window")?,
        );
        let instance =
            wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
        let surface = instance
            .create_surface(window.clone())
            .context("creating the window's surface")?;
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            compatible_surface: Some(&surface),
            ..Default::default()
        }))
        .map_err(|e| {
            anyhow!("no GPU adapter can draw into the window ({e}); use `ultraport play`")
        })?;
        let (device, queue) =
            pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
                .context("opening the window's GPU device")?;
        let size = window.inner_size();
        let config = surface
            .get_default_config(&adapter, size.width.max(1), size.height.max(1))
            .context("the window's surface has no format this adapter can draw")?;
        surface.configure(&device, &config);
        let ctx = egui::Context::default();
        let egui = egui_winit::State::new(
            ctx,
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            None,
            Some(device.limits().max_texture_dimension_2d as usize),
        );
        let painter = egui_wgpu::Renderer::new(
            &device,
            config.format,
            egui_wgpu::RendererOptions::default(),
        );
        self.display = Some(Display {
            window,
            surface,
            config,
            device,
            queue,
            egui,
            painter,
            world: None,
        });
        Ok(())
    }

    fn fail(&mut self, event_loop: &ActiveEventLoop, e: anyhow::Error) {
        self.failure = Some(e);
        event_loop.exit();
    }
}

impl ApplicationHandler for Viewer {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.display.is_none()
            && let Err(e) = self.open(event_loop)
        {
            self.fail(event_loop, e);
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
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
                if let Some(d) = self.display.as_mut()
                    && size.width > 0
                    && size.height > 0
                {
                    d.config.width = size.width;
                    d.config.height = size.height;
                    d.surface.configure(&d.device, &d.config);
                }
                Ok(())
            }
            WindowEvent::KeyboardInput { event, .. } => match event.physical_key {
                PhysicalKey::Code(KeyCode::Escape) if event.state == ElementState::Pressed => {
                    event_loop.exit();
                    Ok(())
                }
                PhysicalKey::Code(KeyCode::F12) if event.state == ElementState::Pressed => {
                    let path = PathBuf::from(format!("ultraport-{:04}.png", self.frame));
                    self.screenshot(&path)
                        .map(|()| println!("{}", path.display()))
                }
                PhysicalKey::Code(k) if !event.repeat => match key_code(k) {
                    Some(code) => self.key(code, event.state == ElementState::Pressed),
                    None => Ok(()),
                },
                _ => Ok(()),
            },
            WindowEvent::RedrawRequested => self.step().and_then(|()| self.paint()).map(|()| {
                if self.args.frames.is_some_and(|n| self.frame >= n) {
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

pub fn view(args: ViewArgs) -> Result<()> {
    let channel = nucleus::Channel::load(&args.channel)?;
    let config = channel.config.clone();
    let (width, height) = (config.width, config.height);
    let event_loop = EventLoop::new().map_err(|e| {
        anyhow!("no display to open a window on ({e}); `ultraport play` renders headless")
    })?;
    event_loop.set_control_flow(ControlFlow::Poll);
    let output = Output::new(width, height, specus::scene::Anchoring::Camera)?;
    let machine = nucleus::generation::MachineProbe::host().with_gpu(output.gpu_limits());
    let channel_dir = args.channel.display().to_string();
    let (mut session, config, startup) = Session::start(channel, &machine)?;
    let log = args.record.as_deref().map(SessionLog::create).transpose()?;
    let start = SessionMark::Start {
        channel: channel_dir,
        root: config.root.clone(),
        width,
        height,
        fps: config.fps,
        budget: session.budget.0,
    };
    session.apply(None, &startup)?;
    let mut viewer = Viewer {
        args,
        session,
        output,
        title: format!("channel {}: {}", config.number, config.title),
        size: (width, height),
        log,
        seq: 0,
        display: None,
        started: Instant::now(),
        frame: 0,
        last: None,
        frame_ms: Vec::new(),
        tick_ms: 0.0,
        render_ms: 0.0,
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
    let frames = viewer.frame;
    let scene_hash = viewer.session.scene.scene_hash();
    viewer.emit(
        NUCLEUS,
        NUCLEUS,
        Message::Session(Box::new(SessionMark::End { frames, scene_hash })),
    )?;
    if let Some(log) = viewer.log.take() {
        log.finish()?;
    }
    println!("viewed {frames} frame(s) of {}", viewer.title);
    Ok(())
}
