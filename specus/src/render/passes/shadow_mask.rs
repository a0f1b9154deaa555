//! The shadow mask (seed D7 pass 2): the scene drawn from the viewer at the frame's size, each
//! pixel's gradient-shadow-mapped visibility (`fs_shadow_mask`, one channel per shadower) and its
//! eye distance, read back by the blur ([`super::blur`]) and then by the main pass in screen space.
//! Opaque and masked surfaces only: blended ones are shadowed per pixel in the main pass. The targets
//! follow the frame's size ([`ShadowMask::ensure`]; a resize re-creates them).

use super::super::batch::DrawPlan;
use super::super::pipeline::{DEPTH_FORMAT, MeshPipeline};
use super::super::resources::Resources;
use super::super::vertex::vertex_layout;
use super::mesh::{Choice, draw_batches};

/// The mask's format: four shadowers' visibilities.
pub(crate) const MASK_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// The eye distance beside it.
pub(crate) const EYE_DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::R32Float;

/// The window-sized targets of the mask and its blur.
#[derive(Debug)]
pub(crate) struct MaskTargets {
    pub width: u32,
    pub height: u32,
    /// The visibility: written by the mask pass, blurred into `scratch` and back.
    pub mask: wgpu::TextureView,
    pub scratch: wgpu::TextureView,
    pub eye_depth: wgpu::TextureView,
    depth: wgpu::TextureView,
}

/// The mask pass: its pipeline and targets.
#[derive(Debug)]
pub(crate) struct ShadowMask {
    pipeline: wgpu::RenderPipeline,
    pub targets: Option<MaskTargets>,
    /// A 1x1 mask bound by the passes that must not read the real one.
    pub dummy: wgpu::TextureView,
    /// Grows whenever the targets are re-created.
    pub generation: u64,
}

/// A one-sample 2D texture that passes render into and later ones sample, and its view.
pub(crate) fn target(
    device: &wgpu::Device,
    label: &str,
    (width, height): (u32, u32),
    format: wgpu::TextureFormat,
) -> wgpu::TextureView {
    device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        })
        .create_view(&Default::default())
}

impl ShadowMask {
    pub fn new(device: &wgpu::Device, p: &MeshPipeline) -> ShadowMask {
        let color = |format| {
            Some(wgpu::ColorTargetState {
                format,
                blend: None,
                write_mask: wgpu::ColorWrites::ALL,
            })
        };
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("specus shadow mask"),
            layout: Some(&p.layout),
            vertex: wgpu::VertexState {
                module: &p.shader,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(vertex_layout())],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::TriangleList,
                cull_mode: None,
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Greater),
                stencil: wgpu::StencilState::default(),
                bias: wgpu::DepthBiasState::default(),
            }),
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &p.shader,
                entry_point: Some("fs_shadow_mask"),
                compilation_options: Default::default(),
                targets: &[color(MASK_FORMAT), color(EYE_DEPTH_FORMAT)],
            }),
            multiview_mask: None,
            cache: None,
        });
        ShadowMask {
            pipeline,
            targets: None,
            dummy: target(device, "specus shadow mask stand-in", (1, 1), MASK_FORMAT),
            generation: 0,
        }
    }

    /// Sizes the targets to the frame (re-created when the size changes).
    pub fn ensure(&mut self, device: &wgpu::Device, width: u32, height: u32) {
        if self
            .targets
            .as_ref()
            .is_some_and(|t| (t.width, t.height) == (width, height))
        {
            return;
        }
        let size = (width, height);
        self.targets = Some(MaskTargets {
            width,
            height,
            mask: target(device, "specus shadow mask", size, MASK_FORMAT),
            scratch: target(device, "specus shadow mask scratch", size, MASK_FORMAT),
            eye_depth: target(
                device,
                "specus shadow mask eye depth",
                size,
                EYE_DEPTH_FORMAT,
            ),
            depth: target(device, "specus shadow mask depth", size, DEPTH_FORMAT),
        });
        self.generation += 1;
    }

    /// Draws the opaque part of the viewer's `plan` into the mask; `frame` is a frame bind group
    /// holding the stand-in mask.
    pub fn encode(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        resources: &Resources,
        frame: &wgpu::BindGroup,
        instances: &wgpu::BindGroup,
        plan: &DrawPlan,
    ) {
        let Some(t) = &self.targets else {
            return;
        };
        let clear = |view, value: f64| wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations {
                load: wgpu::LoadOp::Clear(wgpu::Color {
                    r: value,
                    g: value,
                    b: value,
                    a: value,
                }),
                store: wgpu::StoreOp::Store,
            },
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("specus shadow mask"),
            color_attachments: &[Some(clear(&t.mask, 1.0)), Some(clear(&t.eye_depth, 0.0))],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &t.depth,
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
        pass.set_bind_group(0, frame, &[]);
        pass.set_bind_group(2, instances, &[]);
        draw_batches(&mut pass, resources, plan, |b, _, p| {
            (!b.transparent && p.topology == ermes::Topology::Triangles)
                .then_some(&self.pipeline)
                .and_then(Choice::with_material)
        });
    }
}
