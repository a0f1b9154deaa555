//! The live view textures (render to texture, seed G4): before the main pass, each view texture's
//! camera renders the scene into that texture's own colour and depth targets, leaving out the
//! drawables that show the view (a monitor does not show itself). Each view has its own submission,
//! and the pass its own uniforms and instances, so the main frame's are untouched. Views sample the
//! frame's shadow maps (fitted to the main viewer's receivers) and evaluate gradient shadows
//! unblurred, per pixel, since the mask belongs to the main view.

use super::super::draws::InstanceBuffer;
use super::super::material_table::MaterialTable;
use super::super::sh_lighting::ShLighting;
use super::super::uniforms::{FrameUniforms, InstanceGpu, frame_uniforms};
use super::super::{RenderError, Renderer, shadow::ShadowerGpu};
use super::main_pass::{self, PassBindings};
use super::mesh::frame_bind_group;
use crate::gpu::Gpu;
use crate::scene::{Frustum, SceneGraph};

/// The view pass's own uniforms, bind group and instances.
#[derive(Debug)]
pub(crate) struct ViewPass {
    uniforms: wgpu::Buffer,
    /// The bind group and the frame binding key it was built for.
    bind_group: Option<(wgpu::BindGroup, super::super::BindKey)>,
    instances: InstanceBuffer,
    scratch: Vec<InstanceGpu>,
}

impl ViewPass {
    pub fn new(
        device: &wgpu::Device,
        instance_layout: &wgpu::BindGroupLayout,
        shared: (&ShLighting, &MaterialTable),
    ) -> ViewPass {
        ViewPass {
            uniforms: device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("specus view uniforms"),
                size: size_of::<FrameUniforms>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }),
            bind_group: None,
            instances: InstanceBuffer::new(device, instance_layout, 64, shared),
            scratch: Vec::new(),
        }
    }
}

impl Renderer {
    /// Renders every view texture's camera into its target (see the module doc); `shadows` are
    /// the frame's shadow layers, whose camera-relative matrices are re-made for each view's eye.
    pub(crate) fn draw_views(
        &mut self,
        gpu: &Gpu,
        scene: &SceneGraph,
        shadows: &[super::super::shadow::ShadowLayer],
    ) -> Result<(), RenderError> {
        let views = self.cache.extracted().view_textures.clone();
        if views.is_empty() {
            return Ok(());
        }
        let key = self.bind_key();
        if self.views.bind_group.as_ref().is_none_or(|g| g.1 != key) {
            self.prepare_projector(gpu, scene)?;
            let textures = self.frame_textures(false);
            let group = frame_bind_group(
                &gpu.device,
                &self.pipeline.frame_layout,
                &self.views.uniforms,
                &textures,
            );
            self.views.bind_group = Some((group, key));
        }
        for (texture, key, v) in views {
            let ex = self.cache.extracted();
            let (Some(ermes::SgNodeDesc::Camera(c)), Some(world)) = (
                scene.node(v.camera).and_then(|n| n.desc()),
                scene.anchored_transform(ex.anchor, v.camera),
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
            let mut fu = frame_uniforms(&cam, &ex.lights, ex.projector.as_ref(), aspect);
            fu.shadowers = self.frame_shadowers;
            for layer in shadows {
                let sh = &ex.shadowers[layer.index];
                let slot = fu.shadowers[layer.index].mode[0] as usize;
                fu.shadowers[layer.index] =
                    ShadowerGpu::new(&sh.desc, slot, &layer.frustum, cam.eye);
            }
            fu.shadow = [ex.shadowers.len().min(ermes::MAX_SHADOWERS) as u32, 0, 0, 0];
            fu.sh = self.frame_sh.0;
            fu.sh_light.copy_from_slice(&self.frame_sh.1);
            self.views.scratch.clear();
            let plan = self
                .prepared
                .frame_into(&mask, cam.eye, false, &mut self.views.scratch);
            gpu.queue
                .write_buffer(&self.views.uniforms, 0, bytemuck::bytes_of(&fu));
            let n = self.views.scratch.len();
            self.views.instances.ensure(
                &gpu.device,
                &self.pipeline.instance_layout,
                n,
                (&self.sh_lighting, &self.resources.material_table),
            );
            if n > 0 {
                gpu.queue.write_buffer(
                    &self.views.instances.buffer,
                    0,
                    bytemuck::cast_slice(&self.views.scratch),
                );
            }
            let (Some(target), Some((group, _))) = (
                self.resources.view_targets.get(&key),
                self.views.bind_group.as_ref(),
            ) else {
                continue;
            };
            let mut encoder = gpu
                .device
                .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                    label: Some("specus view"),
                });
            let bindings = PassBindings {
                frame: group,
                instances: &self.views.instances.bind_group,
            };
            main_pass::encode(
                &mut encoder,
                &self.resources,
                &self.pipeline,
                bindings,
                &plan,
                target,
                self.settings.clear_color,
                None,
            );
            gpu.queue.submit([encoder.finish()]);
        }
        Ok(())
    }
}
