//! The real SH basis by the normalised associated-Legendre recurrences.
//!
//! With `P̄_l^m = K_l^m P_l^m(z)` (`K_l^m = √((2l+1)/4π · (l-m)!/(l+m)!)`, no Condon–Shortley
//! phase) and `s = √(1 - z²)`:
//! - `P̄_0^0 = 1/√(4π)`; `P̄_m^m = √((2m+1)/(2m)) · s · P̄_{m-1}^{m-1}`;
//! - `P̄_{m+1}^m = √(2m+3) · z · P̄_m^m`;
//! - `P̄_l^m = a_lm (z P̄_{l-1}^m - P̄_{l-2}^m / a_{l-1,m})`, `a_lm = √((4l²-1)/(l²-m²))`.
//!
//! Every factor is a ratio near 1 or a square root of a small integer, so nothing overflows; the
//! sectoral values `P̄_m^m` shrink like `s^m` and underflow only for `s^m` below `1e-308`, where the
//! true value is below that too.

use glam::DVec3;

use super::{coefficient_count, index};

/// The `order²` basis values at direction `dir` (normalised here; a zero or non-finite direction
/// gives the values at `+z`).
pub fn eval(order: usize, dir: DVec3) -> Vec<f64> {
    let mut out = vec![0.0; coefficient_count(order)];
    eval_into(order, dir, &mut out);
    out
}

/// [`eval`] into `out` (its first `order²` entries; a shorter `out` holds the bands that fit).
pub fn eval_into(order: usize, dir: DVec3, out: &mut [f64]) {
    let d = dir.normalize_or_zero();
    let d = if d == DVec3::ZERO || !d.is_finite() {
        DVec3::Z
    } else {
        d
    };
    let z = d.z.clamp(-1.0, 1.0);
    let rho = d.x.hypot(d.y);
    // cos φ and sin φ (φ = 0 at the poles, where every m != 0 term vanishes anyway).
    let (c1, s1) = if rho > 0.0 {
        (d.x / rho, d.y / rho)
    } else {
        (1.0, 0.0)
    };
    // sin θ from x and y, exact near the poles where √(1 - z²) would cancel.
    let s = rho.min(1.0);
    let order = order.min(((out.len() as f64).sqrt()) as usize);
    let (mut cm, mut sm) = (1.0, 0.0); // cos(mφ), sin(mφ)
    let mut pmm = 0.5 / std::f64::consts::PI.sqrt(); // P̄_0^0
    for m in 0..order {
        if m > 0 {
            let mf = m as f64;
            pmm *= ((2.0 * mf + 1.0) / (2.0 * mf)).sqrt() * s;
            (cm, sm) = (cm * c1 - sm * s1, sm * c1 + cm * s1);
        }
        let mut store = |l: usize, p: f64| {
            if m == 0 {
                out[index(l, 0)] = p;
            } else {
                let r2 = std::f64::consts::SQRT_2 * p;
                out[index(l, m as isize)] = r2 * cm;
                out[index(l, -(m as isize))] = r2 * sm;
            }
        };
        store(m, pmm);
        if m + 1 >= order {
            continue;
        }
        let mf = m as f64;
        let mut p_prev = pmm;
        let mut p = (2.0 * mf + 3.0).sqrt() * z * pmm;
        store(m + 1, p);
        let mut a_prev = (2.0 * mf + 3.0).sqrt(); // a_{m+1,m}
        for l in m + 2..order {
            let lf = l as f64;
            let a = ((4.0 * lf * lf - 1.0) / (lf * lf - mf * mf)).sqrt();
            let next = a * (z * p - p_prev / a_prev);
            (p_prev, p, a_prev) = (p, next, a);
            store(l, p);
        }
    }
}
