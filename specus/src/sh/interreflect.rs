//! Interreflected transfer (seed H5): light that reaches a point after bouncing off the lighter's
//! own surfaces.
//!
//! A diffuse surface `q` of albedo `ρ` sends back `ρ/π` of the irradiance it receives, so if `T_b`
//! is the transfer with `b` bounces, the next one is
//! `T_{b+1}(p) = T_0(p) + ∫_blocked (ρ_q/π) T_b(q(ω)) max(n·ω, 0) dω`, where `q(ω)` is the first
//! surface the ray from `p` towards `ω` hits and `T_0` the direct (shadowed or unshadowed)
//! transfer. With the cosine-weighted directions of [`super::shadowed`] the estimate of the
//! integral is `1/N Σ ρ_q T_b(q)` over the rays that hit a front face; `T_b(q)` is interpolated
//! from the hit triangle's vertices by the hit's barycentric weights (the seed's method). Rays that
//! hit a back face (`n_q · ω > 0`) bring nothing.
//!
//! The albedo is a colour per mesh, so the transfer with bounces is a colour too: three vectors
//! per vertex (red, green, blue), each bounced with its channel's albedo. Light off a red wall
//! reaches its neighbours red (colour bleeding).

use glam::DVec3;

use super::transfer::{HemisphereSet, frame_matrix};
use crate::raycast::{Bvh, Ray};

/// What the rays of a bounce can land on: every triangle of the BVH's input, with the transfer
/// of the previous bounce at its vertices.
#[derive(Debug, Clone, Copy)]
pub struct BounceSurfaces<'a> {
    /// Per BVH triangle: its mesh and its three vertex indices in that mesh.
    pub triangles: &'a [(u32, [u32; 3])],
    /// Per mesh: the previous bounce's transfer, per vertex three blocks (red, green, blue) of
    /// `order²` coefficients.
    pub transfer: &'a [Vec<f64>],
    /// Per mesh: unit vertex normals.
    pub normals: &'a [Vec<DVec3>],
    /// Per mesh: diffuse albedo per channel, in `[0, 1]`.
    pub albedo: &'a [[f64; 3]],
}

/// The bounced part of the transfer at `point` with `normal`: `1/N Σ ρ_q T_b(q)` over the rays
/// of `set` that hit a front face (see the module doc). Adds to `out`, three blocks (red, green,
/// blue) of `order²` coefficients.
pub fn bounced(
    point: DVec3,
    normal: DVec3,
    bvh: &Bvh,
    set: &HemisphereSet,
    lift: f64,
    surfaces: BounceSurfaces<'_>,
    out: &mut [f64],
) {
    let n = normal.normalize_or_zero();
    if set.is_empty() || n == DVec3::ZERO || !n.is_finite() {
        return;
    }
    let f = frame_matrix(n);
    let origin = (point + n * lift).as_vec3();
    let stride = out.len();
    let block = stride / 3;
    let w = 1.0 / set.len() as f64;
    for local in set.dirs() {
        let d = f * *local;
        let Some(hit) = bvh.closest_hit(&Ray::new(origin, d.as_vec3()), 0.0, f32::INFINITY) else {
            continue;
        };
        let Some(&(mesh, [i0, i1, i2])) = surfaces.triangles.get(hit.triangle) else {
            continue;
        };
        let m = mesh as usize;
        let (Some(normals), Some(transfer), Some(&albedo)) = (
            surfaces.normals.get(m),
            surfaces.transfer.get(m),
            surfaces.albedo.get(m),
        ) else {
            continue;
        };
        let (u, v) = (f64::from(hit.u), f64::from(hit.v));
        let weights = [1.0 - u - v, u, v];
        let corners = [i0, i1, i2].map(|i| i as usize);
        let nq: DVec3 = corners
            .iter()
            .zip(weights)
            .map(|(&i, w)| normals.get(i).copied().unwrap_or(DVec3::ZERO) * w)
            .sum();
        if albedo.iter().all(|&a| a <= 0.0) || nq.dot(d) >= 0.0 {
            continue;
        }
        for (&i, wv) in corners.iter().zip(weights) {
            let Some(tq) = transfer.get(i * stride..(i + 1) * stride) else {
                continue;
            };
            for ((o, t), a) in out
                .chunks_exact_mut(block.max(1))
                .zip(tq.chunks_exact(block.max(1)))
                .zip(albedo)
            {
                let k = w * a * wv;
                o.iter_mut().zip(t).for_each(|(o, t)| *o += k * t);
            }
        }
    }
}
