//! Environment lighting from an image (seed H2): the SH coefficients of an equirectangular
//! (latitude-longitude) radiance map.
//!
//! Texel `(i, j)` of a `width` x `height` map covers the polar band `θ ∈ [π j / h, π (j + 1) / h]`
//! (row 0 at the zenith, `+z`) and the azimuths `φ ∈ [2π i / w, 2π (i + 1) / w]`; its radiance is
//! taken as constant there, and its solid angle is exact, `Δφ (cos θ₀ - cos θ₁)`, so a constant map
//! projects exactly to its constant term and the weights sum to `4π`. The basis is evaluated at each
//! texel's centre direction (midpoint rule: the error of the other terms falls as `1 / h²`).
//! The values are radiances, linear, one channel per call: the convention of [`super::sky`] (a
//! uniform map of `c / π` is a sky that gives an open upward face `c`).
//!
//! A lighter's environment map (a texture node attached to it, [`ermes::LighterDesc`]) comes here
//! through [`crate::render`]'s SH lighting, once per image and order.

use glam::DVec3;

use super::{coefficient_count, eval_into};

/// Why a map could not be projected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum EnvironmentError {
    /// The map's size and its values do not match.
    #[error("a {width}x{height} map needs {} values, got {values}", (*.width as u64) * (*.height as u64))]
    SizeMismatch {
        width: u32,
        height: u32,
        values: usize,
    },
    /// A radiance is NaN, infinite or negative.
    #[error("texel ({x}, {y}) has radiance {value}, not finite and >= 0")]
    BadRadiance { x: u32, y: u32, value: f32 },
}

/// The order-`order` coefficients of the equirectangular radiance map `radiance` (row-major,
/// `width · height` values; see the module doc).
pub fn project_equirect(
    order: usize,
    width: u32,
    height: u32,
    radiance: &[f32],
) -> Result<Vec<f64>, EnvironmentError> {
    let texels: Vec<[f32; 1]> = radiance.iter().map(|&v| [v]).collect();
    let [out] = project_equirect_channels(order, width, height, &texels)?;
    Ok(out)
}

/// [`project_equirect`] of `N` channels at once (the basis evaluated once per texel): the
/// coefficients of each channel.
pub fn project_equirect_channels<const N: usize>(
    order: usize,
    width: u32,
    height: u32,
    radiance: &[[f32; N]],
) -> Result<[Vec<f64>; N], EnvironmentError> {
    let (w, h) = (width as usize, height as usize);
    if w == 0 || h == 0 || radiance.len() != w * h {
        return Err(EnvironmentError::SizeMismatch {
            width,
            height,
            values: radiance.len(),
        });
    }
    for (k, t) in radiance.iter().enumerate() {
        if let Some(&value) = t.iter().find(|v| !v.is_finite() || **v < 0.0) {
            return Err(EnvironmentError::BadRadiance {
                x: (k % w) as u32,
                y: (k / w) as u32,
                value,
            });
        }
    }
    let pi = std::f64::consts::PI;
    let d_phi = 2.0 * pi / w as f64;
    let n = coefficient_count(order);
    let mut out: [Vec<f64>; N] = std::array::from_fn(|_| vec![0.0; n]);
    let mut y = vec![0.0; n];
    for j in 0..h {
        let (t0, t1) = (pi * j as f64 / h as f64, pi * (j + 1) as f64 / h as f64);
        let weight = d_phi * (t0.cos() - t1.cos());
        let theta = 0.5 * (t0 + t1);
        for i in 0..w {
            let l = radiance[j * w + i];
            if l.iter().all(|&v| v == 0.0) {
                continue;
            }
            let phi = d_phi * (i as f64 + 0.5);
            let d = DVec3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            );
            eval_into(order, d, &mut y);
            for (o, &l) in out.iter_mut().zip(&l) {
                let wl = weight * f64::from(l);
                for (o, y) in o.iter_mut().zip(&y) {
                    *o += wl * y;
                }
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sh::{eval, sky};

    /// A map of `f(direction)` at the texel centres.
    fn map(w: u32, h: u32, f: impl Fn(DVec3) -> f64) -> Vec<f32> {
        let pi = std::f64::consts::PI;
        let mut out = Vec::new();
        for j in 0..h {
            let theta = pi * (f64::from(j) + 0.5) / f64::from(h);
            for i in 0..w {
                let phi = 2.0 * pi * (f64::from(i) + 0.5) / f64::from(w);
                let d = DVec3::new(
                    theta.sin() * phi.cos(),
                    theta.sin() * phi.sin(),
                    theta.cos(),
                );
                out.push(f(d) as f32);
            }
        }
        out
    }

    fn max_diff(a: &[f64], b: &[f64]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    }

    #[test]
    fn a_uniform_map_is_the_uniform_sky() {
        let c = 0.7;
        let got = project_equirect(6, 64, 32, &vec![(c / std::f64::consts::PI) as f32; 64 * 32])
            .expect("valid");
        let want = sky(6, DVec3::Z, c, c, c);
        // The constant term is exact (exact solid angles; f32 radiance); the terms with m != 0
        // vanish by symmetry; the zonal ones (l = 2, 4) only to the midpoint rule's error.
        assert!(
            (got[0] - want[0]).abs() < 1e-7 * want[0],
            "{} {}",
            got[0],
            want[0]
        );
        for l in 1..6 {
            for m in -(l as i64)..=l as i64 {
                let i = (l * (l + 1)) as i64 + m;
                let bound = if m == 0 { 2e-3 } else { 1e-12 };
                assert!(
                    got[i as usize].abs() < bound,
                    "l {l} m {m}: {}",
                    got[i as usize]
                );
            }
        }
    }

    #[test]
    fn a_graded_sky_drawn_as_a_map_projects_to_its_exact_coefficients() {
        let pi = std::f64::consts::PI;
        let (zenith, horizon, ground) = (1.0, 0.4, 0.1);
        let radiance = |d: DVec3| {
            if d.z >= 0.0 {
                (horizon + (zenith - horizon) * d.z) / pi
            } else {
                ground / pi
            }
        };
        let want = sky(4, DVec3::Z, zenith, horizon, ground);
        let mut last = f64::INFINITY;
        for h in [32u32, 64, 128] {
            let got = project_equirect(4, 2 * h, h, &map(2 * h, h, radiance)).expect("valid");
            let err = max_diff(&got, &want);
            // Midpoint rule in θ: the error falls about four times per doubling.
            assert!(err < last / 3.0, "h {h}: {err} after {last}");
            last = err;
        }
        assert!(last < 2e-4, "{last}");
    }

    #[test]
    fn a_small_bright_patch_projects_to_the_basis_at_its_direction() {
        // One texel near the equator: its coefficients are its radiance times its solid angle
        // times the basis at its centre.
        let (w, h) = (64u32, 32u32);
        let mut m = vec![0.0f32; (w * h) as usize];
        let (i, j) = (10usize, 15usize);
        m[j * w as usize + i] = 3.0;
        let got = project_equirect(5, w, h, &m).expect("valid");
        let pi = std::f64::consts::PI;
        let (t0, t1) = (pi * j as f64 / 32.0, pi * (j + 1) as f64 / 32.0);
        let omega = 2.0 * pi / 64.0 * (t0.cos() - t1.cos());
        let (theta, phi) = (0.5 * (t0 + t1), 2.0 * pi / 64.0 * (i as f64 + 0.5));
        let d = DVec3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        );
        let want: Vec<f64> = eval(5, d).iter().map(|y| 3.0 * omega * y).collect();
        assert!(max_diff(&got, &want) < 1e-12);
    }

    #[test]
    fn bad_maps_are_refused_with_the_texel() {
        assert_eq!(
            project_equirect(4, 4, 2, &[0.0; 7]),
            Err(EnvironmentError::SizeMismatch {
                width: 4,
                height: 2,
                values: 7
            })
        );
        let mut m = vec![0.0f32; 8];
        m[6] = f32::NAN;
        match project_equirect(4, 4, 2, &m) {
            Err(EnvironmentError::BadRadiance { x: 2, y: 1, value }) => assert!(value.is_nan()),
            other => panic!("{other:?}"),
        }
        m[6] = -1.0;
        assert!(matches!(
            project_equirect(4, 4, 2, &m),
            Err(EnvironmentError::BadRadiance { x: 2, y: 1, .. })
        ));
        assert!(project_equirect(4, 0, 0, &[]).is_err());
    }
}
