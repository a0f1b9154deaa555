//! Fog as render state of a group's subtree: linear, exp and exp2 against the formulas evaluated on
//! the CPU at each pixel's surface point (eye distance), the nearest enclosing fog winning.

use crate::support;

use ermes::{CameraDesc, FogDesc, FogMode, MaterialDesc, SgNodeDesc, Transform};
use glam::DVec3;
use specus::SceneGraph;
use support::{
    H, W, element, encode, gpu, matte, node, pixel_on_plane, quad, render_single_sample,
};

const SURFACE: [f32; 3] = [0.9, 0.3, 0.1];
const FOG: [f32; 3] = [0.2, 0.4, 0.8];

fn camera() -> CameraDesc {
    CameraDesc {
        eye: [0.0, -6.0, 8.0],
        target: [0.0, 4.0, 0.0],
        up: [0.0, 0.0, 1.0],
        fov_y_deg: 60.0,
        near: 0.1,
        far: 1000.0,
    }
}

/// Unlit: the colour is exactly the emission, so only fog changes it.
fn glow() -> MaterialDesc {
    MaterialDesc {
        emissive: SURFACE,
        ..matte([0.0, 0.0, 0.0, 1.0])
    }
}

/// The fog factor of the seed's fixed-function fog at eye distance `z`.
fn factor(mode: FogMode, z: f64) -> f64 {
    let f = match mode {
        FogMode::Linear { start, end } => (f64::from(end) - z) / f64::from(end - start),
        FogMode::Exp { density } => (-f64::from(density) * z).exp(),
        FogMode::Exp2 { density } => (-(f64::from(density) * z).powi(2)).exp(),
    };
    f.clamp(0.0, 1.0)
}

fn fogged(fog: Option<FogDesc>, z: f64) -> [u8; 3] {
    std::array::from_fn(|i| match fog {
        Some(fog) => {
            let f = factor(fog.mode, z);
            encode(f * f64::from(SURFACE[i]) + (1.0 - f) * f64::from(fog.color[i]))
        }
        None => encode(f64::from(SURFACE[i])),
    })
}

fn group(sg: &mut SceneGraph, id: u32, parent: u32, fog: Option<FogDesc>) {
    node(
        sg,
        id,
        SgNodeDesc::Group {
            transform: Transform::IDENTITY,
        },
        parent,
    );
    if let Some(f) = fog {
        node(sg, id + 1, SgNodeDesc::Fog(f), id);
    }
}

/// Checks every pixel whose surface point `which` assigns to a region against that region's fog;
/// returns the number of pixels checked per region.
fn check(
    sg: &SceneGraph,
    name: &str,
    which: impl Fn(DVec3) -> Option<(usize, Option<FogDesc>)>,
) -> Vec<usize> {
    let g = gpu();
    let f = render_single_sample(&g, sg);
    let cam = camera();
    let eye = DVec3::from(cam.eye);
    let mut counts = vec![0; 4];
    for y in 0..H {
        for x in 0..W {
            let Some(p) = pixel_on_plane(&cam, x, y, 0.0) else {
                continue;
            };
            let Some((region, fog)) = which(p) else {
                continue;
            };
            let want = fogged(fog, (p - eye).length());
            let got = f.pixel(x, y);
            let err = (0..3).map(|i| got[i].abs_diff(want[i])).max().unwrap_or(0);
            assert!(
                err <= 2,
                "pixel ({x}, {y}) region {region}: {got:?} vs {want:?}"
            );
            counts[region] += 1;
        }
    }
    support::check_reference(&f, name);
    counts
}

#[test]
fn linear_exp_and_exp2_fog_match_the_formulas() {
    for (name, mode) in ["fog-linear", "fog-exp", "fog-exp2"].into_iter().zip([
        FogMode::Linear {
            start: 8.0,
            end: 30.0,
        },
        FogMode::Exp { density: 0.08 },
        FogMode::Exp2 { density: 0.06 },
    ]) {
        let fog = FogDesc { mode, color: FOG };
        let mut sg = SceneGraph::new();
        node(&mut sg, 1, SgNodeDesc::Camera(camera()), 0);
        group(&mut sg, 50, 0, Some(fog));
        element(&mut sg, 10, 50, [0.0; 3], glow(), quad(300.0));
        let counts = check(&sg, name, |_| Some((0, Some(fog))));
        assert!(counts[0] > (W * H / 2) as usize, "{mode:?}: {counts:?}");
    }
}

#[test]
fn fog_applies_to_its_subtree_and_the_nearest_fog_wins() {
    let outer = FogDesc {
        mode: FogMode::Exp { density: 0.1 },
        color: FOG,
    };
    let inner = FogDesc {
        mode: FogMode::Linear {
            start: 5.0,
            end: 15.0,
        },
        color: [1.0, 1.0, 1.0],
    };
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, SgNodeDesc::Camera(camera()), 0);
    group(&mut sg, 50, 0, Some(outer));
    group(&mut sg, 60, 50, Some(inner));
    element(&mut sg, 10, 50, [-2.5, 0.0, 0.0], glow(), quad(2.4));
    element(&mut sg, 20, 60, [2.5, 0.0, 0.0], glow(), quad(2.4));
    element(&mut sg, 30, 0, [0.0, 6.0, 0.0], glow(), quad(2.4));
    let inside = |p: DVec3, cx: f64, cy: f64| (p.x - cx).abs() < 2.35 && (p.y - cy).abs() < 2.35;
    let counts = check(&sg, "fog-subtrees", |p| {
        if inside(p, -2.5, 0.0) {
            Some((0, Some(outer)))
        } else if inside(p, 2.5, 0.0) {
            Some((1, Some(inner)))
        } else if inside(p, 0.0, 6.0) {
            Some((2, None))
        } else {
            None
        }
    });
    assert!(counts[..3].iter().all(|&c| c > 200), "{counts:?}");
}
