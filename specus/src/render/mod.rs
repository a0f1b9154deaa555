//! The headless renderer: draws a [`SceneGraph`] off-screen and reads the image back.
//!
//! A frame runs in stages: extraction (drawables, camera, lights, fog), frustum culling to the visible
//! set, `prepare_*` (mirror changed nodes into GPU buffers and textures, free the resources of deleted
//! nodes, write the frame uniforms and the per-instance data), the draw plan (`batch`: opaque first,
//! state-sorted and instanced, then blended far to near), then `draw_*` (one render pass: reversed-Z
//! Depth32Float, 4x MSAA resolved into Rgba8UnormSrgb) and the read-back.

mod batch;
mod draws;
mod error;
mod frame;
mod mipmap;
mod pipeline;
mod prepare;
mod resources;
mod settings;
mod targets;
mod uniforms;
mod vertex;

pub use batch::{
    Batch, DrawKey, DrawPlan, far_to_near, opaque_state_order, plan_draws, plan_in_order,
    transparent_order,
};
pub use error::RenderError;
pub use frame::Frame;
pub use settings::RenderSettings;

pub use mipmap::{linear_to_srgb, srgb_to_linear};
pub use pipeline::{COLOR_FORMAT, DEPTH_FORMAT};
pub use resources::{MaterialKey, RenderStats};
pub use uniforms::MAX_LIGHTS;

use std::time::Instant;

use crate::gpu::Gpu;
use crate::scene::{ExtractCache, Frustum, SceneGraph};
use draws::InstanceBuffer;
use pipeline::MeshPipeline;
use prepare::Prepared;
use resources::Resources;
use targets::Targets;
use uniforms::{FrameUniforms, frame_uniforms};

/// The frame bind group: the uniforms and the projector's texture.
fn frame_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    buffer: &wgpu::Buffer,
    view: &wgpu::TextureView,
    sampler: &wgpu::Sampler,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("specus frame"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(view),
            },
            wgpu::BindGroupEntry {
                binding: 2,
                resource: wgpu::BindingResource::Sampler(sampler),
            },
        ],
    })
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
    /// The projector texture the frame bind group holds (`None`: the white stand-in).
    frame_texture: Option<crate::scene::ContentKey>,
    instances: InstanceBuffer,
    resources: Resources,
    /// The extraction reused while the scene's revision is unchanged.
    cache: ExtractCache,
    /// What was derived from that extraction.
    prepared: Prepared,
    /// The camera of an off-screen view being rendered ([`Renderer::render_view`]), if any.
    view_camera: Option<crate::scene::ExtractedCamera>,
    /// The off-screen view's own colour and depth targets, kept for the next view of that size.
    view_targets: Option<Targets>,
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
        let instances = InstanceBuffer::new(device, &pipeline.instance_layout, 64);
        let mut resources = Resources::new(device, &gpu.queue, sample_count);
        let scene = SceneGraph::new();
        let (view, sampler) = resources.projector_texture(device, &gpu.queue, &scene, None)?;
        let frame_bind_group =
            frame_bind_group(device, &pipeline.frame_layout, &frame_buffer, view, sampler);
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
            frame_texture: None,
            instances,
            resources,
            cache: ExtractCache::default(),
            view_camera: None,
            view_targets: None,
            prepared: Prepared::default(),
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
        self.scoped(gpu, |r| {
            r.encode_and_submit(gpu, scene)?;
            let rgba8 = r.targets.read(&gpu.device)?;
            Ok(Frame {
                width: r.targets.width,
                height: r.targets.height,
                rgba8,
            })
        })
    }

    /// Renders the scene off-screen through camera node `camera` (any camera of the graph, not only
    /// the active one) into a `width`x`height` target with its own colour and depth buffers (seed
    /// G4), and reads it back. The renderer's own targets and active camera are untouched, so views
    /// and frames can alternate (a mirror, a monitor, a map, a light's view for shadows).
    pub fn render_view(
        &mut self,
        gpu: &Gpu,
        scene: &SceneGraph,
        camera: ermes::NodeId,
        width: u32,
        height: u32,
    ) -> Result<Frame, RenderError> {
        let max = gpu.device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::InvalidSize { width, height, max });
        }
        let (Some(ermes::SgNodeDesc::Camera(c)), Some(world)) = (
            scene.node(camera).and_then(|n| n.desc()),
            scene.world_transform(camera),
        ) else {
            return Err(RenderError::NotACamera(camera));
        };
        let view = crate::scene::world_camera(camera, c, &world);
        let targets = match self.view_targets.take() {
            Some(t) if (t.width, t.height) == (width, height) => t,
            _ => Targets::new(&gpu.device, width, height, self.sample_count),
        };
        let own = std::mem::replace(&mut self.targets, targets);
        self.view_camera = Some(view);
        let frame = self.render(gpu, scene);
        self.view_camera = None;
        self.view_targets = Some(std::mem::replace(&mut self.targets, own));
        frame
    }

    /// Builds and submits a frame without reading it back (for benchmarks and on-screen use):
    /// extraction, culling, uploads, the draw plan, encoding and `queue.submit`. Returns the frame's
    /// counters; the GPU may still be drawing when this returns.
    pub fn submit(&mut self, gpu: &Gpu, scene: &SceneGraph) -> Result<RenderStats, RenderError> {
        self.scoped(gpu, |r| r.encode_and_submit(gpu, scene))?;
        Ok(self.resources.stats)
    }

    /// Blocks until the GPU has finished all submitted work (e.g. the frames of [`submit`]).
    ///
    /// [`submit`]: Self::submit
    pub fn wait_idle(&self, gpu: &Gpu) -> Result<(), RenderError> {
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| RenderError::Gpu(e.to_string()))
    }

    /// Runs `f` inside GPU error scopes, turning validation and out-of-memory errors into errors.
    fn scoped<T>(
        &mut self,
        gpu: &Gpu,
        f: impl FnOnce(&mut Self) -> Result<T, RenderError>,
    ) -> Result<T, RenderError> {
        let oom = gpu.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let result = f(self);
        let validation = pollster::block_on(validation.pop());
        let oom = pollster::block_on(oom.pop());
        match (result, validation.or(oom)) {
            (_, Some(e)) => Err(RenderError::Gpu(e.to_string())),
            (r, None) => r,
        }
    }

    fn encode_and_submit(&mut self, gpu: &Gpu, scene: &SceneGraph) -> Result<(), RenderError> {
        let start = Instant::now();
        if self.cache.refresh(scene) {
            let built = Prepared::build(
                &mut self.resources,
                gpu,
                &self.pipeline,
                scene,
                &self.cache.extracted().drawables,
                &self.cache.extracted().lights,
                self.cache.extracted().projector.map(|p| p.node),
            );
            match built {
                Ok(p) => self.prepared = p,
                Err(e) => {
                    // Re-extract and retry the uploads next frame.
                    self.cache.invalidate();
                    return Err(e);
                }
            }
        }
        let ex = self.cache.extracted();
        let cam = self
            .view_camera
            .or(ex.camera)
            .ok_or(RenderError::NoCamera)?;
        let aspect = self.targets.width as f32 / self.targets.height as f32;
        let frustum = Frustum::new(&cam, f64::from(aspect));
        let (mask, visible) = self.prepared.cull(&frustum)?;
        let fu = frame_uniforms(&cam, &ex.lights, ex.projector.as_ref(), aspect);
        let projector_texture = ex.projector.and_then(|p| p.texture);
        if projector_texture.map(|t| t.1) != self.frame_texture {
            let (view, sampler) = self.resources.projector_texture(
                &gpu.device,
                &gpu.queue,
                scene,
                projector_texture,
            )?;
            self.frame_bind_group = frame_bind_group(
                &gpu.device,
                &self.pipeline.frame_layout,
                &self.frame_buffer,
                view,
                sampler,
            );
            self.frame_texture = projector_texture.map(|t| t.1);
        }
        // The live view textures first (their own submissions), then this frame's plan.
        self.draw_views(gpu, scene)?;
        let (plan, instances) = self.prepared.frame(&mask, cam.eye);
        gpu.queue
            .write_buffer(&self.frame_buffer, 0, bytemuck::bytes_of(&fu));
        if instances.len() > self.instances.capacity {
            let cap = instances.len().next_power_of_two();
            self.instances = InstanceBuffer::new(&gpu.device, &self.pipeline.instance_layout, cap);
        }
        if !instances.is_empty() {
            gpu.queue
                .write_buffer(&self.instances.buffer, 0, bytemuck::cast_slice(instances));
        }
        let triangles = plan
            .batches
            .iter()
            .map(|b| {
                let tris = self
                    .resources
                    .primitives(&b.primitives)
                    .map_or(0, |p| u64::from(p.index_count / 3));
                tris * u64::from(b.count)
            })
            .sum();
        let total = self.prepared.drawables();
        let stats = &mut self.resources.stats;
        stats.visible_objects = visible;
        stats.culled_objects = total - visible;
        stats.draws = plan.batches.len();
        stats.triangles = triangles;
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("specus frame"),
            });
        self.draw_meshes(&mut encoder, &plan, &self.targets);
        self.targets.encode_copy(&mut encoder);
        let commands = encoder.finish();
        let submit = Instant::now();
        gpu.queue.submit([commands]);
        let stats = &mut self.resources.stats;
        stats.build_ns = (submit - start).as_nanos() as u64;
        stats.submit_ns = submit.elapsed().as_nanos() as u64;
        Ok(())
    }

    /// Renders every view texture's camera into its target, each in its own submission (before the
    /// main pass's uniforms and instances are written), leaving out the drawables that sample it.
    fn draw_views(&mut self, gpu: &Gpu, scene: &SceneGraph) -> Result<(), RenderError> {
        let ex = self.cache.extracted();
        let views = ex.view_textures.clone();
        for (texture, key, v) in views {
            let ex = self.cache.extracted();
            let (Some(ermes::SgNodeDesc::Camera(c)), Some(world)) = (
                scene.node(v.camera).and_then(|n| n.desc()),
                scene.world_transform(v.camera),
            ) else {
                return Err(RenderError::ViewCamera {
                    texture,
                    camera: v.camera,
                });
            };
            let cam = crate::scene::world_camera(v.camera, c, &world);
            let aspect = v.width as f32 / v.height as f32;
            let frustum = Frustum::new(&cam, f64::from(aspect));
            let (mut mask, _) = self.prepared.cull(&frustum)?;
            for (i, d) in ex.drawables.iter().enumerate() {
                if d.texture_keys.contains(&key) {
                    mask[i] = false;
                }
            }
            let fu = frame_uniforms(&cam, &ex.lights, ex.projector.as_ref(), aspect);
            let (plan, instances) = self.prepared.frame(&mask, cam.eye);
            let instances = instances.to_vec();
            gpu.queue
                .write_buffer(&self.frame_buffer, 0, bytemuck::bytes_of(&fu));
            if instances.len() > self.instances.capacity {
                let cap = instances.len().next_power_of_two();
                self.instances =
                    InstanceBuffer::new(&gpu.device, &self.pipeline.instance_layout, cap);
            }
            if !instances.is_empty() {
                gpu.queue
                    .write_buffer(&self.instances.buffer, 0, bytemuck::cast_slice(&instances));
            }
            let Some(target) = self.resources.view_targets.get(&key) else {
                continue;
            };
            let mut encoder = gpu
                .device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("specus view"),
                });
            self.draw_meshes(&mut encoder, &plan, target);
            gpu.queue.submit([encoder.finish()]);
        }
        Ok(())
    }

    /// A pass into `targets`: clear, then one instanced indexed draw per batch of the plan, binding
    /// only what changes between batches.
    fn draw_meshes(&self, encoder: &mut wgpu::CommandEncoder, plan: &DrawPlan, targets: &Targets) {
        let c = self.settings.clear_color;
        let clear = wgpu::Color {
            r: f64::from(srgb_to_linear(c[0])),
            g: f64::from(srgb_to_linear(c[1])),
            b: f64::from(srgb_to_linear(c[2])),
            a: f64::from(c[3]) / 255.0,
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("specus main"),
            color_attachments: &[Some(targets.color_attachment(clear))],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &targets.depth_view,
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
        pass.set_bind_group(0, &self.frame_bind_group, &[]);
        pass.set_bind_group(2, &self.instances.bind_group, &[]);
        let mut bound_pipeline = None;
        let mut bound_material = None;
        let mut bound_primitives = None;
        for b in &plan.batches {
            let (Some(prims), Some(mat)) = (
                self.resources.primitives(&b.primitives),
                self.resources.material(&b.material),
            ) else {
                continue;
            };
            if bound_pipeline != Some(b.transparent) {
                let p = if b.transparent {
                    &self.pipeline.blend
                } else {
                    &self.pipeline.opaque
                };
                pass.set_pipeline(p);
                bound_pipeline = Some(b.transparent);
            }
            if bound_material != Some(b.material) {
                pass.set_bind_group(1, &mat.bind_group, &[]);
                bound_material = Some(b.material);
            }
            if bound_primitives != Some(b.primitives) {
                pass.set_vertex_buffer(0, prims.vertices.slice(..));
                pass.set_index_buffer(prims.indices.slice(..), wgpu::IndexFormat::Uint32);
                bound_primitives = Some(b.primitives);
            }
            pass.draw_indexed(0..prims.index_count, 0, b.first..b.first + b.count);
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
