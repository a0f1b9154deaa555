//! Point-light shadows: a cube map of six perspective faces around the light, laid out as a 3x2
//! atlas in the shadower's one depth texture (face `k` at column `k % 3`, row `k / 3`), so that a
//! point light takes one shadow slot and one binding like any other light.
//!
//! Each face looks along a world axis ([`FACES`]; `shaders/mesh.wgsl`: `cube_face`, `cube_axis`,
//! `cube_up` hold the same table) with a field of view a little wider than 90°: a guard band of
//! [`guard_texels`] on each side, so that a filter's taps around a point near a face's edge still
//! read that face's own depths. A receiver point picks its face by the largest component of the
//! light-to-point vector, and compares its depth along that face's axis. Faces whose frustum holds
//! no visible receiver are not drawn. When every receiver lies within [`SINGLE_MAP_HALF_ANGLE`] of one
//! direction from the light (a lamp far from what it lights), the plan uses one perspective map
//! aimed there instead ([`receivers_axis`]): six faces of 90° would spend their texels on nothing.

use ermes::ShadowFilter;
use glam::DVec3;

use super::fit::{LightFrustum, LightProjection};
use crate::scene::{BoundingSphere, Containment, ExtractedCamera, Frustum};

/// The faces' axes and up vectors: +x, -x, +y, -y, +z, -z.
pub(crate) const FACES: [(DVec3, DVec3); 6] = [
    (DVec3::X, DVec3::Z),
    (DVec3::NEG_X, DVec3::Z),
    (DVec3::Y, DVec3::Z),
    (DVec3::NEG_Y, DVec3::Z),
    (DVec3::Z, DVec3::Y),
    (DVec3::NEG_Z, DVec3::Y),
];

/// The guard band, in texels on each side of a face of `size`: the filter's reach plus one for
/// the bilinear compare (two for the seed's simple map and the gradient, which reads neighbours),
/// at most a quarter of the face.
pub(crate) fn guard_texels(filter: &ShadowFilter, size: u32) -> u32 {
    let reach = match *filter {
        ShadowFilter::Pcf { radius } => radius + 1,
        ShadowFilter::Simple | ShadowFilter::Gradient { .. } => 1,
    };
    (reach + 1).min(size / 4)
}

/// The atlas's size in texels for faces of `size`.
pub(crate) fn atlas_extent(size: u32) -> (u32, u32) {
    (3 * size, 2 * size)
}

/// Receivers all within this half-angle of one axis from a point light get one perspective map
/// aimed at them instead of the cube: far better texels for a light far from what it lights.
pub(crate) const SINGLE_MAP_HALF_ANGLE: f64 = 60.0 * std::f64::consts::PI / 180.0;

/// The axis from `position` through the receivers, if a cone of [`SINGLE_MAP_HALF_ANGLE`] about it
/// holds them all (the light outside every one of them).
pub(crate) fn receivers_axis(position: DVec3, receivers: &[BoundingSphere]) -> Option<DVec3> {
    let centre = receivers.iter().map(|b| b.center).sum::<DVec3>() / receivers.len().max(1) as f64;
    let axis = (centre - position).try_normalize()?;
    receivers
        .iter()
        .all(|b| {
            let v = b.center - position;
            let d = v.length();
            d > b.radius && {
                let off = (v.dot(axis) / d).clamp(-1.0, 1.0).acos();
                off + (b.radius / d).asin() < SINGLE_MAP_HALF_ANGLE
            }
        })
        .then_some(axis)
}

/// The faces to draw for a point light at `position` over the receivers and casters, each with
/// its frustum; empty when nothing can be shadowed.
pub(crate) fn fit_cube(
    position: DVec3,
    receivers: &[BoundingSphere],
    casters: &[BoundingSphere],
    (size, guard): (u32, u32),
) -> Vec<(u8, LightFrustum)> {
    if receivers.is_empty() || casters.is_empty() || !position.is_finite() {
        return Vec::new();
    }
    let far = receivers
        .iter()
        .chain(casters)
        .map(|b| (b.center - position).length() + b.radius)
        .fold(0.0, f64::max);
    let nearest = casters
        .iter()
        .map(|b| (b.center - position).length() - b.radius)
        .fold(f64::INFINITY, f64::min);
    let near = nearest.max(far * 1e-4).max(1e-3);
    if !(far > near && far.is_finite()) {
        return Vec::new();
    }
    let inner = f64::from(size.saturating_sub(2 * guard).max(1));
    let half_angle = (f64::from(size) / inner).atan();
    let mut faces = Vec::new();
    for (k, &(forward, up)) in FACES.iter().enumerate() {
        let camera = ExtractedCamera {
            node: ermes::NodeId::ROOT,
            eye: position,
            target: position + forward,
            up,
            fov_y_deg: (2.0 * half_angle).to_degrees() as f32,
            near: near as f32,
            far: far as f32,
        };
        let culler = Frustum::new(&camera, 1.0);
        let seen = receivers.iter().any(|b| {
            culler
                .classify(ermes::NodeId::ROOT, b)
                .is_ok_and(|c| c != Containment::Outside)
        });
        if seen {
            faces.push((
                k as u8,
                LightFrustum {
                    origin: position,
                    forward,
                    up,
                    projection: LightProjection::CubeFace { half_angle },
                    near,
                    far,
                    texel: 2.0 * half_angle.tan() / f64::from(size),
                    culler,
                },
            ));
        }
    }
    faces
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

    /// The face the shader picks for light-to-point vector `v` (`shaders/mesh.wgsl`: `cube_face`).
    fn face_of(v: DVec3) -> usize {
        let a = v.abs();
        if a.x >= a.y && a.x >= a.z {
            usize::from(v.x < 0.0)
        } else if a.y >= a.z {
            2 + usize::from(v.y < 0.0)
        } else {
            4 + usize::from(v.z < 0.0)
        }
    }

    #[test]
    fn every_direction_lands_inside_its_face_with_the_guard_band_to_spare() {
        let light = DVec3::new(1.0, -2.0, 3.0);
        let room = [sphere(1.0, -2.0, 3.0, 10.0)];
        let (size, guard) = (256, 3);
        let faces = fit_cube(light, &room, &room, (size, guard));
        assert_eq!(faces.len(), 6, "a light inside its room sees every face");
        let limit = 1.0 - 2.0 * f64::from(guard) / f64::from(size);
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        for _ in 0..2000 {
            let mut next = || {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
            };
            let v = DVec3::new(next(), next(), next()) * 5.0;
            let k = face_of(v);
            let (_, f) = faces
                .iter()
                .find(|(i, _)| usize::from(*i) == k)
                .expect("face");
            let p = f.clip_from_relative(DVec3::ZERO).project_point3(light + v);
            assert!(
                p.x.abs() <= limit + 1e-9 && p.y.abs() <= limit + 1e-9,
                "{v} in face {k}: {p}"
            );
            assert!((0.0..=1.0).contains(&p.z), "{v}: depth {p}");
        }
    }

    #[test]
    fn faces_without_receivers_are_not_drawn() {
        let light = DVec3::new(0.0, 0.0, 5.0);
        let ground = [sphere(0.0, 0.0, 0.0, 1.0)];
        let faces = fit_cube(light, &ground, &ground, (512, 2));
        assert_eq!(faces.iter().map(|f| f.0).collect::<Vec<_>>(), vec![5]);
        assert!(fit_cube(light, &[], &ground, (512, 2)).is_empty());
    }
}
