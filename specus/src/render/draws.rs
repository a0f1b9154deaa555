//! The per-instance storage buffer: one [`InstanceGpu`] per drawn object, in batch order, read by the
//! vertex shader at `instance_index` (batches draw `first..first + count`), bound beside the SH
//! coefficients and the material table.

use super::material_table::MaterialTable;
use super::sh_lighting::ShLighting;
use super::uniforms::InstanceGpu;

/// Per-instance data of a frame, grown to the next power of two when a frame needs more.
#[derive(Debug)]
pub(crate) struct InstanceBuffer {
    pub buffer: wgpu::Buffer,
    pub bind_group: wgpu::BindGroup,
    pub capacity: usize,
    /// The [`ShLighting::generation`] of the SH buffer in `bind_group`, and the
    /// [`MaterialTable::generation`] of its material table.
    pub sh_generation: u64,
    pub materials_generation: u64,
}

impl InstanceBuffer {
    pub fn new(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        capacity: usize,
        (sh, materials): (&ShLighting, &MaterialTable),
    ) -> InstanceBuffer {
        let capacity = capacity.max(1);
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("specus instances"),
            size: (size_of::<InstanceGpu>() * capacity) as u64,
            usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("specus instances"),
            layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: buffer.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: sh.buffer.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: materials.buffer().as_entire_binding(),
                },
            ],
        });
        InstanceBuffer {
            buffer,
            bind_group,
            capacity,
            sh_generation: sh.generation,
            materials_generation: materials.generation,
        }
    }

    /// Re-creates the buffer if it holds fewer than `needed` instances, or its bind group an old SH
    /// buffer or material table.
    pub fn ensure(
        &mut self,
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        needed: usize,
        (sh, materials): (&ShLighting, &MaterialTable),
    ) {
        if needed > self.capacity
            || self.sh_generation != sh.generation
            || self.materials_generation != materials.generation
        {
            let cap = needed.max(self.capacity).next_power_of_two();
            *self = InstanceBuffer::new(device, layout, cap, (sh, materials));
        }
    }
}
