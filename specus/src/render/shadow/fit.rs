//! The light's camera of a shadower (seed D3, D8, D9): fitted each frame to what the viewer sees.
//!
//! A directional light gets an orthographic frustum, a spot light a perspective one; both in f64 world
//! space. The fit starts from the **receivers** (the shadowed subtree's drawables that the viewer's
//! frustum keeps) and is limited to the **casters** (the subtree's opaque and masked drawables):
//!
//! - across the light, the rectangle covering the receivers' bounding spheres, clipped to the casters'
//!   (no map area is spent where nothing can cast or nothing is seen; D9's "bounding spheres larger
//!   than the scene waste shadow-map area");
//! - along the light, from the nearest caster to the farthest receiver.
//!
//! Orthographic fits are made stable under camera motion: each half-side of the rectangle (at most 4:1)
//! is rounded up to a power of 2^(1/4) and its centre snapped to whole texels of the light's fixed
//! basis, so a moving
//! viewer moves the map by whole texels and shadow edges do not shimmer. The light's up vector is
//! the world axis least aligned with its direction, so no direction (straight down included) is
//! degenerate. The casters kept are those inside the fitted frustum (the light-side culler).

use ermes::LightDesc;
use glam::{DMat4, DVec3, DVec4};

use crate::scene::{BoundingSphere, ExtractedCamera, Frustum};

/// How the light projects.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum LightProjection {
    /// A rectangle `2 half[0]` by `2 half[1]` metres across (along the light's side and up axes).
    Orthographic { half: [f64; 2] },
    /// A square cone of half-angle `half_angle` radians.
    Perspective { half_angle: f64 },
    /// One face of a point light's cube ([`super::cube`]): a perspective square cone like
    /// `Perspective`, looked up by the shader through the face's axis rather than a matrix.
    CubeFace { half_angle: f64 },
    /// A sun's light-space perspective map ([`super::lispsm`]): `clip` maps positions relative to
    /// the frustum's origin to clip space (`w` metres along the warp's axis); a texel covers
    /// `texel · w` metres across and `texel_y · w²` along the axis; map depth times `w` times
    /// `metres_per_depth` is metres along the light from the reference depth.
    Warped {
        clip: DMat4,
        texel_y: f64,
        metres_per_depth: f64,
    },
}

/// A fitted light frustum in world space (f64).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct LightFrustum {
    pub origin: DVec3,
    /// Unit direction the light travels (towards the scene).
    pub forward: DVec3,
    pub up: DVec3,
    pub projection: LightProjection,
    pub near: f64,
    pub far: f64,
    /// Orthographic: metres per texel; perspective: metres per texel per metre from the light.
    pub texel: f64,
    /// The frustum as a culler of casters.
    pub culler: Frustum,
}

/// The world axis least aligned with `dir` (never parallel to it).
pub(crate) fn stable_up(dir: DVec3) -> DVec3 {
    let a = dir.abs();
    if a.x <= a.y && a.x <= a.z {
        DVec3::X
    } else if a.y <= a.z {
        DVec3::Y
    } else {
        DVec3::Z
    }
}

/// Rounds `x > 0` up to the next power of 2^(1/4).
fn quantize_up(x: f64) -> f64 {
    ((x.log2() * 4.0).ceil() / 4.0).exp2()
}

impl LightFrustum {
    /// The light's frustum for `light` (world space) over the given receivers and casters, with a
    /// `map_size`² depth map; `None` when nothing can be shadowed (no receivers, no casters, no
    /// overlap, or a light that casts no map: ambient and point lights).
    pub fn fit(
        light: &LightDesc,
        receivers: &[BoundingSphere],
        casters: &[BoundingSphere],
        map_size: u32,
    ) -> Option<LightFrustum> {
        if receivers.is_empty() || casters.is_empty() {
            return None;
        }
        match *light {
            LightDesc::Directional { direction, .. } => {
                let dir = DVec3::from(direction.map(f64::from)).try_normalize()?;
                fit_orthographic(dir, receivers, casters, map_size)
            }
            LightDesc::Spot {
                position,
                direction,
                cutoff_deg,
                ..
            } => {
                let dir = DVec3::from(direction.map(f64::from)).try_normalize()?;
                let cutoff = f64::from(cutoff_deg).to_radians();
                fit_perspective(
                    DVec3::from(position),
                    dir,
                    cutoff,
                    receivers,
                    casters,
                    map_size,
                )
            }
            LightDesc::Ambient { .. } | LightDesc::Point { .. } => None,
        }
    }

    /// Camera-relative position (the eye at the origin) → the light's clip space, depth 0 (near) to
    /// 1 (far); composed in f64.
    pub fn clip_from_relative(&self, eye: DVec3) -> DMat4 {
        if let LightProjection::Warped { clip, .. } = self.projection {
            return clip * DMat4::from_translation(eye - self.origin);
        }
        let f = self.forward;
        let s = f.cross(self.up).normalize();
        let u = s.cross(f);
        // Right-handed: the light looks down its -Z.
        let rotation = DMat4::from_cols(
            DVec4::new(s.x, u.x, -f.x, 0.0),
            DVec4::new(s.y, u.y, -f.y, 0.0),
            DVec4::new(s.z, u.z, -f.z, 0.0),
            DVec4::W,
        );
        let view = rotation * DMat4::from_translation(eye - self.origin);
        let (n, fa) = (self.near, self.far);
        let proj = match self.projection {
            // x, y in [-half, half] to [-1, 1]; view depth -z in [n, f] to [0, 1].
            LightProjection::Orthographic { half } => DMat4::from_cols(
                DVec4::new(1.0 / half[0], 0.0, 0.0, 0.0),
                DVec4::new(0.0, 1.0 / half[1], 0.0, 0.0),
                DVec4::new(0.0, 0.0, -1.0 / (fa - n), 0.0),
                DVec4::new(0.0, 0.0, -n / (fa - n), 1.0),
            ),
            // z_ndc = f (-z - n) / ((f - n) (-z)).
            LightProjection::Perspective { half_angle }
            | LightProjection::CubeFace { half_angle } => {
                let c = 1.0 / half_angle.tan();
                DMat4::from_cols(
                    DVec4::new(c, 0.0, 0.0, 0.0),
                    DVec4::new(0.0, c, 0.0, 0.0),
                    DVec4::new(0.0, 0.0, -fa / (fa - n), -1.0),
                    DVec4::new(0.0, 0.0, -fa * n / (fa - n), 0.0),
                )
            }
            LightProjection::Warped { clip, .. } => clip,
        };
        proj * view
    }
}

/// The orthographic frustum along unit `dir` (basis from `up`) over the rectangle of half-sizes
/// `half` centred at light-space `(cx, cy)`, reaching from depth `d_min` to `d_max` along the light
/// with a small margin; `texel` is the larger side of a texel (the biases' unit). `None` when that
/// range is empty or not finite.
fn orthographic_box(
    dir: DVec3,
    up: DVec3,
    (cx, cy, half): (f64, f64, [f64; 2]),
    texel: f64,
    (d_min, d_max): (f64, f64),
) -> Option<LightFrustum> {
    if !(d_min.is_finite() && d_max.is_finite() && d_min <= d_max && half[0].is_finite()) {
        return None;
    }
    if !half[1].is_finite() {
        return None;
    }
    let s = dir.cross(up).normalize();
    let u = s.cross(dir);
    let margin = 1e-3 * (d_max - d_min) + texel;
    let (start, depth) = (d_min - margin, d_max - d_min + 2.0 * margin);
    let origin = s * cx + u * cy + dir * start;
    Some(LightFrustum {
        origin,
        forward: dir,
        up,
        projection: LightProjection::Orthographic { half },
        near: 0.0,
        far: depth,
        texel,
        culler: Frustum::orthographic(origin, dir, up, (half[0], half[1]), (0.0, depth)),
    })
}

pub(crate) fn fit_orthographic(
    dir: DVec3,
    receivers: &[BoundingSphere],
    casters: &[BoundingSphere],
    map_size: u32,
) -> Option<LightFrustum> {
    let up = stable_up(dir);
    let s = dir.cross(up).normalize();
    let u = s.cross(dir);
    // Bounds across the light of a set of spheres: (min x, max x, min y, max y).
    let across = |set: &[BoundingSphere]| {
        set.iter().fold(
            (
                f64::INFINITY,
                f64::NEG_INFINITY,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ),
            |(x0, x1, y0, y1), b| {
                let (x, y) = (b.center.dot(s), b.center.dot(u));
                (
                    x0.min(x - b.radius),
                    x1.max(x + b.radius),
                    y0.min(y - b.radius),
                    y1.max(y + b.radius),
                )
            },
        )
    };
    let (rx0, rx1, ry0, ry1) = across(receivers);
    let (cx0, cx1, cy0, cy1) = across(casters);
    let (x0, x1, y0, y1) = (rx0.max(cx0), rx1.min(cx1), ry0.max(cy0), ry1.min(cy1));
    if !(x0 <= x1 && y0 <= y1) {
        return None;
    }
    // Each side quantised on its own (a low sun's receivers are long across the light and short
    // along it: the map's texels follow), at most 4:1.
    let long = quantize_up((0.5 * (x1 - x0).max(y1 - y0)).max(1e-6));
    let side = |extent: f64| quantize_up((0.5 * extent).max(1e-6)).max(0.25 * long);
    let half = [side(x1 - x0), side(y1 - y0)];
    let size = f64::from(map_size);
    let texel = [2.0 * half[0] / size, 2.0 * half[1] / size];
    let snap = |v: f64, t: f64| (v / t).round() * t;
    let (cx, cy) = (
        snap(0.5 * (x0 + x1), texel[0]),
        snap(0.5 * (y0 + y1), texel[1]),
    );
    let texel = texel[0].max(texel[1]);
    let d_min = casters
        .iter()
        .map(|b| b.center.dot(dir) - b.radius)
        .fold(f64::INFINITY, f64::min);
    let d_max = receivers
        .iter()
        .chain(casters)
        .map(|b| b.center.dot(dir) + b.radius)
        .fold(f64::NEG_INFINITY, f64::max);
    orthographic_box(dir, up, (cx, cy, half), texel, (d_min, d_max))
}

/// The bounding sphere of the slice `near..far` (along the camera's axis) of camera `cam`'s
/// frustum, for an output of aspect `aspect`: its radius depends only on the slice, not on where the
/// camera looks, so a cascade fitted to it keeps its texel size while the camera turns.
pub(crate) fn slice_sphere(
    cam: &ExtractedCamera,
    aspect: f64,
    near: f64,
    far: f64,
) -> BoundingSphere {
    let ty = (0.5 * f64::from(cam.fov_y_deg).to_radians()).tan();
    let k2 = ty * ty * (1.0 + aspect * aspect);
    let forward = (cam.target - cam.eye).normalize();
    let z0 = (0.5 * (near + far) * (1.0 + k2)).min(far);
    let radius = ((z0 - near).powi(2) + near * near * k2)
        .max((far - z0).powi(2) + far * far * k2)
        .sqrt();
    BoundingSphere {
        center: cam.eye + forward * z0,
        radius,
    }
}

/// The camera-axis distances that cut `near..far` into `count` cascades (the practical split
/// scheme: 0.75 logarithmic, 0.25 uniform); `count + 1` values from `near` to `far`.
pub(crate) fn cascade_splits(near: f64, far: f64, count: u32) -> Vec<f64> {
    let lambda = 0.75;
    (0..=count)
        .map(|i| {
            let t = f64::from(i) / f64::from(count);
            lambda * near * (far / near).powf(t) + (1.0 - lambda) * (near + (far - near) * t)
        })
        .collect()
}

/// The orthographic frustum of one cascade: a square of the slice sphere's diameter across the
/// light, its centre snapped to whole texels of the light's fixed basis, reaching from the nearest
/// caster that can shade the square to the far side of the sphere.
pub(crate) fn fit_cascade(
    dir: DVec3,
    slice: BoundingSphere,
    casters: &[BoundingSphere],
    map_size: u32,
) -> Option<LightFrustum> {
    let dir = dir.try_normalize()?;
    let up = stable_up(dir);
    let s = dir.cross(up).normalize();
    let u = s.cross(dir);
    let half = slice.radius.max(1e-6);
    let texel = 2.0 * half / f64::from(map_size);
    let snap = |v: f64| (v / texel).round() * texel;
    let (cx, cy) = (snap(slice.center.dot(s)), snap(slice.center.dot(u)));
    let half = [half, half];
    let d_min = casters
        .iter()
        .filter(|b| {
            (b.center.dot(s) - cx).abs() <= half[0] + b.radius
                && (b.center.dot(u) - cy).abs() <= half[1] + b.radius
        })
        .map(|b| b.center.dot(dir) - b.radius)
        .fold(f64::INFINITY, f64::min);
    let d_max = slice.center.dot(dir) + slice.radius;
    orthographic_box(dir, up, (cx, cy, half), texel, (d_min, d_max))
}

pub(crate) fn fit_perspective(
    position: DVec3,
    dir: DVec3,
    cutoff: f64,
    receivers: &[BoundingSphere],
    casters: &[BoundingSphere],
    map_size: u32,
) -> Option<LightFrustum> {
    let up = stable_up(dir);
    // The widest angle from the axis at which a receiver is seen, within the cone.
    let mut angle: f64 = 0.0;
    let mut far: f64 = 0.0;
    for b in receivers.iter().chain(casters) {
        let v = b.center - position;
        let d = v.length();
        far = far.max(v.dot(dir) + b.radius);
        if d <= b.radius {
            angle = cutoff;
            continue;
        }
        let spread = (b.radius / d).asin();
        let axis = (v.dot(dir) / d).clamp(-1.0, 1.0).acos();
        angle = angle.max((axis + spread).min(cutoff));
    }
    let half_angle = angle.clamp(0.5f64.to_radians(), 80f64.to_radians());
    let near = casters
        .iter()
        .map(|b| (b.center - position).dot(dir) - b.radius)
        .fold(f64::INFINITY, f64::min)
        .max(far * 1e-4)
        .max(1e-3);
    if !(far > near && far.is_finite()) {
        return None;
    }
    let camera = crate::scene::ExtractedCamera {
        node: ermes::NodeId::ROOT,
        eye: position,
        target: position + dir,
        up,
        fov_y_deg: (2.0 * half_angle).to_degrees() as f32,
        near: near as f32,
        far: far as f32,
    };
    Some(LightFrustum {
        origin: position,
        forward: dir,
        up,
        projection: LightProjection::Perspective { half_angle },
        near,
        far,
        texel: 2.0 * half_angle.tan() / f64::from(map_size),
        culler: Frustum::new(&camera, 1.0),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere(x: f64, y: f64, z: f64, r: f64) -> BoundingSphere {
        BoundingSphere {
            center: DVec3::new(x, y, z),
            radius: r,
        }
    }

    fn sun(d: [f32; 3]) -> LightDesc {
        LightDesc::Directional {
            direction: d,
            color: [1.0; 3],
        }
    }

    #[test]
    fn straight_down_is_not_degenerate_and_every_receiver_projects_inside() {
        let scene = [sphere(0.0, 0.0, 0.0, 1.0), sphere(5.0, -3.0, 1.0, 0.5)];
        for d in [
            [0.0, 0.0, -1.0],
            [0.0, 0.0, 1.0],
            [1.0, 0.0, 0.0],
            [0.3, -0.2, -0.9],
        ] {
            let f = LightFrustum::fit(&sun(d), &scene, &scene, 1024).expect("fits");
            let m = f.clip_from_relative(DVec3::ZERO);
            for b in &scene {
                let p = m.project_point3(b.center);
                assert!(p.is_finite(), "{d:?}: {p:?}");
                assert!(p.x.abs() <= 1.0 && p.y.abs() <= 1.0, "{d:?}: {p:?}");
                assert!((0.0..=1.0).contains(&p.z), "{d:?}: {p:?}");
            }
        }
    }

    #[test]
    fn the_fit_is_the_same_from_any_eye_and_stable_under_small_moves() {
        let scene = [sphere(0.0, 0.0, 0.0, 10.0)];
        let a = LightFrustum::fit(&sun([0.2, 0.1, -1.0]), &scene, &scene, 2048).expect("fits");
        // A receiver set that grows a little keeps the same quantised size and texel grid.
        let b = LightFrustum::fit(
            &sun([0.2, 0.1, -1.0]),
            &[sphere(0.01, 0.0, 0.0, 10.0)],
            &scene,
            2048,
        )
        .expect("fits");
        assert_eq!(a.projection, b.projection);
        let shift = (a.origin - b.origin) / a.texel;
        let s = a.forward.cross(a.up).normalize();
        assert!((shift.dot(s) - shift.dot(s).round()).abs() < 1e-6);
    }

    #[test]
    fn receivers_limit_the_map_to_what_is_seen() {
        let ground = sphere(0.0, 0.0, 0.0, 1000.0);
        let seen = sphere(10.0, 10.0, 0.0, 5.0);
        let f = LightFrustum::fit(&sun([0.0, 0.0, -1.0]), &[seen], &[ground], 1024).expect("fits");
        let LightProjection::Orthographic { half } = f.projection else {
            panic!("a sun is orthographic");
        };
        assert!(
            half.iter().all(|h| (5.0..=7.0).contains(h)),
            "half {half:?}"
        );
    }

    #[test]
    fn a_long_receiver_set_gets_finer_texels_along_its_short_side() {
        // A row of receivers 400 m long and 20 m wide under a sun from straight above.
        let row: Vec<BoundingSphere> = (0..40)
            .map(|i| sphere(-200.0 + 10.0 * f64::from(i), 0.0, 0.0, 5.0))
            .collect();
        let f = LightFrustum::fit(&sun([0.0, 0.0, -1.0]), &row, &row, 1024).expect("fits");
        let LightProjection::Orthographic { half } = f.projection else {
            panic!("a sun is orthographic");
        };
        let (long, short) = (half[0].max(half[1]), half[0].min(half[1]));
        assert!((205.0..=205.0 * 1.19).contains(&long), "{half:?}");
        // The short side is at most 4:1 below the long one, never below what it must cover.
        assert!(
            short >= 10.0 && (short - 0.25 * long).abs() < 1e-9,
            "{half:?}"
        );
        // Every receiver still projects inside.
        let m = f.clip_from_relative(DVec3::ZERO);
        for b in &row {
            let p = m.project_point3(b.center);
            assert!(p.x.abs() <= 1.0 && p.y.abs() <= 1.0, "{p}");
        }
    }

    #[test]
    fn nothing_to_shadow_gives_no_frustum() {
        let s = [sphere(0.0, 0.0, 0.0, 1.0)];
        assert!(LightFrustum::fit(&sun([0.0, 0.0, -1.0]), &[], &s, 512).is_none());
        assert!(LightFrustum::fit(&sun([0.0, 0.0, -1.0]), &s, &[], 512).is_none());
        let far = [sphere(100.0, 0.0, 0.0, 1.0)];
        assert!(LightFrustum::fit(&sun([0.0, 0.0, -1.0]), &s, &far, 512).is_none());
        let ambient = LightDesc::Ambient { color: [1.0; 3] };
        assert!(LightFrustum::fit(&ambient, &s, &s, 512).is_none());
    }

    #[test]
    fn slice_spheres_enclose_their_slice_and_cascades_tile_the_range() {
        let cam = crate::scene::ExtractedCamera {
            node: ermes::NodeId(1),
            eye: DVec3::new(5.0, -3.0, 2.0),
            target: DVec3::new(6.0, 1.0, 1.0),
            up: DVec3::Z,
            fov_y_deg: 50.0,
            near: 0.5,
            far: 800.0,
        };
        let splits = cascade_splits(0.5, 400.0, 4);
        assert_eq!(splits.len(), 5);
        assert!((splits[0] - 0.5).abs() < 1e-12 && (splits[4] - 400.0).abs() < 1e-9);
        assert!(splits.windows(2).all(|w| w[0] < w[1]));
        let f = (cam.target - cam.eye).normalize();
        let side = f.cross(cam.up).normalize();
        let up = side.cross(f);
        let ty = (25f64).to_radians().tan();
        for w in splits.windows(2) {
            let b = slice_sphere(&cam, 16.0 / 9.0, w[0], w[1]);
            for z in [w[0], w[1]] {
                for (sx, sy) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                    let corner =
                        cam.eye + f * z + side * (sx * z * ty * 16.0 / 9.0) + up * (sy * z * ty);
                    assert!(corner.distance(b.center) <= b.radius * (1.0 + 1e-12));
                }
            }
            // Turning the camera does not change the radius.
            let turned = crate::scene::ExtractedCamera {
                target: cam.eye - (cam.target - cam.eye),
                ..cam
            };
            let r = slice_sphere(&turned, 16.0 / 9.0, w[0], w[1]).radius;
            assert!((r - b.radius).abs() < 1e-9 * b.radius);
        }
    }

    #[test]
    fn a_spot_fits_a_cone_over_the_scene() {
        let spot = LightDesc::Spot {
            position: [0.0, 0.0, 10.0],
            direction: [0.0, 0.0, -1.0],
            color: [1.0; 3],
            cutoff_deg: 60.0,
            exponent: 0.0,
            attenuation: [1.0, 0.0, 0.0],
        };
        let scene = [sphere(2.0, 0.0, 0.0, 1.0), sphere(0.0, 0.0, 3.0, 0.5)];
        let f = LightFrustum::fit(&spot, &scene, &scene, 512).expect("fits");
        let m = f.clip_from_relative(DVec3::new(1e6, 0.0, 0.0));
        for b in &scene {
            let p = m.project_point3(b.center - DVec3::new(1e6, 0.0, 0.0));
            assert!(p.x.abs() <= 1.0 && p.y.abs() <= 1.0 && (0.0..=1.0).contains(&p.z));
        }
    }
}
