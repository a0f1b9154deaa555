//! Rotation of SH coefficients: for a rotation `R` of directions, the block-diagonal matrix `M(R)`
//! with `Y(R ω) = M(R) Y(ω)` band by band, so that the coefficients of `f(R⁻¹ ω)` are `M(R) c`.
//!
//! Band 1 is `R` itself in the basis order `(y, z, x)`; band `l` follows from bands `l - 1` and 1
//! by the recurrence of Ivanic and Ruedenberg ("Rotation matrices for real spherical harmonics.
//! Direct determination by recursion", J. Phys. Chem. 100, 1996; the errata of J. Phys. Chem. A 102,
//! 1998 fix the `P` terms at `|n| = l`). Each entry is a sum of at most six products of entries of
//! the two smaller bands, so a band costs O(l²) and the error grows slowly with `l` (tested: `M Mᵀ`
//! within 1e-12 of the identity in f64 to `l = 20`). Built in f64 and applied in f32, as the GPU
//! would, a unit coefficient vector's entries are off by at most 2.4e-8 to `l = 20` (measured; the
//! test allows 1e-7).

use glam::{DMat3, DVec3};

/// The rotation matrices of bands `0..order` (band `l` row-major, `(2l+1)²` entries).
#[derive(Debug, Clone, PartialEq)]
pub struct Rotation {
    bands: Vec<Vec<f64>>,
}

impl Rotation {
    /// `M(R)` for bands `0..order`. `r` should be a rotation (orthonormal, determinant 1); it is
    /// used as given.
    pub fn new(r: DMat3, order: usize) -> Rotation {
        let mut bands: Vec<Vec<f64>> = Vec::with_capacity(order);
        if order > 0 {
            bands.push(vec![1.0]);
        }
        if order > 1 {
            // Rows and columns in the order m = -1, 0, 1, i.e. y, z, x.
            let axis = [1, 2, 0];
            let mut b1 = vec![0.0; 9];
            for (i, &a) in axis.iter().enumerate() {
                for (j, &b) in axis.iter().enumerate() {
                    b1[i * 3 + j] = r.col(b)[a];
                }
            }
            bands.push(b1);
        }
        for l in 2..order {
            let next = band(&bands[1], &bands[l - 1], l);
            bands.push(next);
        }
        Rotation { bands }
    }

    /// The rotation by `angle` radians about `axis` (normalised here).
    pub fn about(axis: DVec3, angle: f64, order: usize) -> Rotation {
        Rotation::new(DMat3::from_axis_angle(axis.normalize(), angle), order)
    }

    pub fn order(&self) -> usize {
        self.bands.len()
    }

    /// Band `l`'s matrix, row-major.
    pub fn band(&self, l: usize) -> &[f64] {
        &self.bands[l]
    }

    /// Rotates the coefficients in place (the bands `coefficients` holds, up to the order).
    pub fn apply(&self, coefficients: &mut [f64]) {
        let mut tmp = Vec::new();
        for (l, m) in self.bands.iter().enumerate() {
            let (start, n) = (l * l, 2 * l + 1);
            let Some(c) = coefficients.get_mut(start..start + n) else {
                return;
            };
            tmp.clear();
            tmp.extend((0..n).map(|i| (0..n).map(|j| m[i * n + j] * c[j]).sum::<f64>()));
            c.copy_from_slice(&tmp);
        }
    }
}

/// Entry `(m, n)` of a band-`l` matrix stored row-major, `m, n` in `-l..=l`.
fn at(band: &[f64], l: isize, m: isize, n: isize) -> f64 {
    let size = 2 * l + 1;
    band[((m + l) * size + (n + l)) as usize]
}

/// The `P` function of Ivanic and Ruedenberg (with the errata): from band 1 (`r1`) and band
/// `l - 1` (`prev`).
fn p(r1: &[f64], prev: &[f64], i: isize, l: isize, a: isize, b: isize) -> f64 {
    let q = l - 1;
    if b == l {
        at(r1, 1, i, 1) * at(prev, q, a, q) - at(r1, 1, i, -1) * at(prev, q, a, -q)
    } else if b == -l {
        at(r1, 1, i, 1) * at(prev, q, a, -q) + at(r1, 1, i, -1) * at(prev, q, a, q)
    } else {
        at(r1, 1, i, 0) * at(prev, q, a, b)
    }
}

/// Band `l`'s matrix from band 1 and band `l - 1`.
fn band(r1: &[f64], prev: &[f64], l: usize) -> Vec<f64> {
    let l = l as isize;
    let size = (2 * l + 1) as usize;
    let mut out = vec![0.0; size * size];
    let delta = |a: isize, b: isize| if a == b { 1.0 } else { 0.0 };
    for m in -l..=l {
        for n in -l..=l {
            let d0 = delta(m, 0);
            let denom = if n.abs() < l {
                ((l + n) * (l - n)) as f64
            } else {
                ((2 * l) * (2 * l - 1)) as f64
            };
            let am = m.abs();
            let u = (((l + m) * (l - m)) as f64 / denom).sqrt();
            let v = 0.5
                * ((1.0 + d0) * ((l + am - 1) * (l + am)) as f64 / denom).sqrt()
                * (1.0 - 2.0 * d0);
            let w = -0.5 * (((l - am - 1) * (l - am)) as f64 / denom).max(0.0).sqrt() * (1.0 - d0);
            let mut value = 0.0;
            if u != 0.0 {
                value += u * p(r1, prev, 0, l, m, n);
            }
            if v != 0.0 {
                let vv = if m == 0 {
                    p(r1, prev, 1, l, 1, n) + p(r1, prev, -1, l, -1, n)
                } else if m > 0 {
                    p(r1, prev, 1, l, m - 1, n) * (1.0 + delta(m, 1)).sqrt()
                        - p(r1, prev, -1, l, -m + 1, n) * (1.0 - delta(m, 1))
                } else {
                    p(r1, prev, 1, l, m + 1, n) * (1.0 - delta(m, -1))
                        + p(r1, prev, -1, l, -m - 1, n) * (1.0 + delta(m, -1)).sqrt()
                };
                value += v * vv;
            }
            if w != 0.0 {
                let ww = if m > 0 {
                    p(r1, prev, 1, l, m + 1, n) + p(r1, prev, -1, l, -m - 1, n)
                } else {
                    p(r1, prev, 1, l, m - 1, n) - p(r1, prev, -1, l, -m + 1, n)
                };
                value += w * ww;
            }
            out[((m + l) as usize) * size + (n + l) as usize] = value;
        }
    }
    out
}
