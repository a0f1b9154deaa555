//! The mesh render pipelines and their bind-group layouts (frame, material, instances): one opaque
//! pipeline (depth writes on, no blending) and one for blended materials (alpha blending over what is
//! behind, depth tested but not written, seed G3), for triangles; those of lines and points are made
//! the first time a frame draws such primitives (most scenes have none).

use std::num::NonZeroU64;
use std::sync::OnceLock;

use ermes::Topology;

use super::uniforms::{FrameUniforms, InstanceGpu, MaterialUniforms};
use super::vertex::vertex_layout;

/// The colour format of the render target: lighting happens in linear space, the store encodes sRGB.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
/// The depth format (reversed Z: cleared to 0, `Greater` passes).
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The material bind group's sampler binding.
pub(crate) const SAMPLER_BINDING: u32 = 2;
/// The material bind group's bindings of texture layers 0..8 (`shaders/mesh.wgsl`: `tex0`..`tex7`).
pub(crate) const TEXTURE_BINDINGS: [u32; ermes::MAX_TEXTURE_LAYERS] = [1, 3, 4, 5, 6, 7, 8, 9];

/// Layouts and the pipeline for one sample count.
#[derive(Debug)]
pub(crate) struct MeshPipeline {
    /// `shaders/mesh.wgsl`, whose other entry points the shadow passes use.
    pub shader: wgpu::ShaderModule,
    /// FrameImage, material and instance bind groups (0, 1, 2).
    pub layout: wgpu::PipelineLayout,
    pub frame_layout: wgpu::BindGroupLayout,
    pub material_layout: wgpu::BindGroupLayout,
    pub instance_layout: wgpu::BindGroupLayout,
    /// Opaque surfaces: a fragment shader without `discard` (early depth test).
    pub opaque: wgpu::RenderPipeline,
    /// Alpha-masked surfaces: the same shader cutting out below the material's cutoff.
    pub masked: wgpu::RenderPipeline,
    pub blend: wgpu::RenderPipeline,
    /// Lines and points, opaque and blended (`[lines opaque, lines blend, points opaque, points
    /// blend]`), each made on first use.
    others: [OnceLock<wgpu::RenderPipeline>; 4],
    device: wgpu::Device,
    sample_count: u32,
}

/// The frame bind group's bindings of the shadowers' depth maps (`shadow_map0..3`).
pub(crate) const SHADOW_MAP_BINDINGS: [u32; ermes::MAX_SHADOWERS] = [3, 4, 5, 6];
/// The frame bind group's comparison sampler and shadow mask bindings.
pub(crate) const SHADOW_COMPARE_BINDING: u32 = 7;
pub(crate) const SHADOW_MASK_BINDING: u32 = 8;

fn depth_entry(binding: u32) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Depth,
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

fn uniform_entry(binding: u32, size: usize) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: NonZeroU64::new(size as u64),
        },
        count: None,
    }
}

impl MeshPipeline {
    pub fn new(device: &wgpu::Device, sample_count: u32) -> MeshPipeline {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("specus mesh.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../../shaders/mesh.wgsl").into()),
        });
        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("specus frame"),
            entries: &[
                uniform_entry(0, size_of::<FrameUniforms>()),
                // The projector's texture and its sampler.
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
                // The shadowers' depth maps, their comparison sampler, the shadow mask.
                depth_entry(SHADOW_MAP_BINDINGS[0]),
                depth_entry(SHADOW_MAP_BINDINGS[1]),
                depth_entry(SHADOW_MAP_BINDINGS[2]),
                depth_entry(SHADOW_MAP_BINDINGS[3]),
                wgpu::BindGroupLayoutEntry {
                    binding: SHADOW_COMPARE_BINDING,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison),
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: SHADOW_MASK_BINDING,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: false },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
            ],
        });
        let mut material_entries = vec![wgpu::BindGroupLayoutEntry {
            binding: SAMPLER_BINDING,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
            count: None,
        }];
        material_entries.extend(TEXTURE_BINDINGS.map(|binding| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type: wgpu::TextureSampleType::Float { filterable: true },
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        }));
        let material_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("specus material"),
            entries: &material_entries,
        });
        let instance_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("specus instances"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Storage { read_only: true },
                        has_dynamic_offset: false,
                        min_binding_size: NonZeroU64::new(size_of::<InstanceGpu>() as u64),
                    },
                    count: None,
                },
                // The SH coefficients of the lighters' vertices (render/sh_lighting.rs).
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::VERTEX,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Storage { read_only: true },
                        has_dynamic_offset: false,
                        min_binding_size: NonZeroU64::new(4),
                    },
                    count: None,
                },
                // The material table (render/material_table.rs).
                wgpu::BindGroupLayoutEntry {
                    binding: 2,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Storage { read_only: true },
                        has_dynamic_offset: false,
                        min_binding_size: NonZeroU64::new(size_of::<MaterialUniforms>() as u64),
                    },
                    count: None,
                },
            ],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("specus mesh"),
            bind_group_layouts: &[
                Some(&frame_layout),
                Some(&material_layout),
                Some(&instance_layout),
            ],
            immediate_size: 0,
        });
        let make = |blend, masked| {
            create(
                device,
                &layout,
                &shader,
                sample_count,
                wgpu::PrimitiveTopology::TriangleList,
                blend,
                masked,
            )
        };
        MeshPipeline {
            opaque: make(false, false),
            masked: make(false, true),
            blend: make(true, false),
            others: Default::default(),
            device: device.clone(),
            sample_count,
            shader,
            layout,
            frame_layout,
            material_layout,
            instance_layout,
        }
    }

    /// The pipeline of a batch of primitives of `topology`: triangles as the material says
    /// (blended, masked or opaque), lines and points blended or opaque (an alpha mask cuts nothing
    /// one pixel wide), made on first use.
    pub fn for_topology(
        &self,
        topology: Topology,
        blend: bool,
        masked: bool,
    ) -> &wgpu::RenderPipeline {
        let (slot, primitive) = match topology {
            Topology::Triangles => {
                return if blend {
                    &self.blend
                } else if masked {
                    &self.masked
                } else {
                    &self.opaque
                };
            }
            Topology::Lines => (0, wgpu::PrimitiveTopology::LineList),
            Topology::Points => (2, wgpu::PrimitiveTopology::PointList),
        };
        self.others[slot + usize::from(blend)].get_or_init(|| {
            create(
                &self.device,
                &self.layout,
                &self.shader,
                self.sample_count,
                primitive,
                blend,
                false,
            )
        })
    }
}

/// One mesh pipeline of `shaders/mesh.wgsl`.
fn create(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    shader: &wgpu::ShaderModule,
    sample_count: u32,
    topology: wgpu::PrimitiveTopology,
    blend: bool,
    masked: bool,
) -> wgpu::RenderPipeline {
    let label = match (topology, blend, masked) {
        (wgpu::PrimitiveTopology::LineList, true, _) => "specus lines blend",
        (wgpu::PrimitiveTopology::LineList, false, _) => "specus lines opaque",
        (wgpu::PrimitiveTopology::PointList, true, _) => "specus points blend",
        (wgpu::PrimitiveTopology::PointList, false, _) => "specus points opaque",
        (_, true, _) => "specus mesh blend",
        (_, false, true) => "specus mesh masked",
        (_, false, false) => "specus mesh opaque",
    };
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: shader,
            entry_point: Some("vs_main"),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            buffers: &[Some(vertex_layout())],
        },
        primitive: wgpu::PrimitiveState {
            topology,
            front_face: wgpu::FrontFace::Ccw,
            // Message-fed geometry has no winding guarantee: draw both sides, light two-sided.
            cull_mode: None,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(!blend),
            depth_compare: Some(wgpu::CompareFunction::Greater),
            stencil: wgpu::StencilState::default(),
            bias: wgpu::DepthBiasState::default(),
        }),
        multisample: wgpu::MultisampleState {
            count: sample_count,
            mask: !0,
            alpha_to_coverage_enabled: false,
        },
        fragment: Some(wgpu::FragmentState {
            module: shader,
            entry_point: Some(if masked { "fs_masked" } else { "fs_main" }),
            compilation_options: wgpu::PipelineCompilationOptions::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: COLOR_FORMAT,
                blend: blend.then_some(wgpu::BlendState::ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}
