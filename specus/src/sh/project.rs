//! Projection of a spherical function onto the basis, and the clamped cosine's analytic zonal
//! coefficients (the unshadowed diffuse transfer of a surface facing +z).

use glam::DVec3;

use super::{Sample, coefficient_count, eval_into};

/// The coefficients `c_i ≈ ∫ f Y_i dω` of `f` from `samples` (uniform over the sphere):
/// `4π/N Σ f(ω_j) Y_i(ω_j)`.
pub fn project(order: usize, samples: &[Sample], mut f: impl FnMut(DVec3) -> f64) -> Vec<f64> {
    let n = coefficient_count(order);
    let mut out = vec![0.0; n];
    if samples.is_empty() {
        return out;
    }
    let mut y = vec![0.0; n];
    for s in samples {
        let v = f(s.dir);
        if v == 0.0 {
            continue;
        }
        eval_into(order, s.dir, &mut y);
        out.iter_mut().zip(&y).for_each(|(o, y)| *o += v * y);
    }
    let w = 4.0 * std::f64::consts::PI / samples.len() as f64;
    out.iter_mut().for_each(|o| *o *= w);
    out
}

/// `∫ max(cos θ, 0) Y_l^0 dω` for band `l`: `√π/2` for `l = 0`, `√(π/3)` for `l = 1`, 0 for odd
/// `l > 1`, and for even `l >= 2`
/// `2π K_l (-1)^{l/2+1} (l-2)! / (2^l (l/2-1)! (l/2+1)!)`, here by the ratio of consecutive even
/// terms so that no factorial is formed.
pub fn clamped_cosine_zonal(l: usize) -> f64 {
    let pi = std::f64::consts::PI;
    let k = |l: usize| ((2 * l + 1) as f64 / (4.0 * pi)).sqrt();
    match l {
        0 => pi.sqrt() / 2.0,
        1 => (pi / 3.0).sqrt(),
        l if l % 2 == 1 => 0.0,
        l => {
            // I_l = ∫_0^1 x P_l(x) dx: I_2 = 1/8 and, from the closed form,
            // I_{l+2} / I_l = -l (l-1) / (4 (l/2) (l/2 + 2)).
            let mut i = 0.125;
            let mut j = 2;
            while j < l {
                let jf = j as f64;
                i *= -(jf * (jf - 1.0)) / (4.0 * (jf / 2.0) * (jf / 2.0 + 2.0));
                j += 2;
            }
            2.0 * pi * k(l) * i
        }
    }
}

/// Gauss–Legendre nodes and weights on [-1, 1] (Newton on P_n, from the Chebyshev guesses).
pub(crate) fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(n);
    for i in 0..n {
        let mut x = (std::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
        let mut dp = 1.0;
        for _ in 0..100 {
            let (mut p0, mut p1) = (1.0, x);
            for k in 2..=n {
                let kf = k as f64;
                (p0, p1) = (p1, ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf);
            }
            dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
            let dx = p1 / dp;
            x -= dx;
            if dx.abs() < 1e-16 {
                break;
            }
        }
        out.push((x, 2.0 / ((1.0 - x * x) * dp * dp)));
    }
    out
}
