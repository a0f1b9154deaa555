//! Per-draw uniform slots: one buffer, one aligned slot per draw, bound with dynamic offsets.

use super::uniforms::DrawUniforms;

/// Per-draw uniforms live in one buffer, one aligned slot per draw (dynamic offsets).
#[derive(Debug)]
pub(crate) struct DrawSlots {
    pub buffer: wgpu::Buffer,
    pub bind_group: wgpu::BindGroup,
    pub stride: u64,
    pub capacity: usize,
}

impl DrawSlots {
    pub fn new(
        device: &wgpu::Device,
        layout: &wgpu::BindGroupLayout,
        capacity: usize,
    ) -> DrawSlots {
        let align = u64::from(device.limits().min_uniform_buffer_offset_alignment);
        let stride = (size_of::<DrawUniforms>() as u64).next_multiple_of(align);
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("specus draws"),
            size: stride * capacity as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("specus draws"),
            layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                    buffer: &buffer,
                    offset: 0,
                    size: wgpu::BufferSize::new(size_of::<DrawUniforms>() as u64),
                }),
            }],
        });
        DrawSlots {
            buffer,
            bind_group,
            stride,
            capacity,
        }
    }
}
