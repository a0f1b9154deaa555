//! The shadow depth pass (seed D3 pass 1, D7 pass 1): each shadower's casters drawn from its light
//! into its own 32-bit float depth map (`Depth32Float`, depth 0 at the light's near plane, cleared to
//! 1, `Less` passes). Opaque casters run the vertex stage only; alpha-masked ones are cut out as in
//! the main pass; blended materials cast no shadow. A point light's six cube faces are drawn into
//! the cells of its map's 3x2 atlas through viewports. Each map is re-created only when its size
//! changes ([`ShadowMaps::generation`] tells the frame bind groups to follow).

use super::super::batch::DrawPlan;
use super::super::pipeline::MeshPipeline;
use super::super::resources::Resources;
use super::super::shadow::ShadowLayer;
use super::super::uniforms::FrameUniforms;
use super::super::vertex::vertex_layout;
use super::mesh::{Choice, FrameTextures, draw_batches, frame_bind_group};
use bytemuck::Zeroable;

/// The depth format of shadow maps.
pub(crate) const SHADOW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

#[derive(Debug)]
struct ShadowMap {
    size: (u32, u32),
    view: wgpu::TextureView,
}

/// The most layers a frame draws: every slot a point light's six faces.
const MAX_LAYERS: usize = 6 * ermes::MAX_SHADOWERS;

/// The shadowers' depth maps, the uniforms that put each light's camera in the frame slot of the
/// mesh shader, and the depth-only pipelines.
#[derive(Debug)]
pub(crate) struct ShadowMaps {
    maps: [Option<ShadowMap>; ermes::MAX_SHADOWERS],
    /// A 1x1 map bound where a slot has none.
    dummy: wgpu::TextureView,
    /// The main pass's comparison sampler (`z <= map` passes; bilinear: hardware PCF).
    pub compare: wgpu::Sampler,
    layer_buffers: Vec<wgpu::Buffer>,
    layer_bind_groups: Vec<wgpu::BindGroup>,
    opaque: wgpu::RenderPipeline,
    masked: wgpu::RenderPipeline,
    /// Grows whenever a map is re-created.
    pub generation: u64,
}

fn depth_texture(device: &wgpu::Device, size: (u32, u32)) -> wgpu::TextureView {
    super::shadow_mask::target(device, "specus shadow map", size, SHADOW_FORMAT)
}

/// The depth pipeline: opaque casters (`fragment` `None`) run the position-only `vs_depth`, masked
/// ones the mesh vertex shader for their coverage's UVs.
fn depth_pipeline(
    device: &wgpu::Device,
    p: &MeshPipeline,
    fragment: Option<&str>,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("specus shadow depth"),
        layout: Some(&p.layout),
        vertex: wgpu::VertexState {
            module: &p.shader,
            entry_point: Some(if fragment.is_some() {
                "vs_main"
            } else {
                "vs_depth"
            }),
            compilation_options: Default::default(),
            buffers: &[Some(vertex_layout())],
        },
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::TriangleList,
            cull_mode: None,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: SHADOW_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState::default(),
        fragment: fragment.map(|entry| wgpu::FragmentState {
            module: &p.shader,
            entry_point: Some(entry),
            compilation_options: Default::default(),
            targets: &[],
        }),
        multiview_mask: None,
        cache: None,
    })
}

impl ShadowMaps {
    /// `projector` and `mask` are the stand-ins the depth pass's frame bind groups hold (the pass
    /// reads neither).
    pub fn new(
        device: &wgpu::Device,
        p: &MeshPipeline,
        projector: (&wgpu::TextureView, &wgpu::Sampler),
        mask: &wgpu::TextureView,
    ) -> ShadowMaps {
        let dummy = depth_texture(device, (1, 1));
        let compare = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("specus shadow compare"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        });
        let layer_buffers: Vec<wgpu::Buffer> = (0..MAX_LAYERS)
            .map(|_| {
                device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("specus shadow layer uniforms"),
                    size: size_of::<FrameUniforms>() as u64,
                    usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                    mapped_at_creation: false,
                })
            })
            .collect();
        let textures = FrameTextures {
            projector,
            shadow_maps: [&dummy; ermes::MAX_SHADOWERS],
            shadow_compare: &compare,
            shadow_mask: mask,
        };
        let layer_bind_groups = layer_buffers
            .iter()
            .map(|b| frame_bind_group(device, &p.frame_layout, b, &textures))
            .collect();
        ShadowMaps {
            maps: Default::default(),
            opaque: depth_pipeline(device, p, None),
            masked: depth_pipeline(device, p, Some("fs_depth_masked")),
            dummy,
            compare,
            layer_buffers,
            layer_bind_groups,
            generation: 0,
        }
    }

    /// The map of each slot (the 1x1 stand-in where there is none).
    /// Slot `slot`'s map and its size, if it has one.
    pub fn map(&self, slot: usize) -> Option<(&wgpu::TextureView, (u32, u32))> {
        let m = self.maps.get(slot)?.as_ref()?;
        Some((&m.view, m.size))
    }

    pub fn views(&self) -> [&wgpu::TextureView; ermes::MAX_SHADOWERS] {
        std::array::from_fn(|i| self.maps[i].as_ref().map_or(&self.dummy, |m| &m.view))
    }

    /// Makes slot `index`'s map `size` (width, height) texels.
    pub fn ensure(&mut self, device: &wgpu::Device, index: usize, size: (u32, u32)) {
        if self.maps[index].as_ref().is_some_and(|m| m.size == size) {
            return;
        }
        self.maps[index] = Some(ShadowMap {
            size,
            view: depth_texture(device, size),
        });
        self.generation += 1;
    }

    /// Writes layer `layer`'s light camera (camera-relative → light clip) into its uniforms.
    pub fn write_camera(&self, queue: &wgpu::Queue, layer: usize, clip: glam::Mat4) {
        let Some(buffer) = self.layer_buffers.get(layer) else {
            return;
        };
        let mut u = FrameUniforms::zeroed();
        u.view_proj = clip.to_cols_array_2d();
        queue.write_buffer(buffer, 0, bytemuck::bytes_of(&u));
    }

    /// Draws each `(layer, plan)` into its slot's map (see [`ensure`](Self::ensure)): `layers[j]`
    /// with the camera written for `j`; a map is cleared by the first of its layers.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        resources: &Resources,
        instances: &wgpu::BindGroup,
        (layers, plans): (&[ShadowLayer], &[(usize, DrawPlan)]),
    ) -> usize {
        let mut commands = 0;
        let mut cleared = [false; ermes::MAX_SHADOWERS];
        for (j, plan) in plans {
            let (Some(layer), Some(group)) = (layers.get(*j), self.layer_bind_groups.get(*j))
            else {
                continue;
            };
            let index = layer.index;
            let Some(map) = &self.maps[index] else {
                continue;
            };
            let load = if std::mem::replace(&mut cleared[index], true) {
                wgpu::LoadOp::Load
            } else {
                wgpu::LoadOp::Clear(1.0)
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("specus shadow depth"),
                color_attachments: &[],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &map.view,
                    depth_ops: Some(wgpu::Operations {
                        load,
                        store: wgpu::StoreOp::Store,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            let (x, y, side) = layer.viewport();
            let (x, y, side) = (x as f32, y as f32, side as f32);
            pass.set_viewport(x, y, side, side, 0.0, 1.0);
            pass.set_bind_group(0, group, &[]);
            pass.set_bind_group(2, instances, &[]);
            // Lines and points, one pixel wide from the camera, cast no shadow.
            commands += draw_batches(&mut pass, resources, plan, |b, m, p| {
                if b.transparent || p.topology != ermes::Topology::Triangles {
                    None
                } else if m.masked {
                    Choice::with_material(&self.masked)
                } else {
                    // Depth from positions alone: any material will do.
                    Choice::without_material(&self.opaque)
                }
            });
        }
        commands
    }
}
