//! The ALI calls that make a light node a point or a spot light (seed G9). Their signatures are in
//! [`crate::ali::ALI_FUNCTIONS`] with the others; the attenuation and spot formulas are those of
//! [`ermes::LightDesc`].

use ermes::{LightDesc, SgNodeDesc};
use psaltria::Value;

use crate::ali::{AliCall, f, finite, u};

/// Checks attenuation coefficients: finite, non-negative, not all zero.
fn attenuation(k: [f64; 3]) -> Result<[f32; 3], String> {
    finite(&k, "the attenuation")?;
    if k.iter().any(|&c| c < 0.0) || k.iter().sum::<f64>() <= 0.0 {
        return Err(format!(
            "attenuation {k:?} must be >= 0 and not all zero (1, 0, 0 is none)"
        ));
    }
    Ok(k.map(|c| c as f32))
}

impl AliCall<'_> {
    fn set_light(&mut self, node: u32, light: LightDesc) -> Result<(), String> {
        match self.desc(node)? {
            SgNodeDesc::Light(l) => {
                *l = light;
                Ok(())
            }
            other => Err(format!(
                "expected a light node, found a {:?} node",
                other.kind()
            )),
        }
    }

    /// `ALI_SgLightPoint(node, x, y, z, r, g, b, kc, kl, kq)`.
    pub(crate) fn light_point(&mut self, a: &[Value]) -> Result<(), String> {
        let position = [f(a, 1), f(a, 2), f(a, 3)];
        finite(&position, "the light position")?;
        let color = [f(a, 4), f(a, 5), f(a, 6)];
        finite(&color, "the light colour")?;
        let attenuation = attenuation([f(a, 7), f(a, 8), f(a, 9)])?;
        self.set_light(
            u(a, 0),
            LightDesc::Point {
                position,
                color: color.map(|c| c as f32),
                attenuation,
            },
        )
    }

    /// `ALI_SgLightSpot(node, x, y, z, dx, dy, dz, r, g, b, cutoff_deg, exponent, kc, kl, kq)`.
    pub(crate) fn light_spot(&mut self, a: &[Value]) -> Result<(), String> {
        let position = [f(a, 1), f(a, 2), f(a, 3)];
        finite(&position, "the light position")?;
        let direction = [f(a, 4), f(a, 5), f(a, 6)];
        finite(&direction, "the spot direction")?;
        if direction.iter().all(|&d| d == 0.0) {
            return Err("a spot light needs a non-zero direction".into());
        }
        let color = [f(a, 7), f(a, 8), f(a, 9)];
        finite(&color, "the light colour")?;
        let (cutoff_deg, exponent) = (f(a, 10), f(a, 11));
        if !(cutoff_deg > 0.0 && cutoff_deg <= 90.0) {
            return Err(format!(
                "spot cutoff {cutoff_deg} is not within (0, 90] degrees"
            ));
        }
        if !(exponent.is_finite() && exponent >= 0.0) {
            return Err(format!("spot exponent {exponent} must be finite and >= 0"));
        }
        let attenuation = attenuation([f(a, 12), f(a, 13), f(a, 14)])?;
        self.set_light(
            u(a, 0),
            LightDesc::Spot {
                position,
                direction: direction.map(|d| d as f32),
                color: color.map(|c| c as f32),
                cutoff_deg: cutoff_deg as f32,
                exponent: exponent as f32,
                attenuation,
            },
        )
    }
}
