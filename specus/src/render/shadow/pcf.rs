//! The placement of the PCF filter's bilinear comparisons (`shaders/mesh.wgsl`, `SHADOW_PCF`),
//! stated once in Rust so that its exactness can be tested.
//!
//! A PCF kernel of radius `r` is the mean of (2r+1)² hardware bilinear comparisons one texel apart
//! around the point. Per axis those weigh the 2r+2 texels from `j0 - r` (`j0` the texel whose
//! centre is just below the point, `f` the point's fraction past it) by `1 - f, 1, ..., 1, f`;
//! a single bilinear comparison placed inside each pair of those texels, at the fraction
//! `b / (a + b)` of the pair's weights `(a, b)` and weighed by `a + b`, reads the pair exactly. So
//! the shader takes (r+1)² comparisons instead of (2r+1)² (4 for the default 3x3 instead of 9).

/// The comparisons along one axis of a kernel of radius `r` at texel-space position `pos` (texel
/// centres at `k + 0.5`): each one's weight and texel-space position. The shader's loops compute
/// the same values.
#[cfg(test)]
pub(crate) fn pcf_axis_taps(pos: f64, r: u32) -> Vec<(f64, f64)> {
    let p = pos - 0.5;
    let j0 = p.floor();
    let f = p - j0;
    (0..=r)
        .map(|t| {
            let b = if t == r { f } else { 1.0 };
            let w = if t == 0 { 1.0 - f } else { 1.0 } + b;
            (w, j0 + f64::from(2 * t) - f64::from(r) + 0.5 + b / w)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::pcf_axis_taps;

    /// A comparison map of `n`² texels: lit (1) where the map's depth is beyond the point's.
    fn map(n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed | 1;
        (0..n * n)
            .map(|_| {
                s ^= s << 13;
                s ^= s >> 7;
                s ^= s << 17;
                f64::from(u8::from(!s.is_multiple_of(3)))
            })
            .collect()
    }

    /// The hardware's bilinear comparison: the four nearest texels' results blended.
    fn bilinear(m: &[f64], n: usize, x: f64, y: f64) -> f64 {
        let (x, y) = (x - 0.5, y - 0.5);
        let (i, j) = (x.floor(), y.floor());
        let (fx, fy) = (x - i, y - j);
        let at = |a: f64, b: f64| {
            let c = |v: f64| (v.max(0.0) as usize).min(n - 1);
            m[c(b) * n + c(a)]
        };
        (1.0 - fx) * (1.0 - fy) * at(i, j)
            + fx * (1.0 - fy) * at(i + 1.0, j)
            + (1.0 - fx) * fy * at(i, j + 1.0)
            + fx * fy * at(i + 1.0, j + 1.0)
    }

    #[test]
    fn the_fewer_comparisons_equal_the_full_kernel() {
        let n = 16;
        let m = map(n, 0x5eed);
        let mut s = 0x1234_5678_u64;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for r in 0..4u32 {
            for _ in 0..2000 {
                let (x, y) = (3.5 + 9.0 * next(), 3.5 + 9.0 * next());
                let k = f64::from(2 * r + 1);
                let ri = r as i32;
                let full: f64 = (-ri..=ri)
                    .flat_map(|dy| (-ri..=ri).map(move |dx| (dx, dy)))
                    .map(|(dx, dy)| bilinear(&m, n, x + f64::from(dx), y + f64::from(dy)))
                    .sum::<f64>()
                    / (k * k);
                let (tx, ty) = (pcf_axis_taps(x, r), pcf_axis_taps(y, r));
                assert_eq!(tx.len(), r as usize + 1);
                let fewer: f64 = ty
                    .iter()
                    .flat_map(|&(wy, py)| tx.iter().map(move |&(wx, px)| (wx * wy, px, py)))
                    .map(|(w, px, py)| w * bilinear(&m, n, px, py))
                    .sum::<f64>()
                    / (k * k);
                assert!(
                    (full - fewer).abs() < 1e-12,
                    "r {r} at ({x}, {y}): {full} vs {fewer}"
                );
            }
        }
    }
}
