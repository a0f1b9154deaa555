//! Indirect multi-draws: the frame's draw plans written once as indexed-indirect arguments (one
//! entry per batch: its mesh's index range and base vertex in the geometry arena, its instances),
//! so that a pass issues a run of consecutive batches sharing a pipeline, a texture set (the
//! material's bind group, [`super::material_table`]) and a slab as one
//! `multi_draw_indexed_indirect`, instead of a draw call each.
//!
//! Needs `wgpu::Features::INDIRECT_FIRST_INSTANCE` (each entry names its first instance) and
//! indirect execution; where the device lacks either, or [`RenderSettings::indirect_draws`] is
//! off, plans carry no arguments and the passes draw batch by batch, to the same pixels.
//!
//! [`RenderSettings::indirect_draws`]: super::RenderSettings::indirect_draws

use wgpu::util::DrawIndexedIndirectArgs;

use super::batch::DrawPlan;
use super::geometry::Geometry;

/// Bytes of one entry.
pub(crate) const ARGS_SIZE: u64 = size_of::<DrawIndexedIndirectArgs>() as u64;

/// The frame's indirect-argument buffer, grown to the next power of two of entries when a frame
/// needs more.
#[derive(Debug)]
pub(crate) struct IndirectDraws {
    buffer: Option<wgpu::Buffer>,
    capacity: usize,
    args: Vec<DrawIndexedIndirectArgs>,
    supported: bool,
}

impl IndirectDraws {
    pub fn new(gpu: &crate::Gpu) -> IndirectDraws {
        let first_instance = gpu
            .device
            .features()
            .contains(wgpu::Features::INDIRECT_FIRST_INSTANCE);
        let execution = gpu
            .adapter
            .get_downlevel_capabilities()
            .flags
            .contains(wgpu::DownlevelFlags::INDIRECT_EXECUTION);
        IndirectDraws {
            buffer: None,
            capacity: 0,
            args: Vec::new(),
            supported: first_instance && execution,
        }
    }

    /// The buffer the plans' [`DrawPlan::indirect`] offsets point into.
    pub fn buffer(&self) -> Option<&wgpu::Buffer> {
        self.buffer.as_ref()
    }

    /// Writes the arguments of every batch of `plans` and sets each plan's offset (left `None`
    /// when indirect draws are off). A batch whose mesh is not resident gets an entry that draws
    /// nothing (the passes skip it anyway).
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        geometry: &Geometry,
        enabled: bool,
        plans: &mut [&mut DrawPlan],
    ) {
        for p in plans.iter_mut() {
            p.indirect = None;
        }
        if !(enabled && self.supported) {
            return;
        }
        self.args.clear();
        for plan in plans.iter_mut() {
            plan.indirect = Some(self.args.len() as u64 * ARGS_SIZE);
            self.args.extend(plan.batches.iter().map(|b| {
                let m = geometry.get(&b.primitives);
                DrawIndexedIndirectArgs {
                    index_count: m.map_or(0, |m| m.index_count()),
                    instance_count: b.count,
                    first_index: m.map_or(0, |m| m.index_range().start),
                    base_vertex: m.map_or(0, |m| m.base_vertex()),
                    first_instance: b.first,
                }
            }));
        }
        if self.args.is_empty() {
            return;
        }
        if self.args.len() > self.capacity {
            self.capacity = self.args.len().next_power_of_two();
            self.buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("specus indirect draws"),
                size: self.capacity as u64 * ARGS_SIZE,
                usage: wgpu::BufferUsages::INDIRECT | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            }));
        }
        if let Some(buffer) = &self.buffer {
            queue.write_buffer(buffer, 0, bytemuck::cast_slice(&self.args));
        }
    }
}
