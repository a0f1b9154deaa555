//! What the mesh passes share: the frame bind group (uniforms, projector, shadow maps, mask) and
//! the loop that issues a draw plan's instanced batches.

use super::super::batch::{Batch, DrawPlan};
use super::super::pipeline::{SHADOW_COMPARE_BINDING, SHADOW_MAP_BINDINGS, SHADOW_MASK_BINDING};
use super::super::resources::{GpuMaterial, GpuPrimitives, Resources};

/// The textures and samplers of a frame bind group besides its uniform buffer.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FrameTextures<'a> {
    pub projector: (&'a wgpu::TextureView, &'a wgpu::Sampler),
    pub shadow_maps: [&'a wgpu::TextureView; ermes::MAX_SHADOWERS],
    pub shadow_compare: &'a wgpu::Sampler,
    pub shadow_mask: &'a wgpu::TextureView,
}

/// A frame bind group (group 0 of `shaders/mesh.wgsl`).
pub(crate) fn frame_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    buffer: &wgpu::Buffer,
    t: &FrameTextures<'_>,
) -> wgpu::BindGroup {
    let view = |binding, v| wgpu::BindGroupEntry {
        binding,
        resource: wgpu::BindingResource::TextureView(v),
    };
    let mut entries = vec![
        wgpu::BindGroupEntry {
            binding: 0,
            resource: buffer.as_entire_binding(),
        },
        view(1, t.projector.0),
        wgpu::BindGroupEntry {
            binding: 2,
            resource: wgpu::BindingResource::Sampler(t.projector.1),
        },
        wgpu::BindGroupEntry {
            binding: SHADOW_COMPARE_BINDING,
            resource: wgpu::BindingResource::Sampler(t.shadow_compare),
        },
        view(SHADOW_MASK_BINDING, t.shadow_mask),
    ];
    for (binding, v) in SHADOW_MAP_BINDINGS.iter().zip(t.shadow_maps) {
        entries.push(view(*binding, v));
    }
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("specus frame"),
        layout,
        entries: &entries,
    })
}

/// Issues the plan's batches into `pass` (bind groups 0 and 2 already set): one instanced indexed
/// draw per batch, binding only what changes. `pipeline` picks each batch's pipeline from the batch,
/// its material and its primitives (their topology); `None` skips the batch.
pub(crate) fn draw_batches<'p>(
    pass: &mut wgpu::RenderPass<'_>,
    resources: &Resources,
    plan: &DrawPlan,
    pipeline: impl Fn(&Batch, &GpuMaterial, &GpuPrimitives) -> Option<&'p wgpu::RenderPipeline>,
) {
    let mut bound_pipeline: Option<*const wgpu::RenderPipeline> = None;
    let mut bound_material = None;
    let mut bound_primitives = None;
    for b in &plan.batches {
        let (Some(prims), Some(mat)) = (
            resources.primitives(&b.primitives),
            resources.material(&b.material),
        ) else {
            continue;
        };
        let Some(p) = pipeline(b, mat, prims) else {
            continue;
        };
        if bound_pipeline != Some(std::ptr::from_ref(p)) {
            pass.set_pipeline(p);
            bound_pipeline = Some(std::ptr::from_ref(p));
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
