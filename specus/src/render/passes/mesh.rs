//! What the mesh passes share: the frame bind group (uniforms, projector, shadow maps, mask) and
//! the loop that issues a draw plan's instanced batches.

use super::super::batch::{Batch, DrawPlan};
use super::super::indirect::ARGS_SIZE;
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

/// The pipeline a batch is drawn with, and whether it reads the batch's material (bind group 1);
/// one that does not (the opaque shadow casters' depth-only pipeline) lets batches of different
/// materials share a multi-draw.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Choice<'p> {
    pub pipeline: &'p wgpu::RenderPipeline,
    pub reads_material: bool,
}

impl<'p> Choice<'p> {
    pub fn with_material(pipeline: &'p wgpu::RenderPipeline) -> Option<Choice<'p>> {
        Some(Choice {
            pipeline,
            reads_material: true,
        })
    }

    pub fn without_material(pipeline: &'p wgpu::RenderPipeline) -> Option<Choice<'p>> {
        Some(Choice {
            pipeline,
            reads_material: false,
        })
    }
}

/// Issues the plan's batches into `pass` (bind groups 0 and 2 already set), binding only what
/// changes: runs of consecutive batches of one pipeline, texture set (where the pipeline reads the
/// material) and geometry slab as one indirect multi-draw when the plan has indirect arguments
/// ([`super::super::indirect`]), else one instanced indexed draw per batch. `pipeline` picks each
/// batch's pipeline from the batch, its material and its primitives (their topology); `None`
/// skips the batch. Returns the draw commands issued (multi-draws and draws).
pub(crate) fn draw_batches<'p>(
    pass: &mut wgpu::RenderPass<'_>,
    resources: &Resources,
    plan: &DrawPlan,
    pipeline: impl Fn(&Batch, &GpuMaterial, &GpuPrimitives) -> Option<Choice<'p>>,
) -> usize {
    let mut commands = 0;
    let indirect = plan
        .indirect
        .and_then(|base| resources.indirect.buffer().map(|b| (b, base)));
    // The pending run of batches `start..start + len` (indirect only).
    let mut run: Option<(usize, u32)> = None;
    let flush = |pass: &mut wgpu::RenderPass<'_>, run: &mut Option<(usize, u32)>| {
        if let (Some((buffer, base)), Some((start, len))) = (indirect, run.take()) {
            pass.multi_draw_indexed_indirect(buffer, base + start as u64 * ARGS_SIZE, len);
            1
        } else {
            0
        }
    };
    let mut bound_pipeline: Option<*const wgpu::RenderPipeline> = None;
    let mut bound_material = None;
    let mut bound_slab = None;
    for (k, b) in plan.batches.iter().enumerate() {
        let (Some(prims), Some(mat)) = (
            resources.primitives(&b.primitives),
            resources.material(&b.material),
        ) else {
            commands += flush(pass, &mut run);
            continue;
        };
        let Some(choice) = pipeline(b, mat, prims) else {
            commands += flush(pass, &mut run);
            continue;
        };
        let p = choice.pipeline;
        let new_pipeline = bound_pipeline != Some(std::ptr::from_ref(p));
        // Materials of one texture set share a bind group (their uniforms are in the table).
        let new_material = bound_material.is_none()
            || (choice.reads_material && bound_material != Some(mat.texture_set));
        let new_slab = bound_slab != Some(prims.slab);
        if new_pipeline || new_material || new_slab {
            commands += flush(pass, &mut run);
        }
        if new_pipeline {
            pass.set_pipeline(p);
            bound_pipeline = Some(std::ptr::from_ref(p));
        }
        if new_material {
            pass.set_bind_group(1, &mat.bind_group, &[]);
            bound_material = Some(mat.texture_set);
        }
        if new_slab {
            let Some((vertices, indices)) = resources.geometry.buffers(prims.slab) else {
                continue;
            };
            pass.set_vertex_buffer(0, vertices.slice(..));
            pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
            bound_slab = Some(prims.slab);
        }
        if indirect.is_some() {
            run = match run {
                Some((start, len)) => Some((start, len + 1)),
                None => Some((k, 1)),
            };
        } else {
            pass.draw_indexed(
                prims.index_range(),
                prims.base_vertex(),
                b.first..b.first + b.count,
            );
            commands += 1;
        }
    }
    commands + flush(pass, &mut run)
}
