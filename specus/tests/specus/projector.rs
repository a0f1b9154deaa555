//! Projected textures (the seed's test Spatium: "projected textures, projected on solids"): a
//! projector node attached to a group casts its texture onto that group's subtree only, inside its
//! frustum, through the apply-mode equations; checked pixel by pixel against the projection computed
//! on the CPU.

use crate::support;

use ermes::{ApplyMode, CameraDesc, MaterialDesc, ProjectorDesc, SgNodeDesc, TextureDesc};
use specus::SceneGraph;
use specus::render::{linear_to_srgb, srgb_to_linear};
use support::{H, W, element, gpu, matte, node, quad, render_single_sample};

/// A 2x2 texture: red, green / blue, yellow (sRGB bytes), opaque.
const TEXELS: [[u8; 4]; 4] = [
    [220, 40, 40, 255],
    [40, 200, 60, 255],
    [50, 70, 230, 255],
    [240, 220, 30, 255],
];

/// The camera 10 m above the floor looking down (up +Y, so +X is right and +Y up in the image).
fn camera() -> CameraDesc {
    CameraDesc {
        eye: [0.0, 0.0, 10.0],
        target: [0.0; 3],
        up: [0.0, 1.0, 0.0],
        fov_y_deg: 60.0,
        near: 0.1,
        far: 100.0,
    }
}

/// The pixel where the floor point (x, y, 0) appears.
fn pixel(x: f64, y: f64) -> (u32, u32) {
    let s = f64::from(H) / 2.0 / (10.0 * 30f64.to_radians().tan());
    (
        (f64::from(W) / 2.0 + x * s) as u32,
        (f64::from(H) / 2.0 - y * s) as u32,
    )
}

/// What the projector puts at pixel (px, py): the texture sampled bilinearly (clamped to the edge, in
/// linear light) at the projection of the floor point under the pixel's centre, on white.
fn expected(px: u32, py: u32) -> [u8; 3] {
    let s = f64::from(H) / 2.0 / (10.0 * 30f64.to_radians().tan());
    let x = (f64::from(px) + 0.5 - f64::from(W) / 2.0) / s;
    let y = (f64::from(H) / 2.0 - (f64::from(py) + 0.5)) / s;
    let half = 5.0 * 20f64.to_radians().tan();
    let (u, v) = (((x + 2.0) / half) * 0.5 + 0.5, 0.5 - (y / half) * 0.5);
    let (tx, ty) = (u * 2.0 - 0.5, v * 2.0 - 0.5);
    let texel = |c: f64, r: f64, k: usize| {
        let (c, r) = (c.clamp(0.0, 1.0) as usize, r.clamp(0.0, 1.0) as usize);
        f64::from(srgb_to_linear(TEXELS[r * 2 + c][k]))
    };
    let (fx, fy) = (tx - tx.floor(), ty - ty.floor());
    let (x0, y0) = (tx.floor(), ty.floor());
    std::array::from_fn(|k| {
        let top = texel(x0, y0, k) * (1.0 - fx) + texel(x0 + 1.0, y0, k) * fx;
        let bottom = texel(x0, y0 + 1.0, k) * (1.0 - fx) + texel(x0 + 1.0, y0 + 1.0, k) * fx;
        linear_to_srgb((top * (1.0 - fy) + bottom * fy) as f32)
    })
}

#[test]
fn a_projector_casts_its_texture_on_its_subtree_only() {
    let g = gpu();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, SgNodeDesc::Camera(camera()), 0);
    // Two white self-lit floors, under group 100 (projected onto) and group 200 (not).
    let white = MaterialDesc {
        emissive: [1.0; 3],
        ..matte([0.0, 0.0, 0.0, 1.0])
    };
    let group = || SgNodeDesc::Group {
        transform: ermes::Transform::IDENTITY,
    };
    node(&mut sg, 100, group(), 0);
    node(&mut sg, 200, group(), 0);
    element(&mut sg, 110, 100, [-2.0, 0.0, 0.0], white, quad(2.0));
    element(&mut sg, 210, 200, [2.0, 0.0, 0.0], white, quad(2.0));
    // The projector 5 m above (-2, 0), looking down with a 40 degree square frustum.
    let projector = ProjectorDesc {
        view: CameraDesc {
            eye: [-2.0, 0.0, 5.0],
            target: [-2.0, 0.0, 0.0],
            up: [0.0, 1.0, 0.0],
            fov_y_deg: 40.0,
            near: 0.5,
            far: 50.0,
        },
        apply_mode: ApplyMode::Modulate,
    };
    node(&mut sg, 101, SgNodeDesc::Projector(projector), 100);
    let texture = TextureDesc {
        width: 2,
        height: 2,
        rgba8: TEXELS.concat(),
        sampler: Default::default(),
        role: ermes::TextureRole::Color,
        uv: Default::default(),
    };
    node(&mut sg, 102, SgNodeDesc::Texture(texture), 101);
    let f = render_single_sample(&g, &sg);
    // Texel (col, row) lands around the centre of its quarter of the frustum's footprint.
    let h = 0.5 * 5.0 * 20f64.to_radians().tan();
    for (k, (dx, dy)) in [(-h, h), (h, h), (-h, -h), (h, -h)].iter().enumerate() {
        let (px, py) = pixel(-2.0 + dx, *dy);
        let got = f.pixel(px, py);
        let want = expected(px, py);
        for c in 0..3 {
            assert!(
                got[c].abs_diff(want[c]) <= 2,
                "texel {k} at ({px}, {py}): {got:?}, want {want:?}"
            );
            // And it is that texel's colour, near its centre.
            assert!(got[c].abs_diff(TEXELS[k][c]) <= 12, "texel {k}: {got:?}");
        }
    }
    // Every pixel inside the footprint matches the CPU projection.
    let (lo, hi) = (
        pixel(-2.0 - 0.9 * h * 2.0, 0.9 * h * 2.0),
        pixel(-2.0 + 0.9 * h * 2.0, -0.9 * h * 2.0),
    );
    let mut compared = 0;
    for py in lo.1..=hi.1 {
        for px in lo.0..=hi.0 {
            let (got, want) = (f.pixel(px, py), expected(px, py));
            let err = (0..3).map(|c| got[c].abs_diff(want[c])).max().unwrap_or(0);
            assert!(err <= 2, "({px}, {py}): {got:?}, want {want:?}");
            compared += 1;
        }
    }
    assert!(compared > 200, "{compared} pixels");
    // Outside the frustum, and on the other group's floor, the floor stays white.
    for (x, y) in [(-2.0, 1.9), (-3.9, 0.0), (2.0, 0.0), (2.5, 0.5)] {
        let (px, py) = pixel(x, y);
        assert_eq!(f.pixel(px, py), [255, 255, 255, 255], "({x}, {y})");
    }
}

#[test]
fn bad_projectors_are_refused() {
    let mut sg = SceneGraph::new();
    let mut bad = ProjectorDesc::default();
    bad.view.target = bad.view.eye;
    let msgs = [
        ermes::SgMessage::CreateSgNode {
            id: ermes::NodeId(5),
            kind: ermes::SgNodeKind::Projector,
        },
        ermes::SgMessage::SetSgNode {
            id: ermes::NodeId(5),
            desc: Box::new(SgNodeDesc::Projector(bad)),
        },
    ];
    sg.apply(&msgs[0]).expect("create");
    let err = sg.apply(&msgs[1]).expect_err("eye == target").to_string();
    assert!(err.contains("eye and target coincide"), "{err}");
}
