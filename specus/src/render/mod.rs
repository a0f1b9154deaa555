//! The headless renderer: draws a [`SceneGraph`] off-screen and reads the image back.
//!
//! A frame runs in stages: extraction (drawables, camera, lights, fog, shadowers), frustum culling to
//! the visible set, `prepare_*` (mirror changed nodes into GPU buffers and textures, free the
//! resources of deleted nodes, fit each shadower's light to what is seen and cull its casters
//! ([`shadow`]), write the frame uniforms and the per-instance data), the draw plans (`batch`:
//! opaque first, state-sorted and instanced, then blended far to near; one per shadow map), then
//! the passes in [`passes`] (shadow depth, view textures, shadow mask, blur, main: reversed-Z
//! Depth32Float, 4x MSAA resolved into Rgba8UnormSrgb) and the read-back.

mod batch;
mod draws;
mod error;
mod frame_image;
mod geometry;
mod gpu_timer;
mod indirect;
#[cfg(test)]
mod layout_tests;
mod material_table;
mod mipmap;
mod overrides;
mod passes;
mod pipeline;
mod prepare;
mod resources;
mod settings;
mod sh_environment;
mod sh_lighting;
pub(crate) mod shadow;
mod targets;
mod uniforms;
mod vertex;

pub use batch::{
    Batch, DrawKey, DrawPlan, far_to_near, opaque_state_order, plan_draws, plan_in_order,
    transparent_order,
};
pub use error::{RenderError, ShadowerFault};
pub use frame_image::FrameImage;
pub use gpu_timer::{GpuStage, GpuTimes};
pub use overrides::{DebugInset, DebugViews, ShadowOverride, ShadowTechnique, ViewOverrides};
pub use settings::RenderSettings;

pub use mipmap::{linear_to_srgb, srgb_to_linear};
pub use pipeline::{COLOR_FORMAT, DEPTH_FORMAT};
pub use resources::{MaterialKey, RenderStats};
pub use uniforms::MAX_LIGHTS;
pub use vertex::with_tangents;

use std::time::Instant;

use crate::gpu::Gpu;
use crate::scene::{ExtractCache, Frustum, SceneGraph};
use draws::InstanceBuffer;
use passes::blur::MaskBlur;
use passes::main_pass::{self, PassBindings};
use passes::mesh::{FrameTextures, frame_bind_group};
use passes::overlays::{InsetSource, Overlays};
use passes::shadow_depth::ShadowMaps;
use passes::shadow_mask::ShadowMask;
use passes::views::ViewPass;
use pipeline::MeshPipeline;
use prepare::Prepared;
use resources::Resources;
use sh_lighting::{MAX_SH_COEFFS, ShLighting};
pub use sh_lighting::{ShObserver, ShProgress};
use shadow::{ShadowerGpu, plan_shadows};
use targets::Targets;
use uniforms::{FrameUniforms, InstanceGpu, frame_uniforms, light_slots, slot_masks};

/// What the frame bind groups hold besides the uniforms: the projector texture, and the
/// generations of the shadow maps and of the mask targets. They are rebuilt when it changes.
pub(crate) type BindKey = (Option<crate::scene::ContentKey>, u64, u64);

/// The main frame's group-0 bind groups: with the shadow mask (main pass), and with its stand-in
/// (the passes that write the mask).
#[derive(Debug)]
struct FrameGroups {
    main: wgpu::BindGroup,
    unmasked: wgpu::BindGroup,
    key: BindKey,
}

/// The off-screen renderer. Holds GPU mirrors of scene nodes between frames.
#[derive(Debug)]
pub struct Renderer {
    settings: RenderSettings,
    sample_count: u32,
    pipeline: MeshPipeline,
    targets: Targets,
    frame_buffer: wgpu::Buffer,
    frame_groups: Option<FrameGroups>,
    /// The projector texture of this frame (`None`: the white stand-in).
    frame_texture: Option<crate::scene::ContentKey>,
    instances: InstanceBuffer,
    /// This frame's instance data (main plan, then each shadow map's casters), memory reused.
    frame_instances: Vec<InstanceGpu>,
    shadow_maps: ShadowMaps,
    shadow_mask: ShadowMask,
    blur: MaskBlur,
    views: ViewPass,
    /// This frame's shadowers as the shader sees them (the view textures re-derive theirs).
    frame_shadowers: [ShadowerGpu; ermes::MAX_SHADOWERS],
    resources: Resources,
    /// The extraction reused while the scene's revision is unchanged.
    cache: ExtractCache,
    /// What was derived from that extraction.
    prepared: Prepared,
    /// The camera of an off-screen view being rendered ([`Renderer::render_view`]), if any.
    view_camera: Option<crate::scene::ExtractedCamera>,
    /// The off-screen view's own colour and depth targets, kept for the next view of that size.
    view_targets: Option<Targets>,
    /// A viewer's overrides of the scene's shadowers and fog, and its debug views.
    overrides: ViewOverrides,
    overlays: Overlays,
    /// The lighters' precompute and coefficient buffer.
    sh_lighting: ShLighting,
    /// This frame's SH uniforms (`FrameUniforms::sh`, `sh_light`), for the view textures too.
    frame_sh: ([u32; 4], Vec<[f32; 4]>),
    /// Timestamps between the frame's passes, when asked for ([`Renderer::enable_gpu_timer`]).
    gpu_timer: Option<gpu_timer::GpuTimer>,
    /// The submissions of the two last frames, the older first.
    submissions: [Option<wgpu::SubmissionIndex>; 2],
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
        // Internal errors too: a backend that cannot translate a shader (wgpu's GL backend) reports
        // one, and it must be an error, not a panic.
        let internal = device.push_error_scope(wgpu::ErrorFilter::Internal);
        let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
        let pipeline = MeshPipeline::new(device, sample_count);
        let targets = Targets::new(device, w, h, sample_count);
        let frame_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("specus frame uniforms"),
            size: size_of::<FrameUniforms>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut sh_lighting = ShLighting::new(device);
        sh_lighting.progressive = settings.sh_progressive;
        let resources = Resources::new(gpu, sample_count);
        let shared = (&sh_lighting, &resources.material_table);
        let instances = InstanceBuffer::new(device, &pipeline.instance_layout, 64, shared);
        let shadow_mask = ShadowMask::new(device, &pipeline);
        let shadow_maps = ShadowMaps::new(
            device,
            &pipeline,
            resources.projector_view(None),
            &shadow_mask.dummy,
        );
        let blur = MaskBlur::new(device);
        let views = ViewPass::new(device, &pipeline.instance_layout, shared);
        let overlays = Overlays::new(device, &pipeline, sample_count);
        let validation = pollster::block_on(scope.pop());
        if let Some(e) = validation.or(pollster::block_on(internal.pop())) {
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
            frame_groups: None,
            frame_texture: None,
            instances,
            frame_instances: Vec::new(),
            shadow_maps,
            shadow_mask,
            blur,
            views,
            frame_shadowers: [ShadowerGpu::default(); ermes::MAX_SHADOWERS],
            resources,
            cache: ExtractCache::default(),
            view_camera: None,
            view_targets: None,
            prepared: Prepared::default(),
            overrides: ViewOverrides::default(),
            overlays,
            sh_lighting,
            frame_sh: ([0; 4], vec![[0.0; 4]; ermes::MAX_LIGHTERS * MAX_SH_COEFFS]),
            gpu_timer: None,
            submissions: [None, None],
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

    /// A viewer's overrides of the scene's shadowers and fog and its debug views, from the next
    /// frame on.
    pub fn set_overrides(&mut self, overrides: ViewOverrides) {
        if overrides.changes_extraction(&self.overrides) {
            self.cache.invalidate();
        }
        self.overrides = overrides;
    }

    /// Shows SH precomputation as it progresses from the next frame on, or makes frames wait for
    /// it ([`RenderSettings::sh_progressive`]).
    pub fn set_sh_progressive(&mut self, on: bool) {
        self.settings.sh_progressive = on;
        self.sh_lighting.progressive = on;
    }

    /// Keeps finished SH precomputation in `dir` and reads it back for the same job, from the
    /// next new job on ([`crate::sh::save`]; `None`: nothing stored).
    pub fn set_sh_store(&mut self, dir: Option<std::path::PathBuf>) {
        self.sh_lighting.store = dir;
    }

    /// Calls `observer` about every 100 ms while a frame waits for the SH precompute (not with
    /// [`RenderSettings::sh_progressive`], where frames do not wait).
    pub fn set_sh_observer(&mut self, observer: Option<ShObserver>) {
        self.sh_lighting.observer.0 = observer;
    }

    /// SH store files that could not be read (their jobs were computed again) or written since
    /// the last call.
    pub fn take_sh_store_errors(&mut self) -> Vec<crate::sh::ShStoreError> {
        self.sh_lighting.take_store_errors()
    }

    /// Whether [`DebugViews::wireframe`] can be drawn (the device rasterises polygons as lines).
    pub fn has_wireframe(&self) -> bool {
        self.overlays.has_wireframe()
    }

    pub fn overrides(&self) -> ViewOverrides {
        self.overrides
    }

    /// GPU work counters (uploads, resident resources, last frame's draws).
    pub fn stats(&self) -> RenderStats {
        self.resources.stats
    }

    /// Renders the scene from its active camera and reads the image back.
    pub fn render(&mut self, gpu: &Gpu, scene: &SceneGraph) -> Result<FrameImage, RenderError> {
        self.scoped(gpu, |r| {
            r.encode_and_submit(gpu, scene)?;
            let rgba8 = r.targets.read(&gpu.device)?;
            Ok(FrameImage {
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
    ) -> Result<FrameImage, RenderError> {
        let max = gpu.device.limits().max_texture_dimension_2d;
        if width == 0 || height == 0 || width > max || height > max {
            return Err(RenderError::InvalidSize { width, height, max });
        }
        // In the frame the scene is extracted in (the active camera's group).
        let anchor = scene.anchor(self.settings.anchoring);
        let (Some(ermes::SgNodeDesc::Camera(c)), Some(world)) = (
            scene.node(camera).and_then(|n| n.desc()),
            scene.anchored_transform(anchor, camera),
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

    /// Makes every later frame write GPU timestamps between its passes, for
    /// [`gpu_times`](Self::gpu_times); false (and no timing) where the adapter cannot.
    pub fn enable_gpu_timer(&mut self, gpu: &Gpu) -> bool {
        if self.gpu_timer.is_none() {
            self.gpu_timer = gpu_timer::GpuTimer::new(&gpu.device, &gpu.queue);
        }
        self.gpu_timer.is_some()
    }

    /// The GPU time of the last frame's passes (waiting for it); `None` without
    /// [`enable_gpu_timer`](Self::enable_gpu_timer).
    pub fn gpu_times(&self, gpu: &Gpu) -> Result<Option<GpuTimes>, RenderError> {
        self.gpu_timer
            .as_ref()
            .map(|t| t.read(&gpu.device))
            .transpose()
    }

    /// Blocks until the GPU has finished the frame submitted before the last one: with one frame
    /// in flight, the CPU builds the next frame while the GPU draws the last (what a real-time
    /// loop does; [`wait_idle`](Self::wait_idle) after each frame serialises the two).
    pub fn wait_previous(&self, gpu: &Gpu) -> Result<(), RenderError> {
        let Some(index) = self.submissions[0].clone() else {
            return Ok(());
        };
        gpu.device
            .poll(wgpu::PollType::Wait {
                submission_index: Some(index),
                timeout: None,
            })
            .map(|_| ())
            .map_err(|e| RenderError::Gpu(e.to_string()))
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

    /// The frame bind groups' textures: the projector's, the shadow maps, and the mask (`masked`)
    /// or its stand-in.
    fn frame_textures(&self, masked: bool) -> FrameTextures<'_> {
        let mask = match (&self.shadow_mask.targets, masked) {
            (Some(t), true) => &t.mask,
            _ => &self.shadow_mask.dummy,
        };
        FrameTextures {
            projector: self.resources.projector_view(self.frame_texture),
            shadow_maps: self.shadow_maps.views(),
            shadow_compare: &self.shadow_maps.compare,
            shadow_mask: mask,
        }
    }

    fn bind_key(&self) -> BindKey {
        (
            self.frame_texture,
            self.shadow_maps.generation,
            self.shadow_mask.generation,
        )
    }

    /// Makes the frame's projector texture resident and records it.
    fn prepare_projector(&mut self, gpu: &Gpu, scene: &SceneGraph) -> Result<(), RenderError> {
        let texture = self.cache.extracted().projector.and_then(|p| p.texture);
        self.resources
            .projector_texture(&gpu.device, &gpu.queue, scene, texture)?;
        self.frame_texture = texture.map(|t| t.1);
        Ok(())
    }

    /// Re-creates the main frame's bind groups if what they hold changed.
    fn prepare_frame_groups(&mut self, gpu: &Gpu) {
        let key = self.bind_key();
        if self.frame_groups.as_ref().is_some_and(|g| g.key == key) {
            return;
        }
        let layout = &self.pipeline.frame_layout;
        let main = frame_bind_group(
            &gpu.device,
            layout,
            &self.frame_buffer,
            &self.frame_textures(true),
        );
        let unmasked = frame_bind_group(
            &gpu.device,
            layout,
            &self.frame_buffer,
            &self.frame_textures(false),
        );
        self.frame_groups = Some(FrameGroups {
            main,
            unmasked,
            key,
        });
    }

    fn encode_and_submit(&mut self, gpu: &Gpu, scene: &SceneGraph) -> Result<(), RenderError> {
        let start = Instant::now();
        let reextracted = self.cache.refresh(scene, self.settings.anchoring);
        self.resources.stats.reextracted = reextracted;
        self.resources.stats.moved_drawables = self.cache.moved().len();
        if reextracted {
            self.overrides.apply(self.cache.extracted_mut());
            self.sh_lighting
                .prepare_extraction(&gpu.device, scene, self.cache.extracted());
            let built = Prepared::build(
                &mut self.resources,
                gpu,
                &self.pipeline,
                scene,
                self.cache.extracted(),
                &self.sh_lighting,
            );
            match built {
                Ok(p) => self.prepared = p,
                Err(e) => {
                    // Re-extract and retry the uploads next frame.
                    self.cache.invalidate();
                    return Err(e);
                }
            }
        } else {
            self.prepared
                .update_moved(self.cache.extracted(), self.cache.moved());
        }
        let extracted_at = Instant::now();
        let ex = self.cache.extracted();
        let cam = self
            .view_camera
            .or(ex.camera)
            .ok_or(RenderError::NoCamera)?;
        let (width, height) = (self.targets.width, self.targets.height);
        let aspect = width as f32 / height as f32;
        let frustum = Frustum::new(&cam, f64::from(aspect));
        let (mask, visible) = self.prepared.cull(&frustum)?;
        let culled_at = Instant::now();
        let mut fu = frame_uniforms(&cam, &ex.lights, ex.projector.as_ref(), aspect);
        // SH: finished transfer uploaded, each lighter's light vector.
        let (vectors, replaced, ready) = self.sh_lighting.prepare_frame(&gpu.queue, scene, ex);
        let slots = light_slots(&ex.lights);
        // Masks by light index as for drawables (lights beyond the 64th in every mask), to slots.
        fu.sh = [
            ready,
            slot_masks(replaced[0], &slots).0,
            slot_masks(replaced[1], &slots).0,
            0,
        ];
        fu.sh_light.copy_from_slice(&vectors);
        self.frame_sh = (fu.sh, vectors);
        let debug = self.overrides.debug;
        let spheres = self
            .prepared
            .visible_spheres(&mask)
            .map(|s| ((s.center - cam.eye).as_vec3(), s.radius as f32));
        self.overlays
            .prepare(&gpu.device, &gpu.queue, &debug, fu.view_proj, spheres);
        // Shadows: each shadower's light fitted to what is seen, its casters culled.
        let max_map = gpu.device.limits().max_texture_dimension_2d;
        let shadows_from = Instant::now();
        let (layers, shadowers) = plan_shadows(ex, &mask, (&cam, f64::from(aspect)), max_map)?;
        let shadow_plan = shadows_from.elapsed();
        fu.shadowers = shadowers;
        let mut blur = [None; ermes::MAX_SHADOWERS];
        for l in &layers {
            if let ermes::ShadowFilter::Gradient { blur: b, .. } = ex.shadowers[l.index].desc.filter
            {
                blur[l.index] = Some(b);
            }
        }
        let masked = blur.iter().any(Option::is_some);
        fu.shadow = [
            ex.shadowers.len().min(ermes::MAX_SHADOWERS) as u32,
            u32::from(masked),
            0,
            0,
        ];
        self.frame_shadowers = shadowers;
        for (j, l) in layers.iter().enumerate() {
            self.shadow_maps.ensure(&gpu.device, l.index, l.extent());
            let clip = l.frustum.clip_from_relative(cam.eye).as_mat4();
            self.shadow_maps.write_camera(&gpu.queue, j, clip);
        }
        if masked {
            self.shadow_mask.ensure(&gpu.device, width, height);
            self.blur.write(&gpu.queue, &blur);
        }
        self.prepare_projector(gpu, scene)?;
        self.prepare_frame_groups(gpu);
        // The instances: the viewer's plan first, then each map's casters (opaque only).
        let plans_from = Instant::now();
        let mut instances = std::mem::take(&mut self.frame_instances);
        instances.clear();
        let mut plan = self
            .prepared
            .frame_into(&mask, cam.eye, false, &mut instances);
        let mut shadow_plans: Vec<(usize, DrawPlan)> = layers
            .iter()
            .enumerate()
            .map(|(j, l)| {
                let p = self
                    .prepared
                    .frame_into(&l.casters, cam.eye, true, &mut instances);
                (j, p)
            })
            .collect();
        let upload_from = Instant::now();
        gpu.queue
            .write_buffer(&self.frame_buffer, 0, bytemuck::bytes_of(&fu));
        self.instances.ensure(
            &gpu.device,
            &self.pipeline.instance_layout,
            instances.len(),
            (&self.sh_lighting, &self.resources.material_table),
        );
        if !instances.is_empty() {
            gpu.queue
                .write_buffer(&self.instances.buffer, 0, bytemuck::cast_slice(&instances));
        }
        self.frame_instances = instances;
        // The plans' indirect arguments (the view textures' plans, drawn in their own
        // submissions, draw batch by batch).
        let mut plans: Vec<&mut DrawPlan> = std::iter::once(&mut plan)
            .chain(shadow_plans.iter_mut().map(|(_, p)| p))
            .collect();
        self.resources.indirect.prepare(
            &gpu.device,
            &gpu.queue,
            &self.resources.geometry,
            self.settings.indirect_draws,
            &mut plans,
        );
        let planned_at = Instant::now();
        let frame_encoder = |label| {
            gpu.device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some(label) })
        };
        let mut encoder = frame_encoder("specus frame");
        if let Some(t) = &mut self.gpu_timer {
            t.start(&mut encoder);
        }
        // Pass 1: the shadow maps. With live view textures, which sample them and draw in their
        // own submissions, they are submitted first; otherwise they lead the frame's one
        // submission.
        let mut shadow_commands = 0;
        if !shadow_plans.is_empty() {
            shadow_commands = self.shadow_maps.encode(
                &mut encoder,
                &self.resources,
                &self.instances.bind_group,
                (&layers, &shadow_plans),
            );
        }
        if let Some(t) = &mut self.gpu_timer {
            t.mark(&mut encoder, GpuStage::ShadowMaps);
        }
        if !self.cache.extracted().view_textures.is_empty() {
            if !shadow_plans.is_empty() {
                gpu.queue.submit([encoder.finish()]);
                encoder = frame_encoder("specus frame");
            }
            // Pass 2: the live view textures (their own submissions, uniforms and instances).
            self.draw_views(gpu, scene, &layers)?;
        }
        self.count_frame(&plan, &shadow_plans, visible);
        let Some(groups) = &self.frame_groups else {
            return Err(RenderError::Gpu("frame bind groups missing".into()));
        };
        // Passes 3 and 4: the shadow mask and its blur.
        if masked && let Some(t) = &self.shadow_mask.targets {
            self.shadow_mask.encode(
                &mut encoder,
                &self.resources,
                &groups.unmasked,
                &self.instances.bind_group,
                &plan,
            );
            self.blur
                .encode(&gpu.device, &mut encoder, t, self.shadow_mask.generation);
        }
        if let Some(t) = &mut self.gpu_timer {
            t.mark(&mut encoder, GpuStage::ShadowMask);
        }
        // Pass 5: the frame.
        let bindings = PassBindings {
            frame: &groups.main,
            instances: &self.instances.bind_group,
        };
        let commands = main_pass::encode(
            &mut encoder,
            &self.resources,
            &self.pipeline,
            bindings,
            &plan,
            &self.targets,
            self.settings.clear_color,
            Some((&self.overlays, &debug)),
        );
        self.resources.stats.draw_commands = commands;
        self.resources.stats.shadow_draw_commands = shadow_commands;
        if let Some(t) = &mut self.gpu_timer {
            t.mark(&mut encoder, GpuStage::Main);
        }
        // Pass 6: the debug inset.
        let inset = match debug.inset {
            DebugInset::None => None,
            DebugInset::ShadowMap => layers
                .first()
                .and_then(|l| self.shadow_maps.map(l.index))
                .map(|(v, size)| InsetSource::Map(v, size)),
            DebugInset::ShadowMask => self
                .shadow_mask
                .targets
                .as_ref()
                .filter(|_| masked)
                .map(|t| InsetSource::Mask(&t.mask, (t.width, t.height))),
        };
        if let Some(source) = inset {
            self.overlays
                .encode_inset(&gpu.device, &mut encoder, &self.targets, source);
        }
        self.targets.encode_copy(&mut encoder);
        if let Some(t) = &mut self.gpu_timer {
            t.mark(&mut encoder, GpuStage::Finish);
            t.resolve(&mut encoder);
        }
        let commands = encoder.finish();
        let submit = Instant::now();
        let index = gpu.queue.submit([commands]);
        self.submissions = [self.submissions[1].take(), Some(index)];
        let stats = &mut self.resources.stats;
        let ns = |d: std::time::Duration| d.as_nanos() as u64;
        stats.extract_ns = ns(extracted_at - start);
        stats.cull_ns = ns(culled_at - extracted_at);
        stats.shadow_plan_ns = ns(shadow_plan);
        stats.plan_ns = ns(planned_at - plans_from);
        stats.upload_ns = ns(planned_at - upload_from);
        stats.encode_ns = ns(submit - planned_at);
        stats.build_ns = (submit - start).as_nanos() as u64;
        stats.submit_ns = submit.elapsed().as_nanos() as u64;
        Ok(())
    }

    /// The frame's counters: objects seen and culled, draws and triangles of the main plan and of
    /// the shadow maps.
    fn count_frame(&mut self, plan: &DrawPlan, shadows: &[(usize, DrawPlan)], visible: usize) {
        let triangles = |p: &DrawPlan| -> u64 {
            p.batches
                .iter()
                .map(|b| {
                    let tris = self
                        .resources
                        .primitives(&b.primitives)
                        .filter(|p| p.topology == ermes::Topology::Triangles)
                        .map_or(0, |p| u64::from(p.index_count() / 3));
                    tris * u64::from(b.count)
                })
                .sum()
        };
        let main = triangles(plan);
        let casters: usize = shadows.iter().map(|(_, p)| p.order.len()).sum();
        let shadow_draws: usize = shadows.iter().map(|(_, p)| p.batches.len()).sum();
        let shadow_tris: u64 = shadows.iter().map(|(_, p)| triangles(p)).sum();
        let total = self.prepared.drawables();
        let stats = &mut self.resources.stats;
        stats.visible_objects = visible;
        stats.culled_objects = total.saturating_sub(visible);
        stats.draws = plan.batches.len();
        stats.triangles = main;
        stats.shadow_maps = shadows.len();
        stats.shadow_casters = casters;
        stats.shadow_draws = shadow_draws;
        stats.shadow_triangles = shadow_tris;
        stats.sh_vertices = self.sh_lighting.vertices();
        stats.sh_refined = self.sh_lighting.refined();
        stats.sh_shaded = self.sh_lighting.shaded();
        stats.sh_stored = self.sh_lighting.stored;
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
