//! Light-space perspective shadow maps (Wimmer, Scherzer, Purgathofer, EGSR 2004) for a sun.
//!
//! A uniform (orthographic) map spends as many texels on the far end of the view as on the near
//! end, where a texel covers many pixels. LiSPSM puts a perspective projection *inside* the light's
//! space: its axis is the view direction projected across the light, so light rays stay parallel
//! to each other (the map is still compared along the light) while texels near the viewer shrink.
//!
//! The fit, in f64 and camera-relative coordinates:
//!
//! 1. the body `B`: the view frustum from the near plane to the farthest visible receiver,
//!    intersected with the visible receivers' bounding box (its exact vertices: corners of either
//!    solid inside the other, and edges of either crossing a face of the other);
//! 2. the light's basis: `d` along the light, `y` the view direction with its `d` part removed, `x`
//!    across both. `sin γ = |view × light|`; below [`MIN_SIN_GAMMA`] (looking along the light) the
//!    warp can gain nothing and the uniform fit is used;
//! 3. the paper's optimal distance of the projection centre from `B` along `y`:
//!    `n = (z_n + √(z_n z_f)) / sin γ` with `z_n = near / sin γ` and `z_f = z_n + D sin γ`, `D` the
//!    extent of `B` along `y`;
//! 4. the perspective along `y` from the centre `P = (0, y_min − n, ·)` maps `B`'s `y` range onto
//!    `[-1, 1]` (`w = y − P_y`); `x / w` and the depth `(d − d_ref) / w` are scaled onto `[-1, 1]`
//!    and `[0, 1]` over `B`'s vertices, `d_ref` just before the nearest caster over `B`.
//!
//! Depth along one light ray is `(d − d_ref) / w` with `w` fixed (it depends on `y` only), so the
//! hardware compare works as for an orthographic map, and `metres = depth · w / s_z`. A texel covers
//! `k_x w` metres across and `k_y w²` along `y`: the shader scales its texel biases by the larger.

use glam::{DMat4, DVec3, DVec4};

use super::fit::{LightFrustum, LightProjection};
use crate::scene::{BoundingSphere, ExtractedCamera, Frustum};

/// Below this `sin γ` (the view within about 1.1° of the light) the uniform map is used.
pub(crate) const MIN_SIN_GAMMA: f64 = 0.02;

/// A convex solid with a box's topology: corner `i` has bit 0, 1, 2 choosing one of two values
/// along three (not necessarily orthogonal) directions; edges join corners one bit apart.
struct Hexahedron {
    corners: [DVec3; 8],
}

impl Hexahedron {
    fn aabb(lo: DVec3, hi: DVec3) -> Hexahedron {
        Hexahedron {
            corners: std::array::from_fn(|i| {
                DVec3::new(
                    if i & 1 != 0 { hi.x } else { lo.x },
                    if i & 2 != 0 { hi.y } else { lo.y },
                    if i & 4 != 0 { hi.z } else { lo.z },
                )
            }),
        }
    }

    /// The slice `near..far` of a camera's view volume (eye at the origin).
    fn frustum_slice(
        forward: DVec3,
        side: DVec3,
        up: DVec3,
        (tx, ty): (f64, f64),
        near: f64,
        far: f64,
    ) -> Hexahedron {
        Hexahedron {
            corners: std::array::from_fn(|i| {
                let z = if i & 4 != 0 { far } else { near };
                let sx = if i & 1 != 0 { 1.0 } else { -1.0 };
                let sy = if i & 2 != 0 { 1.0 } else { -1.0 };
                forward * z + side * (sx * tx * z) + up * (sy * ty * z)
            }),
        }
    }

    fn edges() -> impl Iterator<Item = (usize, usize)> {
        (0..8usize).flat_map(|i| {
            [1usize, 2, 4]
                .into_iter()
                .filter(move |b| i & b == 0)
                .map(move |b| (i, i | b))
        })
    }

    /// The six face planes `(n, d)` with `n · p + d >= 0` inside.
    fn planes(&self) -> [(DVec3, f64); 6] {
        let centre = self.corners.iter().sum::<DVec3>() / 8.0;
        std::array::from_fn(|k| {
            let (bit, set) = ([1usize, 2, 4][k / 2], k % 2 == 1);
            let face: Vec<DVec3> = (0..8)
                .filter(|i| (i & bit != 0) == set)
                .map(|i| self.corners[i])
                .collect();
            // The face's corners in bit order: 0, 1, 2, 3 with 0-1 and 0-2 edges.
            let n = (face[1] - face[0]).cross(face[2] - face[0]);
            let n = n.normalize_or_zero();
            let n = if n.dot(centre - face[0]) < 0.0 { -n } else { n };
            (n, -n.dot(face[0]))
        })
    }
}

/// The vertices of the intersection of two convex hexahedra (empty when they are disjoint).
fn intersection(a: &Hexahedron, b: &Hexahedron) -> Vec<DVec3> {
    let scale = a
        .corners
        .iter()
        .chain(&b.corners)
        .map(|p| p.abs().max_element())
        .fold(1e-30, f64::max);
    let eps = 1e-9 * scale;
    let (pa, pb) = (a.planes(), b.planes());
    let inside =
        |p: DVec3, planes: &[(DVec3, f64); 6]| planes.iter().all(|(n, d)| n.dot(p) + d >= -eps);
    let mut out = Vec::new();
    for (solid, other, planes) in [(a, b, &pb), (b, a, &pa)] {
        let _ = other;
        for &c in &solid.corners {
            if inside(c, planes) {
                out.push(c);
            }
        }
        for (i, j) in Hexahedron::edges() {
            let (p, q) = (solid.corners[i], solid.corners[j]);
            for (n, d) in planes {
                let (dp, dq) = (n.dot(p) + d, n.dot(q) + d);
                if (dp < 0.0) != (dq < 0.0) {
                    let x = p + (q - p) * (dp / (dp - dq));
                    if inside(x, &pa) && inside(x, &pb) {
                        out.push(x);
                    }
                }
            }
        }
    }
    out
}

/// The LiSPSM frustum of sun direction `dir` for camera `cam` (output aspect `aspect`) whose
/// visible receivers reach `far` metres along its axis; `Ok(None)` when nothing is shadowed,
/// `Err(())` when the warp gains nothing (the caller fits a uniform map).
pub(crate) fn fit_lispsm(
    dir: DVec3,
    (cam, aspect, far): (&ExtractedCamera, f64, f64),
    receivers: &[BoundingSphere],
    casters: &[BoundingSphere],
    map_size: u32,
) -> Result<Option<LightFrustum>, ()> {
    let (Some(dir), Some(forward)) = (dir.try_normalize(), (cam.target - cam.eye).try_normalize())
    else {
        return Ok(None);
    };
    let sin_gamma = forward.cross(dir).length();
    // NaN (a degenerate direction) falls back too.
    if sin_gamma.is_nan() || sin_gamma < MIN_SIN_GAMMA {
        return Err(());
    }
    if receivers.is_empty() || casters.is_empty() {
        return Ok(None);
    }
    let eye = cam.eye;
    // 1. The body: the view slice within the receivers' box.
    let side = forward.cross(cam.up).try_normalize().ok_or(())?;
    let up = side.cross(forward);
    let ty = (0.5 * f64::from(cam.fov_y_deg).to_radians()).tan();
    let near = f64::from(cam.near);
    let slice = Hexahedron::frustum_slice(
        forward,
        side,
        up,
        (ty * aspect, ty),
        near,
        far.max(near * 1.001),
    );
    let (lo, hi) = receivers.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(lo, hi), b| {
            let c = b.center - eye;
            (lo.min(c - b.radius), hi.max(c + b.radius))
        },
    );
    let body = intersection(&slice, &Hexahedron::aabb(lo, hi));
    if body.is_empty() {
        return Ok(None);
    }
    // 2. The light's basis.
    let y_axis = (forward - dir * forward.dot(dir)).normalize();
    let x_axis = y_axis.cross(dir);
    let light = |p: DVec3| DVec3::new(p.dot(x_axis), p.dot(y_axis), p.dot(dir));
    let pts: Vec<DVec3> = body.iter().map(|&p| light(p)).collect();
    let (bmin, bmax) = pts.iter().fold(
        (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY)),
        |(a, b), &p| (a.min(p), b.max(p)),
    );
    let extent = bmax.y - bmin.y;
    if !(extent > 0.0 && extent.is_finite()) {
        return Err(());
    }
    // The nearest caster over the body's footprint across the light.
    let d_caster = casters
        .iter()
        .filter_map(|b| {
            let c = light(b.center - eye);
            let over = c.x + b.radius >= bmin.x
                && c.x - b.radius <= bmax.x
                && c.y + b.radius >= bmin.y
                && c.y - b.radius <= bmax.y;
            over.then_some(c.z - b.radius)
        })
        .fold(bmin.z, f64::min);
    let d_ref = d_caster - 1e-3 * (bmax.z - d_caster) - 1e-6 * bmax.abs().max_element();
    // 3. The optimal n.
    let z_n = near / sin_gamma;
    let z_f = z_n + extent * sin_gamma;
    let n = (z_n + (z_n * z_f).sqrt()) / sin_gamma;
    let f = n + extent;
    let p_y = bmin.y - n;
    // 4. The perspective and its fit over the body.
    let (c1, c2) = ((f + n) / (f - n), 2.0 * f * n / (f - n));
    let (mut x0, mut x1, mut zmax) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
    for p in &pts {
        let w = p.y - p_y;
        x0 = x0.min(p.x / w);
        x1 = x1.max(p.x / w);
        zmax = zmax.max((p.z - d_ref) / w);
    }
    if !(x1 > x0 && zmax > 0.0 && (x1 - x0).is_finite() && zmax.is_finite()) {
        return Err(());
    }
    let sx = 2.0 / (x1 - x0);
    let tx = -(x1 + x0) / (x1 - x0);
    let sz = (1.0 - 1e-3) / zmax;
    // Rows over camera-relative world positions (x, y, d through the basis), then the constant.
    let row = |v: DVec3, k: f64| DVec4::new(v.x, v.y, v.z, k);
    let rows = [
        row(x_axis * sx + y_axis * tx, -tx * p_y),
        row(y_axis * c1, -c1 * p_y - c2),
        row(dir * sz, -sz * d_ref),
        row(y_axis, -p_y),
    ];
    let clip = DMat4::from_cols(rows[0], rows[1], rows[2], rows[3]).transpose();
    // The culler: the light-space box over the body, from the reference depth to its far side.
    let centre = x_axis * (0.5 * (bmin.x + bmax.x)) + y_axis * (0.5 * (bmin.y + bmax.y));
    let culler = Frustum::orthographic(
        eye + centre + dir * d_ref,
        dir,
        y_axis,
        (0.5 * (bmax.x - bmin.x), 0.5 * extent),
        (0.0, bmax.z - d_ref),
    );
    let texel = 2.0 / (f64::from(map_size) * sx);
    Ok(Some(LightFrustum {
        origin: eye,
        forward: dir,
        up: y_axis,
        projection: LightProjection::Warped {
            clip,
            texel_y: 2.0 / (f64::from(map_size) * c2),
            metres_per_depth: 1.0 / sz,
        },
        near: 0.0,
        far: bmax.z - d_ref,
        texel,
        culler,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn camera(eye: DVec3, target: DVec3) -> ExtractedCamera {
        ExtractedCamera {
            node: ermes::NodeId(1),
            eye,
            target,
            up: DVec3::Z,
            fov_y_deg: 60.0,
            near: 0.5,
            far: 1000.0,
        }
    }

    #[test]
    fn the_intersection_of_two_boxes_is_their_overlap() {
        let a = Hexahedron::aabb(DVec3::ZERO, DVec3::splat(2.0));
        let b = Hexahedron::aabb(DVec3::splat(1.0), DVec3::splat(3.0));
        let v = intersection(&a, &b);
        let (lo, hi) = v
            .iter()
            .fold((DVec3::splat(9.0), DVec3::splat(-9.0)), |(l, h), &p| {
                (l.min(p), h.max(p))
            });
        assert!((lo - DVec3::ONE).abs().max_element() < 1e-9, "{lo}");
        assert!((hi - DVec3::splat(2.0)).abs().max_element() < 1e-9, "{hi}");
        let far = Hexahedron::aabb(DVec3::splat(5.0), DVec3::splat(6.0));
        assert!(intersection(&a, &far).is_empty());
    }

    #[test]
    fn every_visible_receiver_point_lands_in_the_map_and_near_texels_are_smaller() {
        // A ground of 200 m, the camera 2 m up looking along it, the sun from the side and above.
        let cam = camera(DVec3::new(0.0, 0.0, 2.0), DVec3::new(0.0, 10.0, 1.0));
        let ground = [BoundingSphere {
            center: DVec3::new(0.0, 100.0, 0.0),
            radius: 100.0,
        }];
        let dir = DVec3::new(0.6, 0.2, -1.0).normalize();
        let f = fit_lispsm(dir, (&cam, 16.0 / 9.0, 200.0), &ground, &ground, 1024)
            .expect("a warp")
            .expect("a frustum");
        let m = f.clip_from_relative(cam.eye);
        let (mut near_dx, mut far_dx) = (0.0, 0.0);
        for (y, out) in [(5.0, &mut near_dx), (150.0, &mut far_dx)] {
            // Points on the ground seen by the camera project inside the map, depth in [0, 1].
            let p = DVec3::new(0.0, y, 0.0) - cam.eye;
            let a = m.project_point3(p);
            let b = m.project_point3(p + DVec3::X * 0.01);
            assert!(
                a.x.abs() <= 1.0 && a.y.abs() <= 1.0 && (0.0..=1.0).contains(&a.z),
                "{a}"
            );
            *out = (b - a).truncate().length();
        }
        // A centimetre near the viewer spans many more texels than one 150 m away.
        assert!(near_dx > 5.0 * far_dx, "near {near_dx} far {far_dx}");
        // Along one light ray the depth grows with the distance along the light.
        let p = DVec3::new(0.0, 20.0, 0.0) - cam.eye;
        let a = m * (p - dir * 3.0).extend(1.0);
        let b = m * p.extend(1.0);
        assert!((a.x / a.w - b.x / b.w).abs() < 1e-9 && (a.y / a.w - b.y / b.w).abs() < 1e-9);
        assert!(a.z / a.w < b.z / b.w);
    }

    #[test]
    fn looking_along_the_light_falls_back_to_the_uniform_map() {
        let cam = camera(DVec3::new(0.0, 0.0, 50.0), DVec3::new(0.0, 0.0, 0.0));
        let s = [BoundingSphere {
            center: DVec3::ZERO,
            radius: 10.0,
        }];
        let r = fit_lispsm(DVec3::new(0.0, 0.001, -1.0), (&cam, 1.0, 60.0), &s, &s, 512);
        assert!(r.is_err());
    }
}
