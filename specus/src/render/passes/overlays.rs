//! The debug overlays a viewer asks for ([`DebugViews`]): the wireframe of every triangle drawn and
//! the culler's bounding spheres (three great circles each), drawn at the end of the main pass over
//! the shaded frame, depth tested against it but not written; and an inset of the first shadower's
//! depth map or of the shadow mask in the bottom-right corner, drawn over the resolved frame through
//! a viewport. Shaders: `shaders/overlays.wgsl`, and `fs_wire` of `shaders/mesh.wgsl`.
//!
//! The wireframe needs line rasterisation of polygons (`Features::POLYGON_MODE_LINE`, requested by
//! [`crate::Gpu`] where the adapter has it); without it [`Overlays::has_wireframe`] is false and
//! the toggle draws nothing.

use std::num::NonZeroU64;

use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};
use wgpu::util::DeviceExt;

use super::super::batch::DrawPlan;
use super::super::overrides::DebugViews;
use super::super::pipeline::{COLOR_FORMAT, DEPTH_FORMAT, MeshPipeline};
use super::super::resources::Resources;
use super::super::targets::Targets;
use super::super::vertex::vertex_layout;
use super::mesh::{Choice, draw_batches};

/// Segments of each unit circle.
const SEGMENTS: usize = 32;
/// The line-list vertices of the three unit circles (in the xy, yz and zx planes).
const CIRCLE_VERTICES: u32 = (3 * SEGMENTS * 2) as u32;
/// The bounding spheres' colour (linear RGBA).
const SPHERE_COLOR: [f32; 4] = [1.0, 0.8, 0.05, 1.0];
/// The inset's height as a fraction of the frame's, and its margin in pixels.
const INSET_FRACTION: f32 = 0.35;
const INSET_MARGIN: f32 = 8.0;

/// One bounding sphere as the line shader takes it.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct SphereInstance {
    /// xyz: camera-relative centre, w: radius.
    pub sphere: [f32; 4],
    pub color: [f32; 4],
}

/// What an inset shows: a depth map or the mask, with its size in texels.
#[derive(Debug, Clone, Copy)]
pub(crate) enum InsetSource<'a> {
    Map(&'a wgpu::TextureView, (u32, u32)),
    Mask(&'a wgpu::TextureView, (u32, u32)),
}

/// The overlays' pipelines and buffers.
#[derive(Debug)]
pub(crate) struct Overlays {
    /// `None`: the device cannot rasterise polygons as lines.
    wire: Option<wgpu::RenderPipeline>,
    spheres: wgpu::RenderPipeline,
    circles: wgpu::Buffer,
    instances: wgpu::Buffer,
    capacity: usize,
    /// Spheres written for this frame.
    count: u32,
    uniforms: wgpu::Buffer,
    line_group: wgpu::BindGroup,
    map_layout: wgpu::BindGroupLayout,
    mask_layout: wgpu::BindGroupLayout,
    inset_map: wgpu::RenderPipeline,
    inset_mask: wgpu::RenderPipeline,
}

/// The three unit circles as a line list.
fn circle_vertices() -> Vec<[f32; 3]> {
    let point = |plane: usize, k: usize| {
        let a = std::f32::consts::TAU * k as f32 / SEGMENTS as f32;
        let (s, c) = a.sin_cos();
        match plane {
            0 => [c, s, 0.0],
            1 => [0.0, c, s],
            _ => [s, 0.0, c],
        }
    };
    (0..3)
        .flat_map(|plane| (0..SEGMENTS).flat_map(move |k| [point(plane, k), point(plane, k + 1)]))
        .collect()
}

fn instance_buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("specus overlay spheres"),
        size: (capacity * size_of::<SphereInstance>()) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

fn texture_layout(
    device: &wgpu::Device,
    binding: u32,
    sample_type: wgpu::TextureSampleType,
) -> wgpu::BindGroupLayout {
    device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("specus overlay inset"),
        entries: &[wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::FRAGMENT,
            ty: wgpu::BindingType::Texture {
                sample_type,
                view_dimension: wgpu::TextureViewDimension::D2,
                multisampled: false,
            },
            count: None,
        }],
    })
}

/// The depth state of the lines drawn into the main pass: tested against the frame (reversed Z),
/// not written; `bias` pulls them towards the eye.
fn line_depth(bias: wgpu::DepthBiasState) -> Option<wgpu::DepthStencilState> {
    Some(wgpu::DepthStencilState {
        format: DEPTH_FORMAT,
        depth_write_enabled: Some(false),
        depth_compare: Some(wgpu::CompareFunction::GreaterEqual),
        stencil: wgpu::StencilState::default(),
        bias,
    })
}

fn color_target() -> [Option<wgpu::ColorTargetState>; 1] {
    [Some(wgpu::ColorTargetState {
        format: COLOR_FORMAT,
        blend: None,
        write_mask: wgpu::ColorWrites::ALL,
    })]
}

impl Overlays {
    pub fn new(device: &wgpu::Device, mesh: &MeshPipeline, sample_count: u32) -> Overlays {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("specus overlays.wgsl"),
            source: wgpu::ShaderSource::Wgsl(
                include_str!("../../../../shaders/overlays.wgsl").into(),
            ),
        });
        let multisample = wgpu::MultisampleState {
            count: sample_count,
            mask: !0,
            alpha_to_coverage_enabled: false,
        };
        let wire = device
            .features()
            .contains(wgpu::Features::POLYGON_MODE_LINE)
            .then(|| {
                device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                    label: Some("specus overlay wireframe"),
                    layout: Some(&mesh.layout),
                    vertex: wgpu::VertexState {
                        module: &mesh.shader,
                        entry_point: Some("vs_main"),
                        compilation_options: Default::default(),
                        buffers: &[Some(vertex_layout())],
                    },
                    primitive: wgpu::PrimitiveState {
                        topology: wgpu::PrimitiveTopology::TriangleList,
                        cull_mode: None,
                        polygon_mode: wgpu::PolygonMode::Line,
                        ..Default::default()
                    },
                    // Edges lie on their own filled triangles: a small bias wins the depth test.
                    depth_stencil: line_depth(wgpu::DepthBiasState {
                        constant: 8,
                        slope_scale: 1.0,
                        clamp: 0.0,
                    }),
                    multisample,
                    fragment: Some(wgpu::FragmentState {
                        module: &mesh.shader,
                        entry_point: Some("fs_wire"),
                        compilation_options: Default::default(),
                        targets: &color_target(),
                    }),
                    multiview_mask: None,
                    cache: None,
                })
            });
        let line_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("specus overlay lines"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::VERTEX,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: NonZeroU64::new(size_of::<Mat4>() as u64),
                },
                count: None,
            }],
        });
        let uniforms = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("specus overlay uniforms"),
            size: size_of::<Mat4>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let line_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("specus overlay lines"),
            layout: &line_layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: uniforms.as_entire_binding(),
            }],
        });
        let sphere_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("specus overlay spheres"),
            bind_group_layouts: &[Some(&line_layout)],
            immediate_size: 0,
        });
        let spheres = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("specus overlay spheres"),
            layout: Some(&sphere_layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_sphere"),
                compilation_options: Default::default(),
                buffers: &[
                    Some(wgpu::VertexBufferLayout {
                        array_stride: size_of::<[f32; 3]>() as u64,
                        step_mode: wgpu::VertexStepMode::Vertex,
                        attributes: &wgpu::vertex_attr_array![0 => Float32x3],
                    }),
                    Some(wgpu::VertexBufferLayout {
                        array_stride: size_of::<SphereInstance>() as u64,
                        step_mode: wgpu::VertexStepMode::Instance,
                        attributes: &wgpu::vertex_attr_array![1 => Float32x4, 2 => Float32x4],
                    }),
                ],
            },
            primitive: wgpu::PrimitiveState {
                topology: wgpu::PrimitiveTopology::LineList,
                ..Default::default()
            },
            depth_stencil: line_depth(wgpu::DepthBiasState::default()),
            multisample,
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("fs_line"),
                compilation_options: Default::default(),
                targets: &color_target(),
            }),
            multiview_mask: None,
            cache: None,
        });
        let circles = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("specus overlay circles"),
            contents: bytemuck::cast_slice(&circle_vertices()),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let map_layout = texture_layout(device, 1, wgpu::TextureSampleType::Depth);
        let mask_layout = texture_layout(
            device,
            2,
            wgpu::TextureSampleType::Float { filterable: false },
        );
        let inset = |layout: &wgpu::BindGroupLayout, entry: &str| {
            let pl = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("specus overlay inset"),
                bind_group_layouts: &[Some(layout)],
                immediate_size: 0,
            });
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("specus overlay inset"),
                layout: Some(&pl),
                vertex: wgpu::VertexState {
                    module: &shader,
                    entry_point: Some("vs_inset"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: wgpu::PrimitiveState::default(),
                depth_stencil: None,
                multisample: wgpu::MultisampleState::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &shader,
                    entry_point: Some(entry),
                    compilation_options: Default::default(),
                    targets: &color_target(),
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let inset_map = inset(&map_layout, "fs_inset_map");
        let inset_mask = inset(&mask_layout, "fs_inset_mask");
        Overlays {
            wire,
            spheres,
            circles,
            instances: instance_buffer(device, 64),
            capacity: 64,
            count: 0,
            uniforms,
            line_group,
            map_layout,
            mask_layout,
            inset_map,
            inset_mask,
        }
    }

    /// Whether the wireframe can be drawn on this device.
    pub fn has_wireframe(&self) -> bool {
        self.wire.is_some()
    }

    /// Writes this frame's bounding spheres (camera-relative centres and radii) when `debug` shows
    /// them, and the frame's view-projection.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        debug: &DebugViews,
        view_proj: [[f32; 4]; 4],
        spheres: impl Iterator<Item = (Vec3, f32)>,
    ) {
        self.count = 0;
        if !debug.bounds {
            return;
        }
        let data: Vec<SphereInstance> = spheres
            .filter(|(c, r)| c.is_finite() && r.is_finite())
            .map(|(c, r)| SphereInstance {
                sphere: [c.x, c.y, c.z, r],
                color: SPHERE_COLOR,
            })
            .collect();
        if data.len() > self.capacity {
            self.capacity = data.len().next_power_of_two();
            self.instances = instance_buffer(device, self.capacity);
        }
        queue.write_buffer(&self.uniforms, 0, bytemuck::cast_slice(&view_proj));
        if !data.is_empty() {
            queue.write_buffer(&self.instances, 0, bytemuck::cast_slice(&data));
        }
        self.count = data.len() as u32;
    }

    /// Draws the wireframe of `plan` and the spheres written by [`prepare`](Self::prepare) into the
    /// main pass, after the frame's own draws (the frame and instance groups still bound).
    pub fn draw_in_main(
        &self,
        pass: &mut wgpu::RenderPass<'_>,
        resources: &Resources,
        plan: &DrawPlan,
        debug: &DebugViews,
    ) {
        if debug.wireframe
            && let Some(wire) = &self.wire
        {
            // The wireframe's fragments are one colour: the material is not read.
            draw_batches(pass, resources, plan, |_, _, _| {
                Choice::without_material(wire)
            });
        }
        if self.count > 0 {
            pass.set_pipeline(&self.spheres);
            pass.set_bind_group(0, &self.line_group, &[]);
            pass.set_vertex_buffer(0, self.circles.slice(..));
            pass.set_vertex_buffer(1, self.instances.slice(..));
            pass.draw(0..CIRCLE_VERTICES, 0..self.count);
        }
    }

    /// Draws `source` over the resolved frame in its bottom-right corner, at its own aspect ratio.
    pub fn encode_inset(
        &self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        targets: &Targets,
        source: InsetSource<'_>,
    ) {
        let (view, (w, h), layout, pipeline, binding) = match source {
            InsetSource::Map(v, size) => (v, size, &self.map_layout, &self.inset_map, 1),
            InsetSource::Mask(v, size) => (v, size, &self.mask_layout, &self.inset_mask, 2),
        };
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("specus overlay inset"),
            layout,
            entries: &[wgpu::BindGroupEntry {
                binding,
                resource: wgpu::BindingResource::TextureView(view),
            }],
        });
        let Some(rect) = inset_rect((targets.width, targets.height), (w, h)) else {
            return;
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("specus overlay inset"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &targets.resolve_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Load,
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: None,
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        let [x, y, iw, ih] = rect;
        pass.set_viewport(x, y, iw, ih, 0.0, 1.0);
        pass.set_pipeline(pipeline);
        pass.set_bind_group(0, &group, &[]);
        pass.draw(0..3, 0..1);
    }
}

/// Where the inset of a `source`-sized texture goes in a `frame`-sized image: `[x, y, w, h]` in
/// pixels, `INSET_FRACTION` of the frame's height (narrower if the frame is), `INSET_MARGIN` from
/// the bottom-right corner; `None` if the frame is too small for one.
pub(crate) fn inset_rect(frame: (u32, u32), source: (u32, u32)) -> Option<[f32; 4]> {
    let (fw, fh) = (frame.0 as f32, frame.1 as f32);
    let aspect = source.0.max(1) as f32 / source.1.max(1) as f32;
    let mut h = (fh * INSET_FRACTION).floor();
    let mut w = (h * aspect).floor();
    let room = fw * 0.5;
    if w > room {
        w = room.floor();
        h = (w / aspect).floor();
    }
    let (x, y) = (fw - INSET_MARGIN - w, fh - INSET_MARGIN - h);
    (w >= 1.0 && h >= 1.0 && x >= 0.0 && y >= 0.0).then_some([x, y, w, h])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circles_are_closed_unit_loops() {
        let v = circle_vertices();
        assert_eq!(v.len(), CIRCLE_VERTICES as usize);
        for p in &v {
            let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            assert!((r - 1.0).abs() < 1e-6, "{p:?}");
        }
        // Each segment starts where the previous one ended, and each circle closes.
        for c in v.chunks(SEGMENTS * 2) {
            for s in 1..SEGMENTS {
                assert_eq!(c[2 * s], c[2 * s - 1]);
            }
            let (first, last) = (c[0], c[2 * SEGMENTS - 1]);
            assert!(first.iter().zip(last).all(|(a, b)| (a - b).abs() < 1e-6));
        }
    }

    #[test]
    fn the_inset_keeps_its_aspect_in_the_corner() {
        assert_eq!(
            inset_rect((1920, 1080), (2048, 2048)),
            Some([1534.0, 694.0, 378.0, 378.0])
        );
        // A mask of the frame's size keeps the frame's aspect.
        let r = inset_rect((480, 270), (480, 270)).expect("room");
        assert!((r[2] / r[3] - 480.0 / 270.0).abs() < 0.02, "{r:?}");
        // A wide atlas is limited to half the frame's width.
        let r = inset_rect((400, 400), (3072, 1024)).expect("room");
        assert_eq!(r[2], 200.0);
        assert_eq!(inset_rect((4, 4), (16, 16)), None);
    }
}
