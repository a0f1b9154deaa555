//! A frame's shadow plan: each shadower's light resolved, its frustum fitted and its casters culled.

use ermes::{AlphaMode, LightDesc, MAX_SHADOWERS};
use glam::DVec3;

use super::fit::LightFrustum;
use super::gpu::ShadowerGpu;
use crate::render::error::{RenderError, ShadowerFault};
use crate::render::uniforms::{LightSlot, light_slots};
use crate::scene::{BoundingSphere, Containment, Extracted};

/// The filter value of a shadower that shadows nothing this frame (`shaders/mesh.wgsl`).
const FILTER_NONE: u32 = 3;

/// One shadower's depth map to draw this frame.
#[derive(Debug, Clone)]
pub(crate) struct ShadowLayer {
    /// Its index among the frame's shadowers (the map slot and the instance bit).
    pub index: usize,
    pub map_size: u32,
    pub frustum: LightFrustum,
    /// `casters[i]`: drawable `i` is drawn into the map (in the subtree, not blended, inside the
    /// light's frustum).
    pub casters: Vec<bool>,
}

/// Fits every shadower of `ex` for a viewer at `eye` who sees the drawables marked in `visible`;
/// returns the layers to draw and the shader's view of every shadower (those with nothing to
/// shadow this frame are marked so that they leave their light alone).
pub(crate) fn plan_shadows(
    ex: &Extracted,
    visible: &[bool],
    eye: DVec3,
    max_size: u32,
) -> Result<(Vec<ShadowLayer>, [ShadowerGpu; MAX_SHADOWERS]), RenderError> {
    let mut gpu = [ShadowerGpu::default(); MAX_SHADOWERS];
    let mut layers = Vec::new();
    let slots = light_slots(&ex.lights);
    for (index, sh) in ex.shadowers.iter().enumerate().take(MAX_SHADOWERS) {
        let fault = |reason| RenderError::Shadower {
            shadower: sh.node,
            reason,
        };
        let light = sh.desc.light;
        let Some(li) = ex.lights.iter().position(|l| l.node == light) else {
            return Err(fault(ShadowerFault::MissingLight(light)));
        };
        match ex.lights[li].light {
            LightDesc::Ambient { .. } => return Err(fault(ShadowerFault::AmbientLight(light))),
            LightDesc::Point { .. } => return Err(fault(ShadowerFault::PointLight(light))),
            _ => {}
        }
        let Some(LightSlot::Light(slot)) = slots[li] else {
            return Err(fault(ShadowerFault::LightNotDrawn(light)));
        };
        if sh.desc.map_size > max_size {
            return Err(fault(ShadowerFault::MapTooLarge {
                size: sh.desc.map_size,
                max: max_size,
            }));
        }
        let bit = 1u8 << index;
        let mut receivers = Vec::new();
        let mut casters: Vec<(usize, BoundingSphere)> = Vec::new();
        for (i, d) in ex.drawables.iter().enumerate() {
            let Some(b) = d.bounds.filter(|_| d.shadowers & bit != 0) else {
                continue;
            };
            if visible.get(i).copied().unwrap_or(false) {
                receivers.push(b);
            }
            if !matches!(d.material_desc.alpha, AlphaMode::Blend) {
                casters.push((i, b));
            }
        }
        let spheres: Vec<BoundingSphere> = casters.iter().map(|c| c.1).collect();
        let light_desc = ex.lights[li].light;
        let Some(frustum) = LightFrustum::fit(&light_desc, &receivers, &spheres, sh.desc.map_size)
        else {
            gpu[index].mode = [slot as u32, FILTER_NONE, 0, 1];
            continue;
        };
        let mut mask = vec![false; ex.drawables.len()];
        for &(i, b) in &casters {
            mask[i] = frustum.culler.classify(ex.drawables[i].mesh, &b)? != Containment::Outside;
        }
        gpu[index] = ShadowerGpu::new(&sh.desc, slot, &frustum, eye);
        layers.push(ShadowLayer {
            index,
            map_size: sh.desc.map_size,
            frustum,
            casters: mask,
        });
    }
    Ok((layers, gpu))
}
