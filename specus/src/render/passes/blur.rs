//! The shadow mask's separable Gaussian blur (seed D7 pass 3, "Soft-Edged Shadows"): a full-screen
//! triangle samples the mask horizontally into the scratch target, then the scratch vertically back
//! into the mask (`shaders/shadow_blur.wgsl`). Every channel (shadower) has its own weights from its
//! [`ermes::BlurParams`] (see [`crate::render::shadow::gaussian_weights`]); a depth-aware channel
//! drops the taps whose eye distance differs from the centre's by more than 2 %, so shadow does not
//! bleed across depth edges.

use bytemuck::{Pod, Zeroable};

use super::shadow_mask::{MASK_FORMAT, MaskTargets};
use crate::render::shadow::gaussian_weights;

/// The relative eye-distance tolerance of the depth-aware blur.
const DEPTH_TOLERANCE: f32 = 0.02;

/// `shaders/shadow_blur.wgsl`: `BlurUniforms`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub(crate) struct BlurUniforms {
    pub weights: [[f32; 4]; 31],
    pub direction: [i32; 4],
    pub depth_aware: [u32; 4],
    pub range: [f32; 4],
}

impl BlurUniforms {
    /// The uniforms of one direction (`(1, 0)` or `(0, 1)`) for the channels' blur settings
    /// (`None`: the channel is not blurred).
    pub fn new(channels: &[Option<ermes::BlurParams>; 4], direction: [i32; 2]) -> BlurUniforms {
        let mut u = BlurUniforms::zeroed();
        let mut half = 0;
        for (c, b) in channels.iter().enumerate() {
            let Some(b) = b else { continue };
            let w = gaussian_weights(b);
            for (k, v) in w.iter().enumerate() {
                u.weights[k][c] = *v;
            }
            half = half.max((b.taps.min(31) / 2) as i32);
            u.depth_aware[c] = u32::from(b.depth_aware);
        }
        u.direction = [direction[0], direction[1], half, 0];
        u.range = [0.0, 0.0, 0.0, DEPTH_TOLERANCE];
        u
    }
}

/// The blur's pipeline, uniforms and the bind groups of the current mask targets.
#[derive(Debug)]
pub(crate) struct MaskBlur {
    layout: wgpu::BindGroupLayout,
    pipeline: wgpu::RenderPipeline,
    horizontal: wgpu::Buffer,
    vertical: wgpu::Buffer,
    /// (horizontal, vertical) bind groups and the mask generation they were built for.
    groups: Option<(wgpu::BindGroup, wgpu::BindGroup, u64)>,
}

fn texture_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable: false },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

impl MaskBlur {
    pub fn new(device: &wgpu::Device) -> MaskBlur {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("specus shadow_blur.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                include_str!("../../../../shaders/shadow_blur.wgsl").into(),
            ),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("specus shadow blur"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: wgpu::BufferSize::new(size_of::<BlurUniforms>() as u64),
                    },
                    count: None,
                },
                texture_entry(1),
                texture_entry(2),
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("specus shadow blur"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("specus shadow blur"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_fullscreen"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("fs_blur"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: MASK_FORMAT,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let buffer = || {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("specus shadow blur uniforms"),
                size: size_of::<BlurUniforms>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            })
        };
        MaskBlur {
            layout,
            pipeline,
            horizontal: buffer(),
            vertical: buffer(),
            groups: None,
        }
    }

    /// Writes this frame's weights.
    pub fn write(&self, queue: &wgpu::Queue, channels: &[Option<ermes::BlurParams>; 4]) {
        let h = BlurUniforms::new(channels, [1, 0]);
        let v = BlurUniforms::new(channels, [0, 1]);
        queue.write_buffer(&self.horizontal, 0, bytemuck::bytes_of(&h));
        queue.write_buffer(&self.vertical, 0, bytemuck::bytes_of(&v));
    }

    /// Blurs `t.mask` in place (through `t.scratch`); `generation` identifies the targets.
    pub fn encode(
        &mut self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        t: &MaskTargets,
        generation: u64,
    ) {
        if self.groups.as_ref().is_none_or(|g| g.2 != generation) {
            let group = |buffer: &wgpu::Buffer, source| {
                device.create_bind_group(&wgpu::BindGroupDescriptor {
                    label: Some("specus shadow blur"),
                    layout: &self.layout,
                    entries: &[
                        wgpu::BindGroupEntry {
                            binding: 0,
                            resource: buffer.as_entire_binding(),
                        },
                        wgpu::BindGroupEntry {
                            binding: 1,
                            resource: wgpu::BindingResource::TextureView(source),
                        },
                        wgpu::BindGroupEntry {
                            binding: 2,
                            resource: wgpu::BindingResource::TextureView(&t.eye_depth),
                        },
                    ],
                })
            };
            self.groups = Some((
                group(&self.horizontal, &t.mask),
                group(&self.vertical, &t.scratch),
                generation,
            ));
        }
        let Some((h, v, _)) = &self.groups else {
            return;
        };
        for (group, target) in [(h, &t.scratch), (v, &t.mask)] {
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("specus shadow blur"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::WHITE),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, group, &[]);
            pass.draw(0..3, 0..1);
        }
    }
}
