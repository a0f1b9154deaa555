//! The seed's texture environment (G5, G6, listing A.1): how textures combine with each other and
//! with `Ill`, the lit (or vertex) colour, as exact equations on straight RGBA in `[0, 1]`.
//!
//! - One texture: the apply mode ([`ApplyMode`]) combines it with `Ill` —
//!   Replace `T`; Modulate `T·Ill`; Hard Add `saturate(T + Ill)`; Soft Add `(1 − Ill)·T + Ill`;
//!   Decal `(1 − T.a)·Ill + T.a·T`.
//! - Two textures: first the textures combine ([`TextureCombine`]: Modulate `T0·T1`, Hard Add
//!   `saturate(T0 + T1)`, Soft Add `(1 − T0)·T1 + T0`, Decal `(1 − T1.a)·T0 + T1.a·T1`), then the
//!   result combines with `Ill` by the apply mode: 4 × 4 = 16 combinations (plus Replace).
//! - Three to eight textures: everything modulates, `T0·T1·…·Tn·Ill`.
//!
//! Every equation acts on all four channels, as the seed's pixel shaders do on `float4`. The
//! renderer's shader implements the same equations; these are the CPU reference it is tested against.

use crate::scene::{ApplyMode, TextureCombine};

type Rgba = [f32; 4];

fn map2(a: Rgba, b: Rgba, f: impl Fn(f32, f32) -> f32) -> Rgba {
    [f(a[0], b[0]), f(a[1], b[1]), f(a[2], b[2]), f(a[3], b[3])]
}

/// Two texture layers combined.
pub fn combine(mode: TextureCombine, t0: Rgba, t1: Rgba) -> Rgba {
    match mode {
        TextureCombine::Modulate => map2(t0, t1, |a, b| a * b),
        TextureCombine::HardAdd => map2(t0, t1, |a, b| (a + b).clamp(0.0, 1.0)),
        TextureCombine::SoftAdd => map2(t0, t1, |a, b| (1.0 - a) * b + a),
        TextureCombine::Decal => {
            let k = t1[3];
            map2(t0, t1, |a, b| (1.0 - k) * a + k * b)
        }
    }
}

/// A texture colour `t` applied to `ill` by `mode`.
pub fn apply(mode: ApplyMode, t: Rgba, ill: Rgba) -> Rgba {
    match mode {
        ApplyMode::Replace => t,
        ApplyMode::Modulate => map2(t, ill, |a, b| a * b),
        ApplyMode::HardAdd => map2(t, ill, |a, b| (a + b).clamp(0.0, 1.0)),
        ApplyMode::SoftAdd => map2(t, ill, |a, b| (1.0 - b) * a + b),
        ApplyMode::Decal => {
            let k = t[3];
            map2(t, ill, |a, b| (1.0 - k) * b + k * a)
        }
    }
}

/// The colour of a surface with texture `layers` (texels, in order) under `mode` and `combine`,
/// lit (or vertex-coloured) `ill`. No layers: `ill` itself.
pub fn shade(mode: ApplyMode, combine_mode: TextureCombine, layers: &[Rgba], ill: Rgba) -> Rgba {
    match layers {
        [] => ill,
        [t] => apply(mode, *t, ill),
        [t0, t1] => apply(mode, combine(combine_mode, *t0, *t1), ill),
        many => {
            let t = many
                .iter()
                .fold([1.0; 4], |acc, t| map2(acc, *t, |a, b| a * b));
            map2(t, ill, |a, b| a * b)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equations_at_the_corners_of_the_cube() {
        let black = [0.0, 0.0, 0.0, 0.0];
        let white = [1.0; 4];
        let half = [0.5; 4];
        // Modulate by white and Hard Add of black are identities; Soft Add of white saturates.
        for t in [black, half, white] {
            assert_eq!(combine(TextureCombine::Modulate, t, white), t);
            assert_eq!(combine(TextureCombine::HardAdd, t, black), t);
            assert_eq!(combine(TextureCombine::SoftAdd, t, white), white);
            assert_eq!(apply(ApplyMode::Modulate, t, white), t);
            assert_eq!(apply(ApplyMode::Replace, t, half), t);
        }
        // Decal: an opaque layer covers, a transparent one shows what is below.
        let red = [1.0, 0.0, 0.0, 1.0];
        let clear_blue = [0.0, 0.0, 1.0, 0.0];
        assert_eq!(combine(TextureCombine::Decal, half, red), red);
        assert_eq!(combine(TextureCombine::Decal, half, clear_blue), half);
        assert_eq!(apply(ApplyMode::Decal, clear_blue, half), half);
        assert_eq!(combine(TextureCombine::HardAdd, half, [0.75; 4]), white);
    }

    #[test]
    fn cascade_order_and_many_layers() {
        let t0 = [0.2, 0.4, 0.6, 1.0];
        let t1 = [0.5, 0.5, 0.5, 0.5];
        let ill = [0.8, 0.6, 0.4, 1.0];
        // Textures first, then light: (T0 + T1) saturated, then modulated by Ill.
        let c = shade(ApplyMode::Modulate, TextureCombine::HardAdd, &[t0, t1], ill);
        let want = [0.7 * 0.8, 0.9 * 0.6, 1.0 * 0.4, 1.0];
        for (a, b) in c.iter().zip(want) {
            assert!((a - b).abs() < 1e-6, "{c:?}");
        }
        // From the third layer on: modulate only, whatever the modes say.
        let three = shade(
            ApplyMode::HardAdd,
            TextureCombine::Decal,
            &[t0, t1, t1],
            ill,
        );
        let want = [0.2 * 0.25 * 0.8, 0.4 * 0.25 * 0.6, 0.6 * 0.25 * 0.4, 0.25];
        for (a, b) in three.iter().zip(want) {
            assert!((a - b).abs() < 1e-6, "{three:?}");
        }
        assert_eq!(
            shade(ApplyMode::Decal, TextureCombine::Decal, &[], ill),
            ill
        );
    }
}
