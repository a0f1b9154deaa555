//! The ALI calls of shadowers (seed D8): `ALI_SgShadower`, `ALI_SgShadowerBias`,
//! `ALI_SgShadowerGradient`, `ALI_SgShadowerCascades` and `ALI_SgShadowerWarp`, which fill a
//! UM_SG_SHADOWER node's [`ermes::ShadowerDesc`]; and of lighters (seed H6, H5): `ALI_SgLighter`,
//! `ALI_SgLighterSky`, `ALI_SgLighterEnvironment`, `ALI_SgLighterEnvironmentMap`,
//! `ALI_SgLighterBounces` and `ALI_SgLighterSubdivide`, which fill a UM_SG_LIGHTER node's
//! [`ermes::LighterDesc`]. Their signatures are in
//! [`crate::ali::ALI_FUNCTIONS`]; the ranges are those Specus validates.

use ermes::{
    BlurParams, GradientParams, LighterDesc, SgNodeDesc, ShSampling, ShTransfer, ShadowBias,
    ShadowFilter, ShadowWarp, ShadowerDesc,
};
use psaltria::Value;

use crate::ali::{AliCall, f, finite, u};

impl AliCall<'_> {
    fn shadower_desc(&mut self, handle: u32) -> Result<&mut ShadowerDesc, String> {
        match self.desc(handle)? {
            SgNodeDesc::Shadower(s) => Ok(s),
            other => Err(format!(
                "expected a shadower node, found a {:?} node",
                other.kind()
            )),
        }
    }

    /// `ALI_SgShadower(node, light, map_size, filter, radius)`.
    pub(crate) fn shadower(&mut self, a: &[Value]) -> Result<(), String> {
        let light = self.node(u(a, 1));
        if self.state.scene.owner(light).is_none() {
            return Err(format!("light {light} does not exist"));
        }
        let size = u(a, 2);
        if !(16..=8192).contains(&size) {
            return Err(format!("shadow map size {size} is not within 16..8192"));
        }
        let radius = u(a, 4);
        let filter = match u(a, 3) {
            0 => ShadowFilter::Simple,
            1 if radius <= 8 => ShadowFilter::Pcf { radius },
            1 => return Err(format!("PCF radius {radius} is not within 0..8")),
            2 => ShadowFilter::Gradient {
                params: GradientParams::default(),
                blur: BlurParams::default(),
            },
            k => {
                return Err(format!(
                    "shadow filter {k} is not one of UM_SG_SHADOW_SIMPLE..UM_SG_SHADOW_GRADIENT"
                ));
            }
        };
        let s = self.shadower_desc(u(a, 0))?;
        s.light = light;
        s.map_size = size;
        s.filter = filter;
        Ok(())
    }

    /// `ALI_SgShadowerBias(node, depth, slope, normal)`.
    pub(crate) fn shadower_bias(&mut self, a: &[Value]) -> Result<(), String> {
        let v = [f(a, 1), f(a, 2), f(a, 3)];
        finite(&v, "the shadow bias")?;
        if v.iter().any(|&x| x < 0.0) {
            return Err(format!("shadow biases {v:?} must not be negative"));
        }
        self.shadower_desc(u(a, 0))?.bias = ShadowBias {
            depth: v[0] as f32,
            slope: v[1] as f32,
            normal: v[2] as f32,
        };
        Ok(())
    }

    /// `ALI_SgShadowerGradient(node, clamp, scale_bias, fuzzy_width, sigma, taps, depth_aware)`.
    pub(crate) fn shadower_gradient(&mut self, a: &[Value]) -> Result<(), String> {
        let v = [f(a, 1), f(a, 2), f(a, 3), f(a, 4)];
        finite(&v, "the gradient parameters")?;
        let (clamp, scale_bias, fuzzy_width, sigma) =
            (v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32);
        if clamp < 0.0 || scale_bias < 0.0 || fuzzy_width <= 0.0 {
            return Err(format!(
                "gradient clamp {clamp} and scale bias {scale_bias} must be >= 0 and fuzzy width {fuzzy_width} > 0"
            ));
        }
        let taps = u(a, 5);
        if taps.is_multiple_of(2) || taps > 31 || sigma <= 0.0 {
            return Err(format!(
                "blur of {taps} taps and sigma {sigma}: taps must be odd, 1..31, and sigma > 0"
            ));
        }
        let depth_aware = match u(a, 6) {
            0 => false,
            1 => true,
            d => return Err(format!("depth_aware must be 0 or 1, got {d}")),
        };
        self.shadower_desc(u(a, 0))?.filter = ShadowFilter::Gradient {
            params: GradientParams {
                clamp,
                scale_bias,
                fuzzy_width,
            },
            blur: BlurParams {
                sigma,
                taps,
                depth_aware,
            },
        };
        Ok(())
    }

    /// `ALI_SgShadowerCascades(node, count)`.
    pub(crate) fn shadower_cascades(&mut self, a: &[Value]) -> Result<(), String> {
        let count = u(a, 1);
        if !(1..=ermes::MAX_SHADOWERS as u32).contains(&count) {
            return Err(format!("cascade count {count} is not within 1..4"));
        }
        self.shadower_desc(u(a, 0))?.cascades = count;
        Ok(())
    }

    /// `ALI_SgShadowerWarp(node, warp)`.
    pub(crate) fn shadower_warp(&mut self, a: &[Value]) -> Result<(), String> {
        let warp = match u(a, 1) {
            0 => ShadowWarp::Uniform,
            1 => ShadowWarp::Lispsm,
            k => {
                return Err(format!(
                    "shadow warp {k} is not UM_SG_SHADOW_UNIFORM (0) or UM_SG_SHADOW_LISPSM (1)"
                ));
            }
        };
        self.shadower_desc(u(a, 0))?.warp = warp;
        Ok(())
    }

    fn lighter_desc(&mut self, handle: u32) -> Result<&mut LighterDesc, String> {
        match self.desc(handle)? {
            SgNodeDesc::Lighter(l) => Ok(l),
            other => Err(format!(
                "expected a lighter node, found a {:?} node",
                other.kind()
            )),
        }
    }

    /// `ALI_SgLighter(node, order, samples, sampling, transfer)`.
    pub(crate) fn lighter(&mut self, a: &[Value]) -> Result<(), String> {
        let (order, samples) = (u(a, 1), u(a, 2));
        if !(1..=ermes::MAX_SH_ORDER).contains(&order) {
            return Err(format!("SH order {order} is not within 1..8"));
        }
        if !ermes::SH_SAMPLES.contains(&samples) {
            return Err(format!("SH sample count {samples} is not within 16..65536"));
        }
        let sampling = match u(a, 3) {
            0 => ShSampling::Jittered,
            1 => ShSampling::Hammersley,
            k => {
                return Err(format!(
                    "SH sampling {k} is not UM_SG_SH_JITTERED (0) or UM_SG_SH_HAMMERSLEY (1)"
                ));
            }
        };
        let transfer = match u(a, 4) {
            0 => ShTransfer::Unshadowed,
            1 => ShTransfer::Shadowed,
            k => {
                return Err(format!(
                    "SH transfer {k} is not UM_SG_SH_UNSHADOWED (0) or UM_SG_SH_SHADOWED (1)"
                ));
            }
        };
        let l = self.lighter_desc(u(a, 0))?;
        (l.order, l.samples, l.sampling, l.transfer) = (order, samples, sampling, transfer);
        Ok(())
    }

    /// `ALI_SgLighterSky(node, r, g, b)`.
    pub(crate) fn lighter_sky(&mut self, a: &[Value]) -> Result<(), String> {
        let v = [f(a, 1), f(a, 2), f(a, 3)];
        finite(&v, "the sky radiance")?;
        if v.iter().any(|&x| x < 0.0) {
            return Err(format!("sky radiance {v:?} must not be negative"));
        }
        let l = self.lighter_desc(u(a, 0))?;
        let c = v.map(|x| x as f32);
        (l.sky, l.horizon, l.ground) = (c, c, c);
        Ok(())
    }

    /// `ALI_SgLighterEnvironment(node, zenith rgb, horizon rgb, ground rgb)`.
    pub(crate) fn lighter_environment(&mut self, a: &[Value]) -> Result<(), String> {
        let v: [f64; 9] = std::array::from_fn(|i| f(a, i + 1));
        finite(&v, "the sky radiance")?;
        if v.iter().any(|&x| x < 0.0) {
            return Err(format!("sky radiance {v:?} must not be negative"));
        }
        let l = self.lighter_desc(u(a, 0))?;
        let c = |k: usize| [v[k], v[k + 1], v[k + 2]].map(|x| x as f32);
        (l.sky, l.horizon, l.ground) = (c(0), c(3), c(6));
        Ok(())
    }

    /// `ALI_SgLighterBounces(node, bounces)`.
    pub(crate) fn lighter_bounces(&mut self, a: &[Value]) -> Result<(), String> {
        let b = u(a, 1);
        if b > ermes::MAX_SH_BOUNCES {
            return Err(format!("SH bounces {b} is not within 0..4"));
        }
        self.lighter_desc(u(a, 0))?.bounces = b;
        Ok(())
    }

    /// `ALI_SgLighterSubdivide(node, max_edge)`.
    pub(crate) fn lighter_subdivide(&mut self, a: &[Value]) -> Result<(), String> {
        let e = f(a, 1);
        finite(&[e], "the longest edge")?;
        if e < 0.0 || e > f64::from(f32::MAX) {
            return Err(format!("longest edge {e} m must be >= 0"));
        }
        self.lighter_desc(u(a, 0))?.max_edge = e as f32;
        Ok(())
    }

    /// `ALI_SgLighterEnvironmentMap(node, scale)`.
    pub(crate) fn lighter_environment_map(&mut self, a: &[Value]) -> Result<(), String> {
        let scale = f(a, 1);
        finite(&[scale], "the environment map's scale")?;
        if scale < 0.0 || scale > f64::from(f32::MAX) {
            return Err(format!(
                "environment map scale {scale} must be >= 0 and within f32"
            ));
        }
        self.lighter_desc(u(a, 0))?.environment_scale = scale as f32;
        Ok(())
    }
}
