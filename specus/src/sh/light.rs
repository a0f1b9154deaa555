//! Lights as SH coefficients (seed H3) and relighting: a directional light (the sun) is a delta
//! of irradiance `E` at its direction `d`, whose coefficients are `E · Y(d)`; an environment is the
//! projection of its radiance ([`super::project`]); several lights are the sum of their
//! coefficients. Moving a light is a rotation of its coefficients ([`super::Rotation`]), never a new
//! projection. A surface point's exit value is the dot product of its transfer vector with the
//! light's coefficients ([`shade`]).

use glam::DVec3;

use super::eval;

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
