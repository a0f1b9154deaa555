//! Diffuse transfer vectors (seed H4): the SH coefficients of what a surface point with normal `n`
//! receives per unit of incident radiance, `T(ω) = max(n·ω, 0)`, unshadowed, or times its
//! visibility `V(ω)` traced with the ray caster (shadowed). Shading is then the dot product of a
//! point's transfer vector with the light's coefficients.

use glam::DVec3;

use super::{Rotation, Sample, clamped_cosine_zonal, coefficient_count, eval, eval_into};
use crate::raycast::{Bvh, PACKET_RAYS, Ray};

/// The unshadowed transfer of normal `n`, exactly: the clamped cosine's zonal coefficients turned to
/// `n` by the addition theorem, `c_lm = √(4π/(2l+1)) z_l Y_lm(n)`.
pub fn unshadowed(order: usize, normal: DVec3) -> Vec<f64> {
    let y = eval(order, normal);
    let mut out = vec![0.0; coefficient_count(order)];
    for l in 0..order {
        let scale =
            (4.0 * std::f64::consts::PI / (2 * l + 1) as f64).sqrt() * clamped_cosine_zonal(l);
        for i in l * l..(l + 1) * (l + 1) {
            out[i] = scale * y[i];
        }
    }
    out
}

/// An orthonormal basis `(t, b)` completing unit `n` (Duff et al., "Building an Orthonormal Basis,
/// Revisited", JCGT 2017: no branch on a threshold, exact at both poles).
pub(super) fn frame(n: DVec3) -> (DVec3, DVec3) {
    let sign = 1.0f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        DVec3::new(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x),
        DVec3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

/// The direction of the unit square's point `(u, v)` in the hemisphere of the frame `(t, b, n)`,
/// with density `cos θ / π` (`sin θ = √u`, `φ = 2πv`: Malley's method).
pub(super) fn cosine_direction((t, b, n): (DVec3, DVec3, DVec3), [u, v]: [f64; 2]) -> DVec3 {
    let radius = u.clamp(0.0, 1.0).sqrt();
    let phi = std::f64::consts::TAU * v;
    t * (radius * phi.cos())
        + b * (radius * phi.sin())
        + n * (1.0 - radius * radius).max(0.0).sqrt()
}

/// A sample set turned into the hemisphere of `+z` once, for many points: the cosine-weighted
/// directions (Malley's method, as [`cosine_direction`]) and the basis at each, so that a point
/// only rotates the directions into its normal's frame, traces them, and sums the stored basis
/// values of the unblocked ones; the sum is then turned into the point's frame by one SH
/// rotation (`Σ V Y(F d) = M(F) Σ V Y(d)`), instead of evaluating the basis per ray.
#[derive(Debug, Clone, PartialEq)]
pub struct HemisphereSet {
    order: usize,
    dirs: Vec<DVec3>,
    /// `order²` basis values per direction.
    basis: Vec<f64>,
}

impl HemisphereSet {
    pub fn new(order: usize, samples: &[Sample]) -> HemisphereSet {
        let frame = (DVec3::X, DVec3::Y, DVec3::Z);
        let dirs: Vec<DVec3> = samples
            .iter()
            .map(|s| cosine_direction(frame, s.uv))
            .collect();
        let count = coefficient_count(order);
        let mut basis = vec![0.0; dirs.len() * count];
        for (d, y) in dirs.iter().zip(basis.chunks_exact_mut(count.max(1))) {
            eval_into(order, *d, y);
        }
        HemisphereSet { order, dirs, basis }
    }

    pub fn len(&self) -> usize {
        self.dirs.len()
    }

    pub fn is_empty(&self) -> bool {
        self.dirs.is_empty()
    }

    /// The directions, in the frame of `+z`.
    pub fn dirs(&self) -> &[DVec3] {
        &self.dirs
    }
}

/// The rotation taking `+z` to unit `n` (the columns of [`frame`] and `n`: a proper rotation).
pub(super) fn frame_matrix(n: DVec3) -> glam::DMat3 {
    let (t, b) = frame(n);
    glam::DMat3::from_cols(t, b, n)
}

/// The shadowed transfer at `point`/// The shadowed transfer at `point` with `normal` by Monte Carlo: each sample's point `(u, v)` of
/// the unit square is mapped to the hemisphere about the normal with density `cos θ / π`
/// (`sin θ = √u`, `φ = 2πv`, Malley's method), so the estimate is `π/N Σ V(ω) Y(ω)` and strata or
/// low-discrepancy structure of the square carry over to the hemisphere. The visibility is an
/// any-hit ray from the point lifted by `lift` along the normal (against self-intersection).
pub fn shadowed(
    order: usize,
    point: DVec3,
    normal: DVec3,
    bvh: &Bvh,
    samples: &[Sample],
    lift: f64,
) -> Vec<f64> {
    shadowed_in(
        &HemisphereSet::new(order, samples),
        point,
        normal,
        bvh,
        lift,
    )
}

/// [`shadowed`] from a prepared sample set (the precompute shares a few sets among all vertices).
pub fn shadowed_in(
    set: &HemisphereSet,
    point: DVec3,
    normal: DVec3,
    bvh: &Bvh,
    lift: f64,
) -> Vec<f64> {
    let n = normal.normalize_or_zero();
    let count = coefficient_count(set.order);
    let mut out = vec![0.0; count];
    if set.is_empty() || n == DVec3::ZERO || !n.is_finite() {
        return out;
    }
    let f = frame_matrix(n);
    let origin = (point + n * lift).as_vec3();
    // The rays of neighbouring samples leave in neighbouring directions: traced as packets.
    let mut rays = [Ray::new(origin, glam::Vec3::Z); PACKET_RAYS];
    let mut hit = [false; PACKET_RAYS];
    let t_max = [f32::INFINITY; PACKET_RAYS];
    for (c, chunk) in set.dirs.chunks(PACKET_RAYS).enumerate() {
        for (d, r) in chunk.iter().zip(&mut rays) {
            *r = Ray::new(origin, (f * *d).as_vec3());
        }
        let k = chunk.len();
        bvh.any_hit_packets(&rays[..k], &t_max[..k], &mut hit[..k]);
        for (j, _) in hit.iter().take(k).enumerate().filter(|(_, h)| !**h) {
            let at = (c * PACKET_RAYS + j) * count;
            let y = &set.basis[at..at + count];
            out.iter_mut().zip(y).for_each(|(o, y)| *o += y);
        }
    }
    let w = std::f64::consts::PI / set.len() as f64;
    out.iter_mut().for_each(|o| *o *= w);
    Rotation::new(f, set.order).apply(&mut out);
    out
}
