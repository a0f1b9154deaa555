//! The shader's view of a shadower (`shaders/mesh.wgsl`: `Shadower`) and the blur weights.

use bytemuck::{Pod, Zeroable};
use ermes::{BlurParams, ShadowFilter, ShadowerDesc};
use glam::DVec3;

use super::fit::{LightFrustum, LightProjection};

/// One shadower in the frame uniforms (layout checked against the WGSL in the tests).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default, Pod, Zeroable)]
pub(crate) struct ShadowerGpu {
    /// Camera-relative world → the light's clip space (depth 0 near .. 1 far).
    pub clip: [[f32; 4]; 4],
    /// x: light slot; y: filter (0 simple, 1 PCF, 2 gradient); z: PCF radius; w: map size.
    pub mode: [u32; 4],
    /// x: depth bias (m), y: slope bias (texels), z: normal bias (texels), w: texel size.
    pub bias: [f32; 4],
    /// xyz: unit direction the light travels; w: the projection ([`PROJECTION_ORTHOGRAPHIC`],
    /// [`PROJECTION_PERSPECTIVE`], [`PROJECTION_WARPED`]).
    pub light: [f32; 4],
    /// xyz: camera-relative light position (perspective); w: warped, the texel size along the
    /// warp's axis per metre² of `w`.
    pub position: [f32; 4],
    /// x: gradient clamp, y: scale bias, z: fuzzy width; w: near (m), or for a warped map the
    /// metres along the light per unit of depth and of `w`.
    pub gradient: [f32; 4],
    /// x: far (m); y, z: the camera-axis distances between which this map applies (a cascade's
    /// slice; 0 and f32::MAX otherwise); w: a cube's `1 / tan(half angle)` of its faces.
    pub range: [f32; 4],
}

/// `ShadowerGpu::light[3]`: an orthographic map (a sun's uniform map or cascade).
pub(crate) const PROJECTION_ORTHOGRAPHIC: f32 = 0.0;
/// A perspective map (a spot light's).
pub(crate) const PROJECTION_PERSPECTIVE: f32 = 1.0;
/// A sun's LiSPSM map (`shaders/mesh.wgsl`: texel size and metres scale with the clip `w`).
pub(crate) const PROJECTION_WARPED: f32 = 2.0;
/// A point light's cube of six faces in a 3x2 atlas (`range[3]`: the faces' `1 / tan(half angle)`).
pub(crate) const PROJECTION_CUBE: f32 = 3.0;

impl ShadowerGpu {
    /// The shadower `desc` lighting slot `slot` through `frustum`, seen from `eye`.
    pub fn new(desc: &ShadowerDesc, slot: usize, frustum: &LightFrustum, eye: DVec3) -> Self {
        let (filter, radius, g) = match desc.filter {
            ShadowFilter::Simple => (0, 0, [0.0; 3]),
            ShadowFilter::Pcf { radius } => (1, radius, [0.0; 3]),
            ShadowFilter::Gradient { params, .. } => {
                (2, 0, [params.clamp, params.scale_bias, params.fuzzy_width])
            }
        };
        let mut cube = 0.0;
        let (projection, texel_y, near) = match frustum.projection {
            LightProjection::Orthographic { .. } => (PROJECTION_ORTHOGRAPHIC, 0.0, frustum.near),
            LightProjection::Perspective { .. } => (PROJECTION_PERSPECTIVE, 0.0, frustum.near),
            LightProjection::CubeFace { half_angle } => {
                cube = 1.0 / half_angle.tan();
                (PROJECTION_CUBE, 0.0, frustum.near)
            }
            LightProjection::Warped {
                texel_y,
                metres_per_depth,
                ..
            } => (PROJECTION_WARPED, texel_y, metres_per_depth),
        };
        let d = frustum.forward.as_vec3();
        let p = (frustum.origin - eye).as_vec3();
        ShadowerGpu {
            clip: frustum.clip_from_relative(eye).as_mat4().to_cols_array_2d(),
            mode: [slot as u32, filter, radius, desc.map_size],
            bias: [
                desc.bias.depth,
                desc.bias.slope,
                desc.bias.normal,
                frustum.texel as f32,
            ],
            light: [d.x, d.y, d.z, projection],
            position: [p.x, p.y, p.z, texel_y as f32],
            gradient: [g[0], g[1], g[2], near as f32],
            range: [frustum.far as f32, 0.0, f32::MAX, cube as f32],
        }
    }
}

/// The blur's weights of one channel: `taps` (odd, at most 31) samples of a Gaussian of standard
/// deviation `sigma` texels at offsets `-(taps/2)..=taps/2`, normalised to sum 1; entry `k` of the
/// result is the weight at offset `k - 15` (zero outside the taps).
pub(crate) fn gaussian_weights(b: &BlurParams) -> [f32; 31] {
    let mut w = [0.0f32; 31];
    let half = (b.taps.min(31) / 2) as i32;
    let sigma = f64::from(b.sigma.max(1e-3));
    let mut sum = 0.0;
    for k in -half..=half {
        let x = f64::from(k);
        let v = (-x * x / (2.0 * sigma * sigma)).exp();
        w[(k + 15) as usize] = v as f32;
        sum += v;
    }
    for v in &mut w {
        *v = (f64::from(*v) / sum) as f32;
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gaussian_weights_are_normalised_symmetric_and_bell_shaped() {
        for (sigma, taps) in [(2.5, 15), (0.5, 3), (8.0, 31), (1.0, 1)] {
            let w = gaussian_weights(&BlurParams {
                sigma,
                taps,
                depth_aware: false,
            });
            let sum: f32 = w.iter().sum();
            assert!((sum - 1.0).abs() < 1e-5, "{sigma} {taps}: {sum}");
            let half = (taps / 2) as usize;
            for k in 0..31usize {
                assert_eq!(w[k], w[30 - k]);
                assert_eq!(w[k] > 0.0, k.abs_diff(15) <= half, "{sigma} {taps} {k}");
                if k < 15 {
                    assert!(w[k] <= w[k + 1], "falls off from the centre");
                }
            }
            // The ratio of neighbours is the Gaussian's.
            if taps >= 3 {
                let r = f64::from(w[16] / w[15]);
                let expect = (-1.0 / (2.0 * f64::from(sigma).powi(2))).exp();
                assert!((r - expect).abs() < 1e-5, "{r} vs {expect}");
            }
        }
    }
}
