//! The viewer's window and its GPU: a winit window, a wgpu surface and device of its own, and egui
//! drawn into it by egui-wgpu. The world is rendered by the session's own headless renderer and
//! arrives here as an egui texture.

use std::sync::Arc;

use anyhow::{Context, Result, anyhow};
use winit::event_loop::ActiveEventLoop;
use winit::window::Window;

/// The GPU memory a device has allocated for textures and buffers, from wgpu's internal counters
/// (feature `counters`), to show that resizing and switching leak nothing. (The object counts of
/// those counters are left out: swap-chain and resized textures are not counted symmetrically.)
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct GpuMemory {
    pub bytes: isize,
}

impl GpuMemory {
    pub fn of(device: &wgpu::Device) -> GpuMemory {
        let c = device.get_internal_counters();
        GpuMemory {
            bytes: c.hal.texture_memory.read() + c.hal.buffer_memory.read(),
        }
    }

    pub fn plus(self, o: GpuMemory) -> GpuMemory {
        GpuMemory {
            bytes: self.bytes + o.bytes,
        }
    }
}

impl std::fmt::Display for GpuMemory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:.2} MiB", self.bytes as f64 / (1024.0 * 1024.0))
    }
}

/// The window and its GPU.
pub struct Display {
    pub window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    pub device: wgpu::Device,
    queue: wgpu::Queue,
    pub egui: egui_winit::State,
    painter: egui_wgpu::Renderer,
    /// The world's image as an egui texture (replaced in place each frame).
    pub world: Option<egui::TextureHandle>,
}

impl Display {
    /// Opens a window of `size` (physical pixels) titled `title`.
    pub fn open(event_loop: &ActiveEventLoop, title: &str, size: (u32, u32)) -> Result<Display> {
        let attrs = Window::default_attributes()
            .with_title(title)
            .with_inner_size(winit::dpi::PhysicalSize::new(size.0, size.1));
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
            pollster::block_on(adapter.request_device(&specus::gpu::device_descriptor(&adapter)))
                .context("opening the window's GPU device")?;
        let inner = window.inner_size();
        let config = surface
            .get_default_config(&adapter, inner.width.max(1), inner.height.max(1))
            .context("the window's surface has no format this adapter can draw")?;
        surface.configure(&device, &config);
        let egui = egui_winit::State::new(
            egui::Context::default(),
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
        Ok(Display {
            window,
            surface,
            config,
            device,
            queue,
            egui,
            painter,
            world: None,
        })
    }

    /// Follows a new window size (nothing to do while minimised: zero-sized).
    pub fn resize(&mut self, width: u32, height: u32) {
        if width > 0 && height > 0 {
            self.config.width = width;
            self.config.height = height;
            self.surface.configure(&self.device, &self.config);
        }
    }

    /// Shows `image` as the world texture.
    pub fn set_world(&mut self, image: &specus::FrameImage) {
        let color = egui::ColorImage::from_rgba_unmultiplied(
            [image.width as usize, image.height as usize],
            &image.rgba8,
        );
        match &mut self.world {
            Some(t) => t.set(color, egui::TextureOptions::LINEAR),
            None => {
                let ctx = self.egui.egui_ctx().clone();
                self.world = Some(ctx.load_texture("world", color, egui::TextureOptions::LINEAR));
            }
        }
    }

    /// Tessellates egui's output and draws it into the window. The texture deltas are applied (and
    /// freed) whatever happens to the surface this frame.
    pub fn present(&mut self, mut output: egui::FullOutput) {
        self.egui
            .handle_platform_output(&self.window, std::mem::take(&mut output.platform_output));
        let mut textures = std::mem::take(&mut output.textures_delta);
        for (id, deltas) in &textures.set {
            for delta in deltas {
                self.painter
                    .update_texture(&self.device, &self.queue, *id, delta);
            }
        }
        let ctx = self.egui.egui_ctx().clone();
        let jobs = ctx.tessellate(output.shapes, output.pixels_per_point);
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [self.config.width, self.config.height],
            pixels_per_point: output.pixels_per_point,
        };
        match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(frame)
            | wgpu::CurrentSurfaceTexture::Suboptimal(frame) => {
                let view = frame.texture.create_view(&Default::default());
                let mut encoder =
                    self.device
                        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                            label: Some("viewer"),
                        });
                let commands = self.painter.update_buffers(
                    &self.device,
                    &self.queue,
                    &mut encoder,
                    &jobs,
                    &screen,
                );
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
                    self.painter.render(&mut pass, &jobs, &screen);
                }
                self.queue.submit(
                    commands
                        .into_iter()
                        .chain(std::iter::once(encoder.finish())),
                );
                self.queue.present(frame);
            }
            // Resized or lost under us: configure again and draw the next frame.
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                self.surface.configure(&self.device, &self.config);
            }
            // Minimised, occluded or timed out: skip this frame.
            _ => {}
        }
        for id in &textures.free {
            self.painter.free_texture(id);
        }
        textures.clear();
    }
}
