//! CPU mip-chain generation for RGBA8 textures: colour (sRGB-encoded) averaged in linear light, and
//! data maps (normal, occlusion: already linear) averaged as they are.

/// sRGB-encoded byte → linear [0, 1].
pub fn srgb_to_linear(c: u8) -> f32 {
    let c = f32::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// Linear [0, 1] → sRGB-encoded byte (rounded).
pub fn linear_to_srgb(l: f32) -> u8 {
    let l = l.clamp(0.0, 1.0);
    let c = if l <= 0.003_130_8 {
        l * 12.92
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    };
    (c * 255.0).round() as u8
}

/// One level down: a 2x2 box filter (odd edges clamp), colour averaged in linear light with
/// premultiplied alpha so transparent texels do not bleed their colour.
fn downsample(src: &[u8], w: u32, h: u32, srgb: bool) -> (Vec<u8>, u32, u32) {
    let decode = |b: u8| {
        if srgb {
            srgb_to_linear(b)
        } else {
            f32::from(b) / 255.0
        }
    };
    let encode = |l: f32| {
        if srgb {
            linear_to_srgb(l)
        } else {
            (l.clamp(0.0, 1.0) * 255.0).round() as u8
        }
    };
    let (nw, nh) = ((w / 2).max(1), (h / 2).max(1));
    let mut out = Vec::with_capacity((nw * nh * 4) as usize);
    let texel = |x: u32, y: u32| {
        let i = ((y.min(h - 1) * w + x.min(w - 1)) * 4) as usize;
        &src[i..i + 4]
    };
    for y in 0..nh {
        for x in 0..nw {
            let mut rgb = [0.0f32; 3];
            let mut a = 0.0f32;
            for (dx, dy) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
                let t = texel(2 * x + dx, 2 * y + dy);
                let ta = f32::from(t[3]) / 255.0;
                (0..3).for_each(|c| rgb[c] += decode(t[c]) * ta);
                a += ta;
            }
            for c in rgb {
                out.push(if a > 0.0 { encode(c / a) } else { 0 });
            }
            out.push((a / 4.0 * 255.0).round() as u8);
        }
    }
    (out, nw, nh)
}

/// The full mip chain of sRGB colour (`srgb`) or linear data, level 0 first, down to 1x1:
/// `(bytes, width, height)` per level.
pub fn mip_chain_encoded(
    rgba8: &[u8],
    width: u32,
    height: u32,
    srgb: bool,
) -> Vec<(Vec<u8>, u32, u32)> {
    let mut levels = vec![(rgba8.to_vec(), width, height)];
    while let Some((data, w, h)) = levels.last() {
        if *w == 1 && *h == 1 {
            break;
        }
        let next = downsample(data, *w, *h, srgb);
        levels.push(next);
    }
    levels
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_roundtrip_is_exact() {
        for b in 0..=255u8 {
            assert_eq!(linear_to_srgb(srgb_to_linear(b)), b);
        }
    }

    #[test]
    fn chain_reaches_one_by_one_and_keeps_uniform_colour() {
        let data: Vec<u8> = [200u8, 100, 50, 255].repeat(5 * 3);
        let chain = mip_chain_encoded(&data, 5, 3, true);
        assert_eq!(chain.len(), 3); // 5x3, 2x1, 1x1
        assert_eq!((chain[2].1, chain[2].2), (1, 1));
        for (bytes, w, h) in &chain {
            assert_eq!(bytes.len() as u32, w * h * 4);
            assert_eq!(&bytes[..4], &[200, 100, 50, 255]);
        }
    }
}
