//! Draw organisation on the real (software) GPU: blended objects over opaque ones in far-to-near
//! order against the blend equation (seed G3), frustum culling and instancing counted by the
//! renderer's per-frame stats.

use crate::support;

use ermes::{AlphaMode, CameraDesc, MaterialDesc, SgNodeDesc, Transform};
use specus::{Renderer, SceneGraph};
use support::{H, W, element, encode, gpu, matte, node, quad};

/// Faces the camera on -Y: the quad's +Z normal turned to -Y (90° about X).
fn upright(at: [f64; 3]) -> Transform {
    let h = std::f32::consts::FRAC_1_SQRT_2;
    Transform {
        translation: at,
        rotation: [h, 0.0, 0.0, h],
        scale: [1.0; 3],
    }
}

fn glow(rgb: [f32; 3], alpha: f32, blend: bool) -> MaterialDesc {
    MaterialDesc {
        emissive: rgb,
        alpha: if blend {
            AlphaMode::Blend
        } else {
            AlphaMode::Opaque
        },
        ..matte([0.0, 0.0, 0.0, alpha])
    }
}

/// An upright quad element of half-size `half` at `at`.
fn panel(sg: &mut SceneGraph, id: u32, at: [f64; 3], half: f32, m: MaterialDesc) {
    element(sg, id, 0, [0.0; 3], m, quad(half));
    let set = ermes::SgMessage::SetSgNode {
        id: ermes::NodeId(id),
        desc: Box::new(SgNodeDesc::Mesh {
            transform: upright(at),
        }),
    };
    sg.apply(&set).expect("move");
}

fn camera() -> SgNodeDesc {
    SgNodeDesc::Camera(CameraDesc {
        eye: [0.0, -3.0, 0.0],
        target: [0.0; 3],
        up: [0.0, 0.0, 1.0],
        fov_y_deg: 45.0,
        near: 0.1,
        far: 100.0,
    })
}

#[test]
fn blended_quads_compose_far_to_near_over_the_opaque_one() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera(), 0);
    let (red, blue, green) = ([1.0, 0.0, 0.0], [0.0, 0.5, 1.0], [0.0, 1.0, 0.0]);
    // Attached near to far, so drawing in attach order would be wrong (depth writes are off).
    panel(&mut sg, 30, [0.0, -0.5, 0.0], 0.3, glow(green, 0.5, true));
    panel(&mut sg, 20, [0.0, 0.0, 0.0], 0.6, glow(blue, 0.4, true));
    panel(&mut sg, 10, [0.0, 1.0, 0.0], 1.0, glow(red, 1.0, false));
    // Behind the opaque quad: hidden by the depth test even though it is drawn after it.
    panel(
        &mut sg,
        40,
        [0.0, 2.0, 0.0],
        1.5,
        glow([1.0, 1.0, 1.0], 0.9, true),
    );
    let mut r = Renderer::new(&g, W, H).expect("renderer");
    let f = r.render(&g, &sg).expect("render");
    let over = |src: [f32; 3], a: f32, dst: [f64; 3]| {
        std::array::from_fn::<f64, 3, _>(|i| {
            f64::from(a) * f64::from(src[i]) + f64::from(1.0 - a) * dst[i]
        })
    };
    let red64 = red.map(f64::from);
    let red_blue = over(blue, 0.4, red64);
    let all = over(green, 0.5, red_blue);
    let (cx, cy) = (W / 2, H / 2);
    // Pixel offsets from the centre: within all three quads, red + blue only, red only.
    for (dx, want) in [(10, all), (23, red_blue), (32, red64)] {
        let want = want.map(encode);
        for x in [cx - dx, cx + dx - 1] {
            let c = f.pixel(x, cy);
            let err = (0..3).map(|i| c[i].abs_diff(want[i])).max().unwrap_or(0);
            assert!(err <= 1, "pixel ({x}, {cy}): {c:?} vs {want:?}");
            assert_eq!(c[3], 255, "the frame over an opaque surface is opaque");
        }
    }
    let s = r.stats();
    assert_eq!((s.visible_objects, s.draws, s.triangles), (4, 4, 8));
    support::check_reference(&f, "blend-far-to-near");
}

#[test]
fn culling_and_instancing_show_in_the_frame_stats() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera(), 0);
    node(
        &mut sg,
        2,
        SgNodeDesc::Light(ermes::LightDesc::Ambient { color: [1.0; 3] }),
        0,
    );
    let m = MaterialDesc {
        ambient: [0.5, 0.5, 0.5],
        ..matte([0.5, 0.5, 0.5, 1.0])
    };
    // 100 identical elements: 60 in front of the camera, 40 behind it.
    element(&mut sg, 100, 0, [0.0, 5.0, 0.0], m, quad(0.1));
    let mut id = 200;
    for i in 0..99u32 {
        let y = if i < 59 {
            5.0 + f64::from(i) * 0.5
        } else {
            -5.0 - f64::from(i)
        };
        node(
            &mut sg,
            id,
            SgNodeDesc::Mesh {
                transform: upright([f64::from(i % 7) * 0.1 - 0.3, y, 0.0]),
            },
            0,
        );
        // Each mesh has its own material and primitives nodes (a node has one parent), with the
        // same content: the renderer shares one upload and draws them all instanced.
        node(&mut sg, id + 1, SgNodeDesc::Material(m), id);
        node(&mut sg, id + 2, SgNodeDesc::Primitives(quad(0.1)), id);
        id += 3;
    }
    let mut r = Renderer::new(&g, W, H).expect("renderer");
    let f = r.render(&g, &sg).expect("render");
    let s = r.stats();
    assert_eq!((s.visible_objects, s.culled_objects), (60, 40));
    assert_eq!((s.draws, s.triangles), (1, 120));
    assert_eq!((s.resident_primitives, s.resident_materials), (1, 1));
    assert_eq!((s.primitives_uploads, s.material_uploads), (1, 1));
    assert_ne!(f.pixel(W / 2, H / 2), specus::RenderSettings::DEFAULT_CLEAR);
}

#[test]
fn moving_the_camera_reuses_the_extraction_and_matches_a_fresh_renderer() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera(), 0);
    panel(
        &mut sg,
        10,
        [0.0, 1.0, 0.0],
        1.0,
        glow([1.0, 0.0, 0.0], 1.0, false),
    );
    panel(
        &mut sg,
        20,
        [0.4, 0.0, 0.0],
        0.5,
        glow([0.0, 0.0, 1.0], 0.5, true),
    );
    let mut r = Renderer::new(&g, W, H).expect("renderer");
    let before = r.render(&g, &sg).expect("render");
    let moved = SgNodeDesc::Camera(CameraDesc {
        eye: [1.5, -2.5, 0.5],
        target: [0.0, 0.5, 0.0],
        up: [0.0, 0.0, 1.0],
        fov_y_deg: 45.0,
        near: 0.1,
        far: 100.0,
    });
    let revision = sg.revision();
    sg.apply(&ermes::SgMessage::SetSgNode {
        id: ermes::NodeId(1),
        desc: Box::new(moved),
    })
    .expect("move camera");
    assert_eq!(sg.revision(), revision, "a camera edit is not structural");
    let after = r.render(&g, &sg).expect("render");
    assert_ne!(before, after, "the view changed");
    let fresh = Renderer::new(&g, W, H)
        .expect("renderer")
        .render(&g, &sg)
        .expect("render");
    assert_eq!(after, fresh);
}

/// A renderer that follows moves (group and mesh transforms set anew, groups and meshes hidden and
/// shown, which leave the scene's revision alone) draws what a fresh renderer draws of the same
/// scene, bit for bit: instance matrices, culling spheres and the shadow fit all move; opaque and
/// blended panels, a turned group carrying two of them (hidden, moved, shown), one mesh moved out
/// of view and back, one hidden and shown.
#[test]
fn moved_groups_and_meshes_draw_as_a_fresh_renderer_draws_them() {
    use ermes::{LightDesc, NodeId, SgMessage, ShadowerDesc};
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, camera(), 0);
    let sun = LightDesc::Directional {
        direction: [0.3, 0.6, -0.7],
        color: [0.8; 3],
    };
    node(&mut sg, 2, SgNodeDesc::Light(sun), 0);
    node(
        &mut sg,
        3,
        SgNodeDesc::Shadower(ShadowerDesc::new(NodeId(2))),
        0,
    );
    // Turned about Z by `at[0]` radians, so that a move turns the panels too.
    let group = |at: [f64; 3]| SgNodeDesc::Group {
        transform: Transform {
            rotation: [
                0.0,
                0.0,
                (at[0] as f32 / 2.0).sin(),
                (at[0] as f32 / 2.0).cos(),
            ],
            ..Transform::from_translation(at)
        },
    };
    node(&mut sg, 10, group([0.0; 3]), 0);
    panel(
        &mut sg,
        20,
        [-0.6, 0.5, 0.0],
        0.3,
        matte([0.9, 0.2, 0.1, 1.0]),
    );
    panel(
        &mut sg,
        30,
        [0.6, 0.5, 0.2],
        0.3,
        glow([0.1, 0.3, 0.9], 0.5, true),
    );
    element(
        &mut sg,
        40,
        10,
        [0.0, 1.0, -0.4],
        matte([0.2, 0.8, 0.2, 1.0]),
        quad(0.25),
    );
    element(
        &mut sg,
        50,
        10,
        [0.3, 1.5, 0.3],
        matte([0.8, 0.8, 0.2, 1.0]),
        quad(0.2),
    );
    let mut follower = Renderer::new(&g, W, H).expect("renderer");
    let first = follower.render(&g, &sg).expect("frame 0");
    let revision = sg.revision();
    let set = |id: u32, desc: SgNodeDesc| SgMessage::SetSgNode {
        id: NodeId(id),
        desc: Box::new(desc),
    };
    let mesh = |at: [f64; 3]| SgNodeDesc::Mesh {
        transform: upright(at),
    };
    let show = |id: u32, visible: bool| SgMessage::SetSgNodeVisible {
        id: NodeId(id),
        visible,
    };
    let steps = [
        vec![
            set(10, group([0.2, 0.0, 0.1])),
            set(20, mesh([-0.5, 0.4, 0.1])),
        ],
        vec![set(30, mesh([50.0, 0.5, 0.0])), show(20, false)],
        vec![show(10, false), set(10, group([-0.3, 0.2, -0.1]))],
        vec![
            show(10, true),
            show(20, true),
            set(30, mesh([0.4, 0.3, -0.2])),
        ],
    ];
    let mut last = first.clone();
    for (k, msgs) in steps.iter().enumerate() {
        sg.apply_all(msgs).expect("moves");
        last = follower.render(&g, &sg).expect("moved frame");
        let fresh = Renderer::new(&g, W, H)
            .expect("renderer")
            .render(&g, &sg)
            .expect("fresh frame");
        assert!(
            last.rgba8 == fresh.rgba8,
            "step {k}: the following renderer's frame differs from a fresh one's"
        );
    }
    assert_eq!(sg.revision(), revision, "moves are not structural");
    let changed = first
        .rgba8
        .chunks(4)
        .zip(last.rgba8.chunks(4))
        .filter(|(a, b)| a != b)
        .count();
    assert!(changed > 200, "the moves changed {changed} pixels");
}
