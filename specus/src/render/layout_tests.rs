//! The WGSL struct layouts, reflected by naga, against the Rust structs that fill them: every
//! member at the same offset and every struct of the same size, so a field added on one side only
//! fails here instead of corrupting a frame.

use std::mem::{offset_of, size_of};

use super::passes::blur::BlurUniforms;
use super::shadow::ShadowerGpu;
use super::uniforms::{FrameUniforms, InstanceGpu, LightGpu, MaterialUniforms};

/// `(name, offset)` of each member of WGSL struct `name`, and the struct's size.
fn reflect(source: &str, name: &str) -> (Vec<(String, u32)>, u32) {
    let module = naga::front::wgsl::parse_str(source).unwrap_or_else(|e| {
        panic!("{}", e.emit_to_string(source));
    });
    let mut layouter = naga::proc::Layouter::default();
    layouter
        .update(module.to_ctx())
        .expect("the shader's types lay out");
    for (handle, ty) in module.types.iter() {
        if ty.name.as_deref() == Some(name)
            && let naga::TypeInner::Struct { members, .. } = &ty.inner
        {
            let fields = members
                .iter()
                .map(|m| (m.name.clone().unwrap_or_default(), m.offset))
                .collect();
            return (fields, layouter[handle].size);
        }
    }
    panic!("struct {name} not found");
}

fn check(source: &str, name: &str, size: usize, offsets: &[(&str, usize)]) {
    let (fields, wgsl_size) = reflect(source, name);
    assert_eq!(wgsl_size as usize, size, "{name}: WGSL size vs Rust size");
    let wgsl: Vec<(&str, u32)> = fields.iter().map(|(n, o)| (n.as_str(), *o)).collect();
    let rust: Vec<(&str, u32)> = offsets.iter().map(|&(n, o)| (n, o as u32)).collect();
    assert_eq!(wgsl, rust, "{name}: member names and offsets");
}

const MESH: &str = include_str!("../../../shaders/mesh.wgsl");
const BLUR: &str = include_str!("../../../shaders/shadow_blur.wgsl");
const OVERLAYS: &str = include_str!("../../../shaders/overlays.wgsl");

#[test]
fn mesh_shader_structs_match_the_rust_layouts() {
    check(
        MESH,
        "FrameUniforms",
        size_of::<FrameUniforms>(),
        &[
            ("view_proj", offset_of!(FrameUniforms, view_proj)),
            ("ambients", offset_of!(FrameUniforms, ambients)),
            ("counts", offset_of!(FrameUniforms, counts)),
            ("lights", offset_of!(FrameUniforms, lights)),
            ("projector", offset_of!(FrameUniforms, projector)),
            ("projector_mode", offset_of!(FrameUniforms, projector_mode)),
            ("shadowers", offset_of!(FrameUniforms, shadowers)),
            ("shadow", offset_of!(FrameUniforms, shadow)),
            ("view_dir", offset_of!(FrameUniforms, view_dir)),
            ("sh", offset_of!(FrameUniforms, sh)),
            ("sh_light", offset_of!(FrameUniforms, sh_light)),
        ],
    );
    check(
        MESH,
        "Light",
        size_of::<LightGpu>(),
        &[
            ("position", offset_of!(LightGpu, position)),
            ("direction", offset_of!(LightGpu, direction)),
            ("color", offset_of!(LightGpu, color)),
            ("attenuation", offset_of!(LightGpu, attenuation)),
        ],
    );
    check(
        MESH,
        "Shadower",
        size_of::<ShadowerGpu>(),
        &[
            ("clip", offset_of!(ShadowerGpu, clip)),
            ("mode", offset_of!(ShadowerGpu, mode)),
            ("bias", offset_of!(ShadowerGpu, bias)),
            ("light", offset_of!(ShadowerGpu, light)),
            ("position", offset_of!(ShadowerGpu, position)),
            ("gradient", offset_of!(ShadowerGpu, gradient)),
            ("range", offset_of!(ShadowerGpu, range)),
        ],
    );
    check(
        MESH,
        "Material",
        size_of::<MaterialUniforms>(),
        &[
            ("ambient", offset_of!(MaterialUniforms, ambient)),
            ("diffuse", offset_of!(MaterialUniforms, diffuse)),
            ("specular", offset_of!(MaterialUniforms, specular)),
            ("emissive", offset_of!(MaterialUniforms, emissive)),
            ("flags", offset_of!(MaterialUniforms, flags)),
            ("combine", offset_of!(MaterialUniforms, combine)),
            ("maps", offset_of!(MaterialUniforms, maps)),
            ("map_params", offset_of!(MaterialUniforms, map_params)),
            ("metal_rough", offset_of!(MaterialUniforms, metal_rough)),
            ("uv", offset_of!(MaterialUniforms, uv)),
        ],
    );
    check(
        MESH,
        "Instance",
        size_of::<InstanceGpu>(),
        &[
            ("model", offset_of!(InstanceGpu, model)),
            ("normal", offset_of!(InstanceGpu, normal)),
            ("flags", offset_of!(InstanceGpu, flags)),
            ("fog", offset_of!(InstanceGpu, fog)),
            ("fog_color", offset_of!(InstanceGpu, fog_color)),
            ("sh", offset_of!(InstanceGpu, sh)),
        ],
    );
}

#[test]
fn blur_shader_struct_matches_the_rust_layout() {
    check(
        BLUR,
        "BlurUniforms",
        size_of::<BlurUniforms>(),
        &[
            ("weights", offset_of!(BlurUniforms, weights)),
            ("direction", offset_of!(BlurUniforms, direction)),
            ("depth_aware", offset_of!(BlurUniforms, depth_aware)),
            ("range", offset_of!(BlurUniforms, range)),
        ],
    );
}

#[test]
fn overlay_uniforms_are_the_frames_matrix() {
    // `Overlays::prepare` writes the frame's `view_proj` ([[f32; 4]; 4]) as the whole buffer.
    check(
        OVERLAYS,
        "LineUniforms",
        size_of::<[[f32; 4]; 4]>(),
        &[("view_proj", 0)],
    );
}

#[test]
fn every_shader_validates() {
    for (name, source) in [
        ("mesh.wgsl", MESH),
        ("shadow_blur.wgsl", BLUR),
        ("overlays.wgsl", OVERLAYS),
    ] {
        let module = naga::front::wgsl::parse_str(source)
            .unwrap_or_else(|e| panic!("{name}: {}", e.emit_to_string(source)));
        naga::valid::Validator::new(
            naga::valid::ValidationFlags::all(),
            naga::valid::Capabilities::default(),
        )
        .validate(&module)
        .unwrap_or_else(|e| panic!("{name}: {e:?}"));
    }
}

/// The vertex inputs of WGSL struct `VertexIn`: `(location, component count)` of each member, all
/// of them `f32` vectors.
fn vertex_inputs(source: &str) -> Vec<(u32, u32)> {
    let module = naga::front::wgsl::parse_str(source).unwrap_or_else(|e| {
        panic!("{}", e.emit_to_string(source));
    });
    let (_, ty) = module
        .types
        .iter()
        .find(|(_, t)| t.name.as_deref() == Some("VertexIn"))
        .expect("struct VertexIn");
    let naga::TypeInner::Struct { members, .. } = &ty.inner else {
        panic!("VertexIn is not a struct");
    };
    members
        .iter()
        .map(|m| {
            let Some(naga::Binding::Location { location, .. }) = m.binding else {
                panic!("VertexIn.{:?} has no location", m.name);
            };
            let components = match module.types[m.ty].inner {
                naga::TypeInner::Vector {
                    size,
                    scalar: naga::Scalar::F32,
                } => size as u32,
                ref other => panic!("VertexIn.{:?} is {other:?}", m.name),
            };
            (location, components)
        })
        .collect()
}

#[test]
fn the_vertex_buffer_layout_feeds_the_shaders_vertex_inputs() {
    use super::vertex::{VERTEX_ATTRIBUTES, Vertex};
    let rust: Vec<(u32, u32)> = VERTEX_ATTRIBUTES
        .iter()
        .map(|a| {
            let components = match a.format {
                wgpu::VertexFormat::Float32x2 => 2,
                wgpu::VertexFormat::Float32x3 => 3,
                wgpu::VertexFormat::Float32x4 => 4,
                other => panic!("unexpected vertex format {other:?}"),
            };
            (a.shader_location, components)
        })
        .collect();
    assert_eq!(vertex_inputs(MESH), rust, "VertexIn vs VERTEX_ATTRIBUTES");
    // The attributes tile the Rust vertex: each starts where the previous ends.
    let mut end = 0;
    for (a, (_, components)) in VERTEX_ATTRIBUTES.iter().zip(&rust) {
        assert_eq!(a.offset, end, "attribute {} offset", a.shader_location);
        end += u64::from(*components) * 4;
    }
    assert_eq!(end as usize, size_of::<Vertex>());
}
