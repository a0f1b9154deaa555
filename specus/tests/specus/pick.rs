//! Picking against the renderer: at every pixel whose colour is unambiguous, the mesh `pick`
//! reports is the mesh the GPU drew there; far from the origin picks stay the same; degenerate
//! triangles and bad pixels are handled.

use ermes::{CameraDesc, MaterialDesc, NodeId, PrimitivesDesc, SgNodeDesc, Transform};
use specus::SceneGraph;
use specus::render::linear_to_srgb;
use specus::scene::PickError;

use super::{H, W, gpu, node, render, unit_box, white};

/// Self-lit colours (emissive only, no lights), so every covered pixel shows its box's colour.
const COLOURS: [[f32; 3]; 4] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 0.0],
];

/// Four boxes at different depths and sizes, partly hiding each other, seen from `offset - 8 Y`.
fn scene(offset: [f64; 3]) -> SceneGraph {
    let mut sg = SceneGraph::new();
    let at = |x: f64, y: f64, z: f64| [offset[0] + x, offset[1] + y, offset[2] + z];
    node(
        &mut sg,
        1,
        SgNodeDesc::Camera(CameraDesc {
            eye: at(0.3, -8.0, 0.7),
            target: at(0.0, 0.0, 0.0),
            up: [0.0, 0.0, 1.0],
            fov_y_deg: 40.0,
            near: 0.5,
            far: 100.0,
        }),
        0,
    );
    let boxes = [
        ([-1.2, 0.0, 0.0], [1.5, 1.5, 1.5]),
        ([0.6, -1.5, 0.2], [1.0, 1.0, 2.0]),
        ([1.5, 2.0, -0.5], [2.5, 1.0, 1.0]),
        ([-0.3, 3.0, 1.2], [4.0, 1.0, 0.6]),
    ];
    for (k, (p, s)) in boxes.iter().enumerate() {
        let id = 10 + 10 * k as u32;
        node(
            &mut sg,
            id,
            SgNodeDesc::Mesh {
                transform: Transform {
                    scale: *s,
                    ..Transform::from_translation(at(p[0], p[1], p[2]))
                },
            },
            0,
        );
        let material = MaterialDesc {
            diffuse: [0.0, 0.0, 0.0, 1.0],
            emissive: COLOURS[k],
            ..white()
        };
        node(&mut sg, id + 1, SgNodeDesc::Material(material), id);
        node(&mut sg, id + 2, SgNodeDesc::Primitives(unit_box()), id);
    }
    sg
}

fn srgb(c: [f32; 3]) -> [u8; 3] {
    c.map(linear_to_srgb)
}

#[test]
fn the_picked_mesh_is_the_mesh_drawn_at_that_pixel() {
    let gpu = gpu();
    let sg = scene([0.0; 3]);
    let frame = render(&gpu, &sg);
    let colours: Vec<[u8; 3]> = COLOURS.iter().map(|c| srgb(*c)).collect();
    let mut checked = 0;
    let mut hits = [0usize; 4];
    for y in 0..H {
        for x in 0..W {
            let p = frame.pixel(x, y);
            let drawn = colours.iter().position(|c| c[..] == p[..3]);
            let picked = sg
                .pick(f64::from(x) + 0.5, f64::from(y) + 0.5, W, H)
                .expect("pick")
                .map(|h| ((h.mesh.0 - 10) / 10) as usize);
            match (drawn, picked) {
                (Some(d), Some(k)) => {
                    assert_eq!(d, k, "pixel ({x}, {y}) drew box {d}, picked box {k}");
                    hits[k] += 1;
                    checked += 1;
                }
                (Some(d), None) => panic!("pixel ({x}, {y}) drew box {d}, picked nothing"),
                // Background, or an edge pixel blended by anti-aliasing: any answer may be right,
                // but a picked pixel must not be pure background.
                (None, Some(k)) => assert!(
                    !is_background(&frame, x, y),
                    "pixel ({x}, {y}) is background, picked box {k}"
                ),
                (None, None) => {}
            }
        }
    }
    assert!(
        checked > (W * H / 8) as usize,
        "only {checked} pixels covered"
    );
    for (k, n) in hits.iter().enumerate() {
        assert!(*n > 20, "box {k} seen at only {n} pixels");
    }
}

/// Whether the pixel and its 8 neighbours all show the clear colour (so it is not an edge).
fn is_background(frame: &specus::FrameImage, x: u32, y: u32) -> bool {
    let bg = frame.pixel(0, 0);
    (x.saturating_sub(1)..=(x + 1).min(W - 1))
        .all(|i| (y.saturating_sub(1)..=(y + 1).min(H - 1)).all(|j| frame.pixel(i, j) == bg))
}

#[test]
fn picks_far_from_the_origin_equal_picks_at_it() {
    let near = scene([0.0; 3]);
    let far = scene([3.0e7, -1.0e7, 6.371e6]);
    let mut compared = 0;
    for y in (0..H).step_by(3) {
        for x in (0..W).step_by(3) {
            let (px, py) = (f64::from(x) + 0.5, f64::from(y) + 0.5);
            let a = near.pick(px, py, W, H).expect("pick");
            let b = far.pick(px, py, W, H).expect("pick");
            assert_eq!(a.map(|h| h.mesh), b.map(|h| h.mesh), "pixel ({x}, {y})");
            if let (Some(a), Some(b)) = (a, b) {
                assert!((a.distance - b.distance).abs() < 1e-6, "{a:?} {b:?}");
                compared += 1;
            }
        }
    }
    assert!(compared > 100);
}

#[test]
fn degenerate_triangles_are_never_picked_and_bad_pixels_are_errors() {
    let mut sg = SceneGraph::new();
    assert_eq!(sg.pick(1.0, 1.0, W, H), Err(PickError::NoCamera));
    node(
        &mut sg,
        1,
        SgNodeDesc::Camera(CameraDesc {
            eye: [0.0, -5.0, 0.0],
            target: [0.0; 3],
            up: [0.0, 0.0, 1.0],
            fov_y_deg: 60.0,
            near: 0.1,
            far: 100.0,
        }),
        0,
    );
    // A mesh whose only triangles are a sliver (collinear points) and a point.
    let flat = PrimitivesDesc {
        positions: vec![[-1.0, 0.0, 0.0], [0.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
        indices: vec![0, 1, 2, 1, 1, 1],
        ..PrimitivesDesc::default()
    };
    node(
        &mut sg,
        10,
        SgNodeDesc::Mesh {
            transform: Transform::IDENTITY,
        },
        0,
    );
    node(&mut sg, 12, SgNodeDesc::Primitives(flat), 10);
    for y in 0..H {
        assert_eq!(
            sg.pick(f64::from(W) / 2.0, f64::from(y) + 0.5, W, H),
            Ok(None)
        );
    }
    for (x, y) in [
        (f64::NAN, 1.0),
        (1.0, f64::INFINITY),
        (-1.0, 1.0),
        (1.0, f64::from(H) + 1.0),
    ] {
        assert!(matches!(
            sg.pick(x, y, W, H),
            Err(PickError::OutsideImage { .. })
        ));
    }
    // A hidden mesh is not picked; a visible one is, at the centre.
    node(
        &mut sg,
        20,
        SgNodeDesc::Mesh {
            transform: Transform::IDENTITY,
        },
        0,
    );
    node(&mut sg, 22, SgNodeDesc::Primitives(unit_box()), 20);
    let centre = |sg: &SceneGraph| {
        sg.pick(f64::from(W) / 2.0, f64::from(H) / 2.0, W, H)
            .expect("pick")
            .map(|h| h.mesh)
    };
    assert_eq!(centre(&sg), Some(NodeId(20)));
    sg.apply(&ermes::SgMessage::SetSgNodeVisible {
        id: NodeId(20),
        visible: false,
    })
    .expect("hide");
    assert_eq!(centre(&sg), None);
}
