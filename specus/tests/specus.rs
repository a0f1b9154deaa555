//! Integration tests of Specus: messages in, pixels out, on the real (software) GPU driver.
//! These fail, not skip, when no adapter is available. One test binary for the crate: the modules
//! below are its topics (draw order, fog, lights, multitexture, picking, projectors, sampling, SH
//! lighting, shadows, view textures).

mod support;

#[path = "specus/draw_order.rs"]
mod draw_order;
#[path = "specus/fog.rs"]
mod fog;
#[path = "specus/lights.rs"]
mod lights;
#[path = "specus/multitexture.rs"]
mod multitexture;
#[path = "specus/pick.rs"]
mod pick;
#[path = "specus/projector.rs"]
mod projector;
#[path = "specus/sampling.rs"]
mod sampling;
#[path = "specus/sh_lighting.rs"]
mod sh_lighting;
#[path = "specus/shadows.rs"]
mod shadows;
#[path = "specus/views.rs"]
mod views;

use ermes::{
    AlphaMode, ApplyMode, CameraDesc, LightDesc, MaterialDesc, NodeId, PrimitivesDesc, SgMessage,
    SgNodeDesc, TextureCombine, TextureDesc, Transform,
};
use specus::render::{linear_to_srgb, srgb_to_linear};
use specus::{FrameImage, Gpu, RenderError, RenderSettings, Renderer, SceneGraph};

const W: u32 = 160;
const H: u32 = 120;

fn gpu() -> Gpu {
    match Gpu::headless() {
        Ok(g) => g,
        Err(e) => panic!("{e}"),
    }
}

fn apply(sg: &mut SceneGraph, msgs: &[SgMessage]) {
    for m in msgs {
        if let Err(e) = sg.apply(m) {
            panic!("{e}");
        }
    }
}

fn node(sg: &mut SceneGraph, id: u32, desc: SgNodeDesc, parent: u32) {
    let id = NodeId(id);
    apply(
        sg,
        &[
            SgMessage::CreateSgNode {
                id,
                kind: desc.kind(),
            },
            SgMessage::SetSgNode {
                id,
                desc: Box::new(desc),
            },
            SgMessage::InitializeSgNode { id },
            SgMessage::AttachSgNodeToSgNode {
                child: id,
                parent: NodeId(parent),
            },
        ],
    );
}

/// A unit box centred on the origin: 24 vertices (flat normals, per-face uvs), 36 indices.
fn unit_box() -> PrimitivesDesc {
    let mut p = PrimitivesDesc::default();
    // (normal, tangent u, tangent v); u × v = n so each face is CCW seen from outside.
    let faces: [([f32; 3], [f32; 3], [f32; 3]); 6] = [
        ([1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        ([-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 1.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
        ([0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]),
    ];
    for (n, u, v) in faces {
        let base = p.positions.len() as u32;
        for (su, sv) in [(-1.0f32, -1.0f32), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            p.positions.push(std::array::from_fn(|i| {
                0.5 * (n[i] + su * u[i] + sv * v[i])
            }));
            p.normals.push(n);
            p.uvs.push([(su + 1.0) / 2.0, (1.0 - sv) / 2.0]);
        }
        p.indices
            .extend([base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    assert_eq!((p.positions.len(), p.indices.len()), (24, 36));
    p
}

fn white() -> MaterialDesc {
    MaterialDesc {
        ambient: [0.0; 3],
        diffuse: [1.0, 1.0, 1.0, 1.0],
        specular: [0.0; 3],
        emissive: [0.0; 3],
        shininess: 16.0,
        apply_mode: ApplyMode::Modulate,
        combine: TextureCombine::Modulate,
        alpha: AlphaMode::Opaque,
        lit_vertex_colors: false,
    }
}

/// Camera on -Y at distance 3 from `center`, looking +Y (Z up).
fn camera(center: [f64; 3]) -> SgNodeDesc {
    SgNodeDesc::Camera(CameraDesc {
        eye: [center[0], center[1] - 3.0, center[2]],
        target: center,
        up: [0.0, 0.0, 1.0],
        fov_y_deg: 45.0,
        near: 0.1,
        far: 100.0,
    })
}

/// A box element: mesh `id`, material `id+1`, primitives `id+2`.
fn box_element(sg: &mut SceneGraph, id: u32, at: [f64; 3], material: MaterialDesc) {
    node(
        sg,
        id,
        SgNodeDesc::Mesh {
            transform: Transform::from_translation(at),
        },
        0,
    );
    node(sg, id + 1, SgNodeDesc::Material(material), id);
    node(sg, id + 2, SgNodeDesc::Primitives(unit_box()), id);
}

/// Light straight down the view axis (+Y), colour 0.6.
const LIGHT: SgNodeDesc = SgNodeDesc::Light(LightDesc::Directional {
    direction: [0.0, 1.0, 0.0],
    color: [0.6; 3],
});

fn render(gpu: &Gpu, sg: &SceneGraph) -> FrameImage {
    let mut r = Renderer::new(gpu, W, H).expect("renderer");
    r.render(gpu, sg).expect("render")
}

fn close(a: [u8; 4], b: [u8; 4], tol: u8) -> bool {
    a.iter().zip(b).all(|(x, y)| x.abs_diff(y) <= tol)
}

#[test]
fn adapter_is_available() {
    let g = gpu();
    let info = g.adapter_info();
    eprintln!("adapter: {info}");
    assert!(!info.name.is_empty());
}

#[test]
fn missing_camera_is_an_error() {
    let g = gpu();
    let mut r = Renderer::new(&g, W, H).expect("renderer");
    assert!(matches!(
        r.render(&g, &SceneGraph::new()),
        Err(RenderError::NoCamera)
    ));
}

#[test]
fn empty_scene_renders_exactly_the_clear_colour() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera([0.0; 3]), 0);
    for clear in [RenderSettings::DEFAULT_CLEAR, [10, 200, 77, 255]] {
        let mut r = Renderer::with_settings(
            &g,
            RenderSettings {
                clear_color: clear,
                ..RenderSettings::new(W, H)
            },
        )
        .expect("renderer");
        let f = r.render(&g, &sg).expect("render");
        assert_eq!(
            (f.width, f.height, f.rgba8.len()),
            (W, H, (W * H * 4) as usize)
        );
        assert!(
            f.rgba8.chunks_exact(4).all(|p| p == clear),
            "clear {clear:?}: got {:?}",
            f.pixel(0, 0)
        );
    }
}

#[test]
fn lit_box_centre_matches_cpu_lambert() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera([0.0; 3]), 0);
    node(&mut sg, 2, LIGHT, 0);
    box_element(
        &mut sg,
        10,
        [0.0; 3],
        MaterialDesc {
            diffuse: [0.8, 0.5, 1.0, 1.0],
            ..white()
        },
    );
    let f = render(&g, &sg);
    // N = -Y faces the camera, L = -direction = -Y: N·L = 1.
    let n_dot_l = 1.0f32;
    let expect = [0.8f32, 0.5, 1.0].map(|d| linear_to_srgb(d * 0.6 * n_dot_l));
    let c = f.pixel(W / 2, H / 2);
    assert!(
        close(c, [expect[0], expect[1], expect[2], 255], 2),
        "centre {c:?} vs {expect:?}"
    );
    assert_eq!(f.pixel(2, 2), RenderSettings::DEFAULT_CLEAR);
    // Vertex colours disable lighting: Ill = vertex colour.
    let mut sg2 = SceneGraph::new();
    node(&mut sg2, 1, camera([0.0; 3]), 0);
    node(
        &mut sg2,
        10,
        SgNodeDesc::Mesh {
            transform: Transform::IDENTITY,
        },
        0,
    );
    node(&mut sg2, 11, SgNodeDesc::Material(white()), 10);
    let mut prims = unit_box();
    prims.colors = vec![[0.25, 0.5, 0.75, 1.0]; 24];
    node(&mut sg2, 12, SgNodeDesc::Primitives(prims), 10);
    let c = render(&g, &sg2).pixel(W / 2, H / 2);
    let expect = [0.25f32, 0.5, 0.75].map(linear_to_srgb);
    assert!(
        close(c, [expect[0], expect[1], expect[2], 255], 1),
        "vertex colour {c:?} vs {expect:?}"
    );
}

fn textured_scene(mode: ApplyMode, texel: [u8; 4]) -> SceneGraph {
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera([0.0; 3]), 0);
    node(&mut sg, 2, LIGHT, 0);
    box_element(
        &mut sg,
        10,
        [0.0; 3],
        MaterialDesc {
            apply_mode: mode,
            ..white()
        },
    );
    let rgba8 = texel.repeat(8 * 8);
    node(
        &mut sg,
        13,
        SgNodeDesc::Texture(TextureDesc {
            width: 8,
            height: 8,
            rgba8,
            sampler: Default::default(),
            role: ermes::TextureRole::Color,
            uv: Default::default(),
        }),
        11,
    );
    sg
}

#[test]
fn texture_replace_and_apply_modes() {
    let g = gpu();
    let texel = [200, 100, 50, 255];
    let f = render(&g, &textured_scene(ApplyMode::Replace, texel));
    let c = f.pixel(W / 2, H / 2);
    assert!(close(c, texel, 1), "Replace: {c:?} vs {texel:?}");

    // The other modes against the seed equations, Ill = 0.6 (white lit by 0.6).
    let tex = texel.map(srgb_to_linear);
    let ill = 0.6f32;
    type Eq = fn(f32, f32, f32) -> f32;
    let modes: [(ApplyMode, Eq); 4] = [
        (ApplyMode::Modulate, |t, i, _| t * i),
        (ApplyMode::HardAdd, |t, i, _| (t + i).min(1.0)),
        (ApplyMode::SoftAdd, |t, i, _| (1.0 - i) * t + i),
        (ApplyMode::Decal, |t, i, a| (1.0 - a) * i + a * t),
    ];
    for (mode, eq) in modes {
        let c = render(&g, &textured_scene(mode, texel)).pixel(W / 2, H / 2);
        let e: [u8; 3] = std::array::from_fn(|k| linear_to_srgb(eq(tex[k], ill, 1.0)));
        assert!(
            close(c, [e[0], e[1], e[2], c[3]], 2),
            "{mode:?}: {c:?} vs {e:?}"
        );
    }
}

#[test]
fn depth_test_keeps_the_near_box_in_front() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera([0.0; 3]), 0);
    let emissive = |rgb: [f32; 3]| MaterialDesc {
        diffuse: [0.0, 0.0, 0.0, 1.0],
        emissive: rgb,
        ..white()
    };
    // The far green box is attached first so draw order alone would put it on top.
    box_element(&mut sg, 20, [0.0, 2.0, 0.0], emissive([0.0, 1.0, 0.0]));
    box_element(&mut sg, 10, [0.0, 0.0, 0.0], emissive([1.0, 0.0, 0.0]));
    let c = render(&g, &sg).pixel(W / 2, H / 2);
    assert_eq!(c, [255, 0, 0, 255]);
}

#[test]
fn camera_relative_rendering_is_precise_far_from_the_origin() {
    let g = gpu();
    let build = |offset: f64| {
        let mut sg = SceneGraph::new();
        let c = [offset, offset, 0.25];
        node(&mut sg, 1, camera(c), 0);
        node(&mut sg, 2, LIGHT, 0);
        box_element(&mut sg, 10, [offset, offset, 0.0], white());
        sg
    };
    let near = render(&g, &build(0.0));
    let far = render(&g, &build(1.5e11));
    let max = near
        .rgba8
        .iter()
        .zip(&far.rgba8)
        .map(|(a, b)| a.abs_diff(*b))
        .max()
        .unwrap_or(0);
    assert!(max <= 1, "max channel difference {max}");
    assert_ne!(near.pixel(W / 2, H / 2), RenderSettings::DEFAULT_CLEAR);
}

#[test]
fn deleting_a_mesh_removes_it_and_frees_its_resources() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera([0.0; 3]), 0);
    node(&mut sg, 2, LIGHT, 0);
    box_element(&mut sg, 10, [0.0; 3], white());
    let mut r = Renderer::new(&g, W, H).expect("renderer");
    let before = r.render(&g, &sg).expect("render");
    assert_ne!(before.pixel(W / 2, H / 2), RenderSettings::DEFAULT_CLEAR);
    assert_eq!(r.stats().resident_primitives, 1);
    // a second frame re-uploads nothing
    r.render(&g, &sg).expect("render");
    assert_eq!(
        (r.stats().primitives_uploads, r.stats().material_uploads),
        (1, 1)
    );
    apply(&mut sg, &[SgMessage::DeleteSgNode { id: NodeId(10) }]);
    let after = r.render(&g, &sg).expect("render");
    assert!(
        after
            .rgba8
            .chunks_exact(4)
            .all(|p| p == RenderSettings::DEFAULT_CLEAR)
    );
    assert_eq!(
        (r.stats().resident_primitives, r.stats().resident_materials),
        (0, 0)
    );
    assert_eq!(r.stats().draws, 0);
}

#[test]
fn changed_material_is_re_uploaded_and_shown() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera([0.0; 3]), 0);
    box_element(
        &mut sg,
        10,
        [0.0; 3],
        MaterialDesc {
            emissive: [1.0, 0.0, 0.0],
            ..white()
        },
    );
    let mut r = Renderer::new(&g, W, H).expect("renderer");
    assert_eq!(
        r.render(&g, &sg).expect("render").pixel(W / 2, H / 2),
        [255, 0, 0, 255]
    );
    let blue = MaterialDesc {
        emissive: [0.0, 0.0, 1.0],
        ..white()
    };
    apply(
        &mut sg,
        &[SgMessage::SetSgNode {
            id: NodeId(11),
            desc: Box::new(SgNodeDesc::Material(blue)),
        }],
    );
    assert_eq!(
        r.render(&g, &sg).expect("render").pixel(W / 2, H / 2),
        [0, 0, 255, 255]
    );
    assert_eq!(
        (r.stats().primitives_uploads, r.stats().material_uploads),
        (1, 2)
    );
}

#[test]
fn render_640x480_timing() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera([0.0; 3]), 0);
    node(&mut sg, 2, LIGHT, 0);
    box_element(&mut sg, 10, [0.0; 3], white());
    let t0 = std::time::Instant::now();
    let mut r = Renderer::new(&g, 640, 480).expect("renderer");
    let t1 = std::time::Instant::now();
    r.render(&g, &sg).expect("render");
    let t2 = std::time::Instant::now();
    let n = 5;
    for _ in 0..n {
        r.render(&g, &sg).expect("render");
    }
    let t3 = std::time::Instant::now();
    eprintln!(
        "640x480 on {}: samples {}, renderer {:?}, first frame {:?}, steady {:?}/frame",
        g.adapter_info(),
        r.sample_count(),
        t1 - t0,
        t2 - t1,
        (t3 - t2) / n
    );
}

#[test]
fn resize_changes_the_frame_size() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera([0.0; 3]), 0);
    let mut r = Renderer::new(&g, W, H).expect("renderer");
    r.resize(&g, 33, 17).expect("resize");
    let f = r.render(&g, &sg).expect("render");
    assert_eq!((f.width, f.height, f.rgba8.len()), (33, 17, 33 * 17 * 4));
    assert!(
        f.rgba8
            .chunks_exact(4)
            .all(|p| p == RenderSettings::DEFAULT_CLEAR)
    );
    assert!(matches!(
        r.resize(&g, 0, 5),
        Err(RenderError::InvalidSize { .. })
    ));
}

#[test]
fn texture_orientation_top_left_texel_is_top_left() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera([0.0; 3]), 0);
    box_element(
        &mut sg,
        10,
        [0.0; 3],
        MaterialDesc {
            apply_mode: ApplyMode::Replace,
            ..white()
        },
    );
    let (tl, tr, bl, br) = (
        [255, 0, 0, 255],
        [0, 255, 0, 255],
        [0, 0, 255, 255],
        [255; 4],
    );
    let rgba8 = [tl, tr, bl, br].concat();
    node(
        &mut sg,
        13,
        SgNodeDesc::Texture(TextureDesc {
            width: 2,
            height: 2,
            rgba8,
            sampler: Default::default(),
            role: ermes::TextureRole::Color,
            uv: Default::default(),
        }),
        11,
    );
    let f = render(&g, &sg);
    // The front face spans about ±29 px around the centre at 160x120; quadrant centres at ±14.5.
    let (cx, cy, d) = (W / 2, H / 2, 14);
    for (x, y, want) in [
        (cx - d, cy - d, tl),
        (cx + d, cy - d, tr),
        (cx - d, cy + d, bl),
        (cx + d, cy + d, br),
    ] {
        // Bilinear magnification half a pixel off a texel centre: compare in linear light.
        let c = f.pixel(x, y);
        let off = (0..3).map(|k| (srgb_to_linear(c[k]) - srgb_to_linear(want[k])).abs());
        assert!(
            off.fold(0.0, f32::max) < 0.1,
            "({x},{y}): {c:?} vs {want:?}"
        );
    }
}
