//! The hard case of seed C5: a 1 cm brick on an orbiting planet in a galaxy-sized world, seen by a
//! pinhole camera 1 m away. Path-relative transforms (composed through the planet, cast to f32 at the
//! end) keep the projected corners within 0.1 px of the f64 ground truth over a day of orbit; the same
//! projection from absolute world coordinates in f32 (what a renderer with f32 world positions does) is
//! degenerate. Draws `precision-path-relative.png` and `precision-naive-f32.png` (into `docs/` with
//! `ULTRAPORT_UPDATE_REFERENCES=1`, else under the target folder).

use std::f64::consts::PI;

use glam::{DAffine3, DQuat, DVec3, Mat3, Vec3};
use nucleus::cellula::{
    CellulaId, CellulaSpec, CellulaTree, Motion, Spin, UltranautPath, view_transform,
};

const W: f64 = 1920.0;
const H: f64 = 1080.0;
const HALF: f64 = 0.005;
const YEAR: f64 = 365.25 * 86400.0;

struct World {
    tree: CellulaTree,
    planet: CellulaId,
    site: CellulaId,
    brick: CellulaId,
    path: UltranautPath,
    /// Brick corners in eye space (f64, from the specs alone: both are fixed in the planet's frame).
    truth: [DVec3; 8],
}

fn corners() -> [DVec3; 8] {
    let mut c = [DVec3::ZERO; 8];
    for (i, p) in c.iter_mut().enumerate() {
        *p = DVec3::new(
            if i & 1 == 0 { -HALF } else { HALF },
            if i & 2 == 0 { -HALF } else { HALF },
            if i & 4 == 0 { -HALF } else { HALF },
        );
    }
    c
}

fn world() -> World {
    let mut tree =
        CellulaTree::new(CellulaSpec::fixed("galaxy", DVec3::ZERO, 1e21)).expect("galaxy");
    // The star system orbits the galactic centre (2.6e20 m, 230 million years).
    let system = tree
        .add_child(
            tree.root(),
            CellulaSpec {
                motion: Motion::Circular {
                    radius: 2.6e20,
                    period: 230e6 * YEAR,
                    phase: 1.1,
                    axis: DVec3::new(0.1, 0.2, 1.0),
                },
                ..CellulaSpec::fixed("star system", DVec3::ZERO, 1e13)
            },
        )
        .expect("system");
    let planet = tree
        .add_child(
            system,
            CellulaSpec {
                motion: Motion::Circular {
                    radius: 1.496e11,
                    period: YEAR,
                    phase: 0.3,
                    axis: DVec3::new(0.0, 0.397_777, 0.917_482),
                },
                orientation: DQuat::from_rotation_x(0.409),
                spin: Some(Spin {
                    axis: DVec3::Z,
                    period: 86_164.1,
                }),
                ..CellulaSpec::fixed("planet", DVec3::ZERO, 6.371e6)
            },
        )
        .expect("planet");
    // The ultranaut's site on the surface: +Z of the site is "up".
    let up = DVec3::new(0.3, -0.5, 0.8).normalize();
    let site_rot = DQuat::from_rotation_arc(DVec3::Z, up) * DQuat::from_rotation_z(0.7);
    let site_pos = up * 6.371e6;
    let site = tree
        .add_child(
            planet,
            CellulaSpec {
                orientation: site_rot,
                ..CellulaSpec::fixed("site", site_pos, 10.0)
            },
        )
        .expect("site");
    // The eye 1.7 m above the site, looking along the site's +Y (horizontal); the brick 1 m ahead.
    let offset = DVec3::new(0.2, 0.1, 1.7);
    let eye_rot = eye_rot();
    let eye_in_site = DAffine3::from_rotation_translation(eye_rot, offset);
    let ahead = DVec3::new(0.002, -0.001, -1.0); // in eye space
    let brick_in_site = eye_in_site.transform_point3(ahead);
    let brick_rot = site_rot * eye_rot * DQuat::from_euler(glam::EulerRot::XYZ, 0.5, 0.6, 0.2);
    let brick_local =
        DAffine3::from_rotation_translation(brick_rot, site_pos + site_rot * brick_in_site);
    let brick = tree
        .add_child(
            planet,
            CellulaSpec {
                orientation: brick_rot,
                ..CellulaSpec::fixed("brick", brick_local.translation, HALF * 3f64.sqrt())
            },
        )
        .expect("brick");
    tree.update_radii(0.0).expect("radii");
    let path = UltranautPath::to_leaf(&tree, site, offset).expect("path");
    // Ground truth straight from the specs: eye ← site ← planet → brick, all in f64.
    let site_local = DAffine3::from_rotation_translation(site_rot, site_pos);
    let eye_from_planet = (site_local * eye_in_site).inverse();
    let mut truth = corners();
    for c in &mut truth {
        *c = (eye_from_planet * brick_local).transform_point3(*c);
    }
    World {
        tree,
        planet,
        site,
        brick,
        path,
        truth,
    }
}

/// The eye's rotation in the site frame (shared with `world`).
fn eye_rot() -> DQuat {
    DQuat::from_rotation_x(PI / 2.0)
}

fn project(p: DVec3) -> Option<[f64; 2]> {
    let f = (H / 2.0) / (PI / 6.0).tan();
    if !(p.is_finite() && p.z < -1e-6) {
        return None;
    }
    let x = W / 2.0 + f * p.x / -p.z;
    let y = H / 2.0 - f * p.y / -p.z;
    (x.is_finite() && y.is_finite()).then_some([x, y])
}

fn project_f32(p: Vec3) -> Option<[f64; 2]> {
    // The GPU's arithmetic: f32 throughout.
    let f = ((H / 2.0) / (PI / 6.0).tan()) as f32;
    if !(p.is_finite() && p.z < -1e-6) {
        return None;
    }
    let x = (W as f32) / 2.0 + f * p.x / -p.z;
    let y = (H as f32) / 2.0 - f * p.y / -p.z;
    (x.is_finite() && y.is_finite()).then_some([f64::from(x), f64::from(y)])
}

fn world_from(tree: &CellulaTree, t: f64, id: CellulaId) -> DAffine3 {
    let mut m = DAffine3::IDENTITY;
    let mut at = Some(id);
    while let Some(c) = at {
        let node = tree.node(c);
        m = node.local_transform(t) * m;
        at = node.parent();
    }
    m
}

/// Path-relative: f64 along the tree through the planet, f32 only for the final model-view.
fn path_relative(w: &World, t: f64) -> [Option<[f64; 2]>; 8] {
    let mv = view_transform(&w.tree, t, &w.path, eye_rot(), w.brick).expect("view");
    corners().map(|c| project_f32(mv.transform_point3(c.as_vec3())))
}

/// Naive: world positions in f32 (vertices and camera), the view computed on the GPU in f32.
fn naive_f32(w: &World, t: f64) -> [Option<[f64; 2]>; 8] {
    let brick_world = world_from(&w.tree, t, w.brick);
    let eye_world = world_from(&w.tree, t, w.site)
        * DAffine3::from_rotation_translation(eye_rot(), w.path.offset());
    let cam = eye_world.translation.as_vec3();
    let m = eye_world.matrix3;
    let rot = Mat3::from_cols(m.x_axis.as_vec3(), m.y_axis.as_vec3(), m.z_axis.as_vec3());
    let view = rot.transpose();
    corners().map(|c| {
        let p = brick_world.transform_point3(c).as_vec3();
        project_f32(view * (p - cam))
    })
}

/// Naive in f64: through absolute root coordinates, in double precision.
fn naive_f64(w: &World, t: f64) -> [Option<[f64; 2]>; 8] {
    let brick_world = world_from(&w.tree, t, w.brick);
    let eye_world = world_from(&w.tree, t, w.site)
        * DAffine3::from_rotation_translation(eye_rot(), w.path.offset());
    let m = eye_world.inverse() * brick_world;
    corners().map(|c| project(m.transform_point3(c)))
}

/// (max error over the corners in px, or None when any corner is degenerate).
fn error(got: &[Option<[f64; 2]>; 8], want: &[[f64; 2]; 8]) -> Option<f64> {
    let mut e: f64 = 0.0;
    for (g, w) in got.iter().zip(want) {
        let g = (*g)?;
        e = e.max(((g[0] - w[0]).powi(2) + (g[1] - w[1]).powi(2)).sqrt());
    }
    Some(e)
}

#[derive(Debug, Default)]
struct Tally {
    max: f64,
    errors: Vec<f64>,
    degenerate: usize,
}

impl Tally {
    fn add(&mut self, e: Option<f64>) {
        match e {
            Some(e) => {
                self.max = self.max.max(e);
                self.errors.push(e);
            }
            None => self.degenerate += 1,
        }
    }
    fn median(&mut self) -> f64 {
        self.errors.sort_by(f64::total_cmp);
        self.errors
            .get(self.errors.len() / 2)
            .copied()
            .unwrap_or(f64::NAN)
    }
}

#[test]
fn brick_on_orbiting_planet_is_steady_with_path_relative_transforms() {
    let w = world();
    let want = w
        .truth
        .map(|c| project(c).expect("brick in front of the camera"));
    // The brick is ~9 px across, near the image centre.
    let width = want.iter().map(|p| p[0]).fold(f64::MIN, f64::max)
        - want.iter().map(|p| p[0]).fold(f64::MAX, f64::min);
    assert!((3.0..30.0).contains(&width), "brick is {width} px wide");
    let (mut rel, mut n32, mut n64) = (Tally::default(), Tally::default(), Tally::default());
    let steps = 1441;
    for i in 0..steps {
        let t = 86_400.0 * f64::from(i) / f64::from(steps - 1);
        rel.add(error(&path_relative(&w, t), &want));
        n32.add(error(&naive_f32(&w, t), &want));
        n64.add(error(&naive_f64(&w, t), &want));
    }
    let (rel_median, n32_median, n64_median) = (rel.median(), n32.median(), n64.median());
    println!(
        "path-relative f32: max {:.6} px, median {:.6} px, degenerate {}/{steps}",
        rel.max, rel_median, rel.degenerate
    );
    println!(
        "naive world f32:   max {:.3e} px, median {:.3e} px, degenerate {}/{steps}",
        n32.max, n32_median, n32.degenerate
    );
    println!(
        "naive world f64:   max {:.3e} px, median {:.3e} px, degenerate {}/{steps}",
        n64.max, n64_median, n64.degenerate
    );
    assert_eq!(rel.degenerate, 0);
    assert!(rel.max < 0.1, "path-relative error {} px", rel.max);
    // Naive f32 world coordinates: every step degenerate or many pixels off.
    assert!(
        n32.degenerate == steps as usize || n32.errors.iter().all(|&e| e > 10.0),
        "naive f32 unexpectedly good: {n32:?}"
    );
    assert!(n32.degenerate + n32.errors.iter().filter(|&&e| e > 10.0).count() == steps as usize);
    // Even f64 through the root is not enough at galactic scale.
    assert!(n64.degenerate > 0 || n64.max > 1.0, "{n64:?}");

    // The same through the tree from the planet's frame: the planet is the common ancestor.
    let lca = nucleus::cellula::common_ancestor(&w.tree, w.site, w.brick).expect("lca");
    assert_eq!(lca, w.planet);

    // The pictures in docs/ are rewritten only on request (tests do not touch tracked files);
    // otherwise they go to the target folder.
    let t = 43_200.0;
    let docs = if std::env::var_os("ULTRAPORT_UPDATE_REFERENCES").is_some() {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs")
    } else {
        let d = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("precision");
        std::fs::create_dir_all(&d).expect("creating the picture folder");
        d
    };
    draw(
        &docs.join("precision-path-relative.png"),
        &path_relative(&w, t),
        &want,
        [80, 230, 120],
    );
    draw(
        &docs.join("precision-naive-f32.png"),
        &naive_f32(&w, t),
        &want,
        [240, 70, 60],
    );
}

const EDGES: [(usize, usize); 12] = [
    (0, 1),
    (2, 3),
    (4, 5),
    (6, 7),
    (0, 2),
    (1, 3),
    (4, 6),
    (5, 7),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

/// A 480x270 crop (4x zoom) of the 1920x1080 image around the true brick: the truth in grey, the
/// computed corners and edges in `colour`; a degenerate projection is shown as a crossed-out frame.
fn draw(
    path: &std::path::Path,
    got: &[Option<[f64; 2]>; 8],
    want: &[[f64; 2]; 8],
    colour: [u8; 3],
) {
    const IW: u32 = 480;
    const IH: u32 = 270;
    const ZOOM: f64 = 4.0;
    let cx = want.iter().map(|p| p[0]).sum::<f64>() / 8.0;
    let cy = want.iter().map(|p| p[1]).sum::<f64>() / 8.0;
    let map = |p: [f64; 2]| {
        [
            (p[0] - cx) * ZOOM + f64::from(IW) / 2.0,
            (p[1] - cy) * ZOOM + f64::from(IH) / 2.0,
        ]
    };
    let mut img = image::RgbImage::from_pixel(IW, IH, image::Rgb([16, 18, 24]));
    let mut line = |a: [f64; 2], b: [f64; 2], c: [u8; 3]| {
        let n = ((b[0] - a[0]).abs().max((b[1] - a[1]).abs()).ceil() as usize).clamp(1, 4000);
        for s in 0..=n {
            let f = s as f64 / n as f64;
            let x = a[0] + (b[0] - a[0]) * f;
            let y = a[1] + (b[1] - a[1]) * f;
            if x >= 0.0 && y >= 0.0 && x < f64::from(IW) && y < f64::from(IH) {
                img.put_pixel(x as u32, y as u32, image::Rgb(c));
            }
        }
    };
    for &(i, j) in &EDGES {
        line(map(want[i]), map(want[j]), [90, 90, 100]);
    }
    let all = got.iter().all(Option::is_some);
    for &(i, j) in &EDGES {
        if let (Some(a), Some(b)) = (got[i], got[j]) {
            line(map(a), map(b), colour);
        }
    }
    if !all
        || got
            .iter()
            .flatten()
            .all(|p| (p[0] - cx).abs() > 60.0 || (p[1] - cy).abs() > 34.0)
    {
        let (w, h) = (f64::from(IW) - 1.0, f64::from(IH) - 1.0);
        line([0.0, 0.0], [w, h], colour);
        line([w, 0.0], [0.0, h], colour);
        line([0.0, 0.0], [w, 0.0], colour);
        line([0.0, h], [w, h], colour);
        line([0.0, 0.0], [0.0, h], colour);
        line([w, 0.0], [w, h], colour);
    }
    img.save(path).expect("write PNG");
}
