//! The main pass (seed D7 pass 4): the frame's plan drawn into its targets — reversed-Z
//! `Depth32Float`, MSAA resolved into `Rgba8UnormSrgb` — opaque batches with the opaque pipeline,
//! then blended ones far to near (seed G3). Lighting, texturing and shadows are one shader pass
//! (seed G7): each shadowed light's direct term is scaled by its visibility (from the maps, or for
//! gradient shadowers from the blurred mask), ambient light is not.

use super::super::batch::DrawPlan;
use super::super::mipmap::srgb_to_linear;
use super::super::pipeline::MeshPipeline;
use super::super::resources::Resources;
use super::super::targets::Targets;
use super::mesh::{Choice, draw_batches};
use super::overlays::Overlays;
use crate::render::DebugViews;

/// The bind groups a mesh pass draws with.
#[derive(Debug, Clone, Copy)]
pub(crate) struct PassBindings<'a> {
    pub frame: &'a wgpu::BindGroup,
    pub instances: &'a wgpu::BindGroup,
}

/// Clears `targets` to `clear` (sRGB RGBA8) and draws `plan` into them, then the in-pass debug
/// overlays if given. Returns the draw commands the plan took.
#[allow(clippy::too_many_arguments)]
pub(crate) fn encode(
    encoder: &mut wgpu::CommandEncoder,
    resources: &Resources,
    pipeline: &MeshPipeline,
    bindings: PassBindings<'_>,
    plan: &DrawPlan,
    targets: &Targets,
    clear: [u8; 4],
    overlays: Option<(&Overlays, &DebugViews)>,
) -> usize {
    let clear = wgpu::Color {
        r: f64::from(srgb_to_linear(clear[0])),
        g: f64::from(srgb_to_linear(clear[1])),
        b: f64::from(srgb_to_linear(clear[2])),
        a: f64::from(clear[3]) / 255.0,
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
    pass.set_bind_group(0, bindings.frame, &[]);
    pass.set_bind_group(2, bindings.instances, &[]);
    let commands = draw_batches(&mut pass, resources, plan, |b, m, p| {
        Choice::with_material(pipeline.for_topology(p.topology, b.transparent, m.masked))
    });
    if let Some((o, debug)) = overlays {
        o.draw_in_main(&mut pass, resources, plan, debug);
    }
    commands
}
