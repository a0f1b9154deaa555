//! The scenes of `ultraport bench shadows`, built procedurally as world-space triangles (the same
//! triangles feed the renderer and the ray caster that gives the truth): a city block under a low
//! sun, a Cornell box lit by a spot light under its ceiling, the seed's grazing plane (light 85° from
//! its normal), thin poles, and a 2 km terrain. Each has a short camera path for the flicker measure.

use ermes::{CameraDesc, LightDesc};
use specus::raycast::Vec3;

/// One benchmark scene.
#[derive(Debug, Clone)]
pub struct ShadowScene {
    pub name: &'static str,
    /// World-space triangles; normals are flat (from the winding, two-sided).
    pub triangles: Vec<[Vec3; 3]>,
    pub light: LightDesc,
    /// The camera at each frame of the path.
    pub path: Vec<CameraDesc>,
}

fn quad(out: &mut Vec<[Vec3; 3]>, o: Vec3, u: Vec3, v: Vec3) {
    let (a, b, c, d) = (o, o + u, o + u + v, o + v);
    out.push([a, b, c]);
    out.push([a, c, d]);
}

/// An axis-aligned box from `lo` to `hi` (all six faces).
fn cuboid(out: &mut Vec<[Vec3; 3]>, lo: Vec3, hi: Vec3) {
    let e = hi - lo;
    let (x, y, z) = (Vec3::X * e.x, Vec3::Y * e.y, Vec3::Z * e.z);
    quad(out, lo, y, x);
    quad(out, lo + z, x, y);
    quad(out, lo, x, z);
    quad(out, lo + y, z, x);
    quad(out, lo, z, y);
    quad(out, lo + x, y, z);
}

/// A ground grid of `n` x `n` quads over `[-half, half]²` at height `h(x, y)`.
fn grid(out: &mut Vec<[Vec3; 3]>, half: f32, n: u32, h: impl Fn(f32, f32) -> f32) {
    let step = 2.0 * half / n as f32;
    let p = |i: u32, j: u32| {
        let (x, y) = (-half + i as f32 * step, -half + j as f32 * step);
        Vec3::new(x, y, h(x, y))
    };
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
            out.push([a, b, c]);
            out.push([a, c, d]);
        }
    }
}

/// A sun at `elevation` degrees above the horizon from azimuth `azimuth` degrees: the direction
/// its light travels.
fn sun(elevation: f32, azimuth: f32) -> LightDesc {
    let (e, a) = (elevation.to_radians(), azimuth.to_radians());
    LightDesc::Directional {
        direction: [-e.cos() * a.cos(), -e.cos() * a.sin(), -e.sin()],
        color: [1.0; 3],
    }
}

/// `frames` cameras from `eye`, stepping by `step` each frame, all looking along the same direction.
fn path(
    eye: [f64; 3],
    target: [f64; 3],
    step: [f64; 3],
    frames: usize,
    fov: f32,
) -> Vec<CameraDesc> {
    (0..frames)
        .map(|k| {
            let s = k as f64;
            let shift = |i: usize| step[i] * s;
            CameraDesc {
                eye: [eye[0] + shift(0), eye[1] + shift(1), eye[2] + shift(2)],
                target: [
                    target[0] + shift(0),
                    target[1] + shift(1),
                    target[2] + shift(2),
                ],
                up: [0.0, 0.0, 1.0],
                fov_y_deg: fov,
                near: 0.5,
                far: 5000.0,
            }
        })
        .collect()
}

/// A small deterministic generator (xorshift).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f32 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 40) as f32 / (1u64 << 24) as f32
    }
}

fn city_block(frames: usize) -> ShadowScene {
    let mut t = Vec::new();
    grid(&mut t, 120.0, 8, |_, _| 0.0);
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for j in 0..6 {
        for i in 0..6 {
            let (x, y) = (-75.0 + i as f32 * 30.0, -75.0 + j as f32 * 30.0);
            let (w, d) = (10.0 + 8.0 * rng.next(), 10.0 + 8.0 * rng.next());
            let h = 8.0 + 40.0 * rng.next();
            cuboid(&mut t, Vec3::new(x, y, 0.0), Vec3::new(x + w, y + d, h));
        }
    }
    ShadowScene {
        name: "city_block",
        triangles: t,
        light: sun(20.0, 35.0),
        path: path(
            [-130.0, -150.0, 90.0],
            [0.0, 0.0, 0.0],
            [0.21, 0.13, 0.0],
            frames,
            50.0,
        ),
    }
}

fn cornell_box(frames: usize) -> ShadowScene {
    let mut t = Vec::new();
    let s = 5.5;
    // Floor, ceiling, back, left and right walls (open towards the camera at -y).
    quad(&mut t, Vec3::ZERO, Vec3::X * s, Vec3::Y * s);
    quad(&mut t, Vec3::Z * s, Vec3::Y * s, Vec3::X * s);
    quad(&mut t, Vec3::Y * s, Vec3::Z * s, Vec3::X * s);
    quad(&mut t, Vec3::ZERO, Vec3::Z * s, Vec3::Y * s);
    quad(&mut t, Vec3::X * s, Vec3::Y * s, Vec3::Z * s);
    // The two blocks.
    cuboid(&mut t, Vec3::new(1.0, 2.6, 0.0), Vec3::new(2.6, 4.2, 3.3));
    cuboid(&mut t, Vec3::new(3.1, 0.9, 0.0), Vec3::new(4.7, 2.5, 1.65));
    ShadowScene {
        name: "cornell_box",
        triangles: t,
        light: LightDesc::Spot {
            position: [2.75, 2.75, 5.3],
            direction: [0.0, 0.0, -1.0],
            color: [1.0; 3],
            cutoff_deg: 75.0,
            exponent: 0.0,
            attenuation: [1.0, 0.0, 0.0],
        },
        path: path(
            [2.75, -7.5, 2.75],
            [2.75, 2.75, 2.2],
            [0.011, 0.0, 0.007],
            frames,
            45.0,
        ),
    }
}

fn grazing_plane(frames: usize) -> ShadowScene {
    let mut t = Vec::new();
    grid(&mut t, 60.0, 4, |_, _| 0.0);
    ShadowScene {
        name: "grazing_plane",
        triangles: t,
        // 85° from the plane's normal.
        light: sun(5.0, 20.0),
        path: path(
            [0.0, -40.0, 25.0],
            [0.0, 0.0, 0.0],
            [0.05, 0.03, 0.0],
            frames,
            60.0,
        ),
    }
}

fn thin_poles(frames: usize) -> ShadowScene {
    let mut t = Vec::new();
    grid(&mut t, 30.0, 4, |_, _| 0.0);
    for j in 0..5 {
        for i in 0..6 {
            let (x, y) = (-15.0 + i as f32 * 6.0, -12.0 + j as f32 * 6.0);
            cuboid(
                &mut t,
                Vec3::new(x, y, 0.0),
                Vec3::new(x + 0.1, y + 0.1, 8.0),
            );
        }
    }
    ShadowScene {
        name: "thin_poles",
        triangles: t,
        light: sun(40.0, 60.0),
        path: path(
            [0.0, -32.0, 22.0],
            [0.0, 0.0, 0.0],
            [0.03, 0.02, 0.0],
            frames,
            55.0,
        ),
    }
}

fn terrain(frames: usize) -> ShadowScene {
    let mut t = Vec::new();
    let h = |x: f32, y: f32| {
        40.0 * (x * 0.004).sin() * (y * 0.005).cos()
            + 12.0 * (x * 0.021 + 1.0).sin() * (y * 0.017).sin()
            + 3.0 * (x * 0.09).cos() * (y * 0.07 + 2.0).sin()
    };
    grid(&mut t, 1000.0, 256, h);
    ShadowScene {
        name: "terrain",
        triangles: t,
        light: sun(18.0, 200.0),
        path: path(
            [-200.0, -700.0, 160.0],
            [0.0, 0.0, 0.0],
            [0.9, 0.6, 0.0],
            frames,
            55.0,
        ),
    }
}

/// Every scene, with `frames` cameras on its path.
pub fn scenes(frames: usize) -> Vec<ShadowScene> {
    vec![
        city_block(frames),
        cornell_box(frames),
        grazing_plane(frames),
        thin_poles(frames),
        terrain(frames),
    ]
}
