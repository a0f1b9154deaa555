//! The per-instance storage buffer: one [`InstanceGpu`] per drawn object, in batch order, read by the
//! vertex shader at `instance_index` (batches draw `first..first + count`).

use super::uniforms::InstanceGpu;

/// Per-instance data of a frame, grown to the next power of two when a frame needs more.
#[derive(Debug)]
pub(crate) struct InstanceBuffer {
    pub buffer: wgpu::Buffer,
    pub bind_group: wgpu::BindGroup,
    pub capacity: usize,
}

impl InstanceBuffer {
    pub fn new(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        capacity: usize,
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
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: buffer.as_entire_binding(),
            }],
        });
        InstanceBuffer {
            buffer,
            bind_group,
            capacity,
        }
    }
}
