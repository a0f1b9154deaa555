//! The headless renderer: draws a [`SceneGraph`] off-screen and reads the image back.
//!
//! A frame runs in stages: `prepare_*` (mirror changed nodes into GPU buffers and textures, free the
//! resources of deleted nodes, write per-frame and per-draw uniforms) then `draw_*` (one render pass:
//! reversed-Z Depth32Float, 4x MSAA resolved into Rgba8UnormSrgb) then the read-back.

mod draws;
mod error;
mod frame;
mod mipmap;
mod pipeline;
mod resources;
mod settings;
mod targets;
mod uniforms;
mod vertex;

pub use error::RenderError;
pub use frame::Frame;
pub use settings::RenderSettings;

pub use mipmap::{linear_to_srgb, srgb_to_linear};
pub use pipeline::{COLOR_FORMAT, DEPTH_FORMAT};
pub use resources::RenderStats;
pub use uniforms::MAX_LIGHTS;

use ermes::NodeId;

use crate::gpu::Gpu;
use crate::scene::{Extracted, SceneGraph};
use draws::DrawSlots;
use pipeline::MeshPipeline;
use resources::Resources;
use targets::Targets;
use uniforms::{DrawUniforms, FrameUniforms, draw_uniforms, frame_uniforms};

/// One draw of the frame, resolved against the GPU resources.
#[derive(Debug, Clone, Copy)]
struct DrawItem {
    primitives: NodeId,
    material: Option<NodeId>,
    slot: u32,
}

/// The off-screen renderer. Holds GPU mirrors of scene nodes between frames.
#[derive(Debug)]
pub struct Renderer {
    settings: RenderSettings,
    sample_count: u32,
    pipeline: MeshPipeline,
    targets: Targets,
    frame_buffer: wgpu::Buffer,
    frame_bind_group: wgpu::BindGroup,
    draws: DrawSlots,
    resources: Resources,
}

impl Renderer {
    /// A renderer of `width`x`height` frames with the default background and 4x MSAA.
    pub fn new(gpu: &Gpu, width: u32, height: u32) -> Result<Renderer, RenderError> {
        Self::with_settings(gpu, RenderSettings::new(width, height))
    }

    pub fn with_settings(gpu: &Gpu, settings: RenderSettings) -> Result<Renderer, RenderError> {
        let device = &gpu.device;
        let max = device.limits().max_texture_dimension_2d;
        let (w, h) = (settings.width, settings.height);
        if w == 0 || h == 0 || w > max || h > max {
            return Err(RenderError::InvalidSize {
                width: w,
                height: h,
                max,
            });
        }
        let sample_count = supported_samples(gpu, settings.msaa);
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline = MeshPipeline::new(device, sample_count);
        let targets = Targets::new(device, w, h, sample_count);
        let frame_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("specus frame uniforms"),
            size: size_of::<FrameUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let frame_bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("specus frame"),
            layout: &pipeline.frame_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: frame_buffer.as_entire_binding(),
            }],
        });
        let draws = DrawSlots::new(device, &pipeline.draw_layout, 64);
        let resources = Resources::new(device, &gpu.queue);
        if let Some(e) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu(e.to_string()));
        }
        Ok(Renderer {
            settings: RenderSettings {
                msaa: sample_count,
                ..settings
            },
            sample_count,
            pipeline,
            targets,
            frame_buffer,
            frame_bind_group,
            draws,
            resources,
        })
    }

    /// The settings in effect (`msaa` is the sample count actually used).
    pub fn settings(&self) -> RenderSettings {
        self.settings
    }

    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    /// Changes the background from the next frame on.
    pub fn set_clear_color(&mut self, rgba8_srgb: [u8; 4]) {
        self.settings.clear_color = rgba8_srgb;
    }

    /// Changes the output size (re-creates the render targets; node resources are kept).
    pub fn resize(&mut self, gpu: &Gpu, width: u32, height: u32) -> Result<(), RenderError> {
        let max = gpu.device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::InvalidSize { width, height, max });
        }
        if (width, height) != (self.targets.width, self.targets.height) {
            self.targets = Targets::new(&gpu.device, width, height, self.sample_count);
            self.settings.width = width;
            self.settings.height = height;
        }
        Ok(())
    }

    /// GPU work counters (uploads, resident resources, last frame's draws).
    pub fn stats(&self) -> RenderStats {
        self.resources.stats
    }

    /// Renders the scene from its active camera and reads the image back.
    pub fn render(&mut self, gpu: &Gpu, scene: &SceneGraph) -> Result<Frame, RenderError> {
        let extracted = scene.extract_frame();
        if extracted.camera.is_none() {
            return Err(RenderError::NoCamera);
        }
        let oom = gpu.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let result = self.render_inner(gpu, scene, &extracted);
        let validation = pollster::block_on(validation.pop());
        let oom = pollster::block_on(oom.pop());
        match (result, validation.or(oom)) {
            (_, Some(e)) => Err(RenderError::Gpu(e.to_string())),
            (r, None) => r,
        }
    }

    fn render_inner(
        &mut self,
        gpu: &Gpu,
        scene: &SceneGraph,
        ex: &Extracted,
    ) -> Result<Frame, RenderError> {
        let items = self.prepare_resources(gpu, scene, ex)?;
        self.prepare_uniforms(gpu, ex)?;
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("specus frame"),
            });
        self.draw_meshes(&mut encoder, &items);
        self.targets.encode_copy(&mut encoder);
        gpu.queue.submit([encoder.finish()]);
        let rgba8 = self.targets.read(&gpu.device)?;
        Ok(Frame {
            width: self.targets.width,
            height: self.targets.height,
            rgba8,
        })
    }

    /// Uploads changed primitives, textures and materials; frees those of deleted nodes.
    fn prepare_resources(
        &mut self,
        gpu: &Gpu,
        scene: &SceneGraph,
        ex: &Extracted,
    ) -> Result<Vec<DrawItem>, RenderError> {
        let res = &mut self.resources;
        res.sweep(scene);
        let mut items = Vec::with_capacity(ex.drawables.len());
        for d in &ex.drawables {
            res.prepare_primitives(&gpu.device, scene, d);
            res.prepare_texture(&gpu.device, &gpu.queue, scene, d)?;
            res.prepare_material(&gpu.device, &self.pipeline, scene, d);
            if res.primitives(d.primitives).is_some() {
                let slot = items.len() as u32;
                items.push(DrawItem {
                    primitives: d.primitives,
                    material: d.material,
                    slot,
                });
            }
        }
        res.sweep(scene);
        res.stats.draws = items.len();
        Ok(items)
    }

    /// Writes the frame uniforms and every draw's camera-relative model matrix.
    fn prepare_uniforms(&mut self, gpu: &Gpu, ex: &Extracted) -> Result<(), RenderError> {
        let cam = ex.camera.as_ref().ok_or(RenderError::NoCamera)?;
        let aspect = self.targets.width as f32 / self.targets.height as f32;
        let fu = frame_uniforms(cam, &ex.lights, aspect);
        gpu.queue
            .write_buffer(&self.frame_buffer, 0, bytemuck::bytes_of(&fu));

        let drawn: Vec<_> = ex
            .drawables
            .iter()
            .filter_map(|d| Some((d, self.resources.primitives(d.primitives)?.has_colors)))
            .collect();
        if drawn.len() > self.draws.capacity {
            let cap = drawn.len().next_power_of_two();
            self.draws = DrawSlots::new(&gpu.device, &self.pipeline.draw_layout, cap);
        }
        let stride = self.draws.stride as usize;
        let mut bytes = vec![0u8; stride * drawn.len()];
        for (i, (d, has_colors)) in drawn.iter().enumerate() {
            let u = draw_uniforms(&d.world, cam.eye, *has_colors);
            let dst = &mut bytes[i * stride..i * stride + size_of::<DrawUniforms>()];
            dst.copy_from_slice(bytemuck::bytes_of(&u));
        }
        if !bytes.is_empty() {
            gpu.queue.write_buffer(&self.draws.buffer, 0, &bytes);
        }
        Ok(())
    }

    /// The main pass: clear, then one indexed draw per drawable.
    fn draw_meshes(&self, encoder: &mut wgpu::CommandEncoder, items: &[DrawItem]) {
        let c = self.settings.clear_color;
        let clear = wgpu::Color {
            r: f64::from(srgb_to_linear(c[0])),
            g: f64::from(srgb_to_linear(c[1])),
            b: f64::from(srgb_to_linear(c[2])),
            a: f64::from(c[3]) / 255.0,
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("specus main"),
            color_attachments: &[Some(self.targets.color_attachment(clear))],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &self.targets.depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(0.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.pipeline.pipeline);
        pass.set_bind_group(0, &self.frame_bind_group, &[]);
        for item in items {
            let (Some(prims), Some(mat)) = (
                self.resources.primitives(item.primitives),
                self.resources.material(item.material),
            ) else {
                continue;
            };
            pass.set_bind_group(1, &mat.bind_group, &[]);
            let offset = (u64::from(item.slot) * self.draws.stride) as u32;
            pass.set_bind_group(2, &self.draws.bind_group, &[offset]);
            pass.set_vertex_buffer(0, prims.vertices.slice(..));
            pass.set_index_buffer(prims.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..prims.index_count, 0, 0..1);
        }
    }
}

/// The requested sample count if the colour and depth formats support it here, else 1.
fn supported_samples(gpu: &Gpu, requested: u32) -> u32 {
    if requested <= 1 {
        return 1;
    }
    let ok = [COLOR_FORMAT, DEPTH_FORMAT].iter().all(|&f| {
        gpu.adapter
            .get_texture_format_features(f)
            .flags
            .sample_count_supported(requested)
    });
    if ok { requested } else { 1 }
}
