//! Lights as SH coefficients (seed H3) and relighting: a directional light (the sun) is a delta
//! of irradiance `E` at its direction `d`, whose coefficients are `E · Y(d)`; an environment is the
//! projection of its radiance ([`super::project`]; a sky graded by elevation, [`sky`], by exact
//! quadrature of its zonal coefficients); several lights are the sum of their
//! coefficients. Moving a light is a rotation of its coefficients ([`super::Rotation`]), never a new
//! projection. A surface point's exit value is the dot product of its transfer vector with the
//! light's coefficients ([`shade`]).

use glam::DVec3;

use super::{coefficient_count, eval, gauss_legendre};

/// The coefficients of a directional light of irradiance `irradiance` arriving from direction
/// `towards_light` (the unit vector from the surface to the light; normalised here).
pub fn directional(order: usize, towards_light: DVec3, irradiance: f64) -> Vec<f64> {
    let mut y = eval(order, towards_light);
    y.iter_mut().for_each(|v| *v *= irradiance);
    y
}

/// `Σ a_i b_i` over the coefficients both hold: a transfer vector against a light.
pub fn shade(transfer: &[f64], light: &[f64]) -> f64 {
    transfer.iter().zip(light).map(|(t, l)| t * l).sum()
}

/// The coefficients of a sky graded by elevation about the unit axis `up` (a scalar channel): the
/// radiance is `(horizon + (zenith - horizon) z) / π` where `z = ω·up ≥ 0` and `ground / π`
/// below, so each value is the irradiance an open face looking up would get from a whole sky of
/// that value (see [`ermes::LighterDesc`]). Its zonal coefficients about `up`,
/// `2π ∫ L(z) Y_l⁰(z) dz`, are integrated exactly (Gauss–Legendre on each half, the integrand a
/// polynomial there) and turned to `up` by the addition theorem.
pub fn sky(order: usize, up: DVec3, zenith: f64, horizon: f64, ground: f64) -> Vec<f64> {
    let pi = std::f64::consts::PI;
    let mut zonal = vec![0.0; order];
    let nodes = gauss_legendre(order / 2 + 2);
    for (lo, hi) in [(-1.0, 0.0), (0.0, 1.0)] {
        let half = (hi - lo) / 2.0;
        for &(x, w) in &nodes {
            let z: f64 = lo + half * (x + 1.0);
            let radiance = (if z >= 0.0 {
                horizon + (zenith - horizon) * z
            } else {
                ground
            }) / pi;
            let y = eval(order, DVec3::new((1.0 - z * z).max(0.0).sqrt(), 0.0, z));
            for (l, c) in zonal.iter_mut().enumerate() {
                *c += 2.0 * pi * half * w * radiance * y[l * (l + 1)];
            }
        }
    }
    let axis = eval(order, up.normalize_or(DVec3::Z));
    let mut out = vec![0.0; coefficient_count(order)];
    for (l, c) in zonal.iter().enumerate() {
        let scale = (4.0 * pi / (2 * l + 1) as f64).sqrt() * c;
        for i in l * l..(l + 1) * (l + 1) {
            out[i] = scale * axis[i];
        }
    }
    out
}
