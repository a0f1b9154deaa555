//! Sample directions for Monte Carlo projection over the sphere (uniform density `1/4π`): the
//! seed's jittered strata, or a Hammersley set shifted by a random offset (Cranley–Patterson
//! rotation), from a seed so that the same seed gives the same samples.

use glam::DVec3;

/// How sample directions are placed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sampling {
    /// `k x k` strata of the unit square (`k = ⌊√n⌋`, so `k²` samples), one random point in each
    /// (seed H2).
    Jittered,
    /// The first `n` points of the Hammersley set `(i + ½)/n`, radical inverse of `i` in base 2,
    /// shifted by one random offset modulo 1.
    Hammersley,
    /// Independent uniform points (the reference the others are measured against).
    Uniform,
}

/// A sample: its direction and the basis values there are computed by the caller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub dir: DVec3,
    /// The point of the unit square it came from.
    pub uv: [f64; 2],
}

/// A small deterministic generator (SplitMix64).
struct SplitMix(u64);

impl SplitMix {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The radical inverse of `i` in base 2.
fn radical_inverse(i: u32) -> f64 {
    f64::from(i.reverse_bits()) / 4_294_967_296.0
}

/// The unit square to the sphere, area-preserving: `z = 1 - 2u`, `φ = 2πv`.
fn to_sphere(u: f64, v: f64) -> DVec3 {
    let z = 1.0 - 2.0 * u;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let phi = std::f64::consts::TAU * v;
    DVec3::new(r * phi.cos(), r * phi.sin(), z)
}

/// About `n` samples placed as `sampling` says (exactly `n`, but `⌊√n⌋²` for jittered strata).
pub fn samples(sampling: Sampling, n: usize, seed: u64) -> Vec<Sample> {
    let mut rng = SplitMix(seed ^ 0x5348_5f73_616d_706c);
    let make = |u: f64, v: f64| Sample {
        dir: to_sphere(u, v),
        uv: [u, v],
    };
    match sampling {
        Sampling::Jittered => {
            let k = (n as f64).sqrt().floor() as usize;
            let mut out = Vec::with_capacity(k * k);
            for a in 0..k {
                for b in 0..k {
                    let u = (a as f64 + rng.next()) / k as f64;
                    let v = (b as f64 + rng.next()) / k as f64;
                    out.push(make(u, v));
                }
            }
            out
        }
        Sampling::Hammersley => {
            let (du, dv) = (rng.next(), rng.next());
            (0..n)
                .map(|i| {
                    let u = ((i as f64 + 0.5) / n as f64 + du).fract();
                    let v = (radical_inverse(i as u32) + dv).fract();
                    make(u, v)
                })
                .collect()
        }
        Sampling::Uniform => (0..n).map(|_| make(rng.next(), rng.next())).collect(),
    }
}
