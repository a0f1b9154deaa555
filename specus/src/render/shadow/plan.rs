//! A frame's shadow plan: each shadower's light resolved, its frustum fitted and its casters culled.

use ermes::{AlphaMode, LightDesc, MAX_SHADOWERS};
use glam::DVec3;

use super::fit::{LightFrustum, cascade_splits, fit_cascade, slice_sphere};
use super::gpu::ShadowerGpu;
use crate::render::error::{RenderError, ShadowerFault};
use crate::render::uniforms::{LightSlot, light_slots};
use crate::scene::{BoundingSphere, Containment, Extracted, ExtractedCamera};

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

/// Fits every shadower of `ex` for viewer `cam` (output aspect `aspect`) who sees the drawables
/// marked in `visible`; returns the layers to draw and the shader's view of every shadower (those
/// with nothing to shadow this frame are marked so that they leave their light alone).
pub(crate) fn plan_shadows(
    ex: &Extracted,
    visible: &[bool],
    (cam, aspect): (&ExtractedCamera, f64),
    max_size: u32,
) -> Result<(Vec<ShadowLayer>, [ShadowerGpu; MAX_SHADOWERS]), RenderError> {
    let eye = cam.eye;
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
        let cascades = ex.shadowers.iter().filter(|s| s.node == sh.node).count() as u32;
        let (fitted, split) = match light_desc {
            LightDesc::Directional { direction, .. } if cascades > 1 && !receivers.is_empty() => {
                // Cascades: the view frustum from the near plane to the farthest visible receiver.
                let forward = (cam.target - cam.eye).normalize();
                let near = f64::from(cam.near);
                let far = receivers
                    .iter()
                    .map(|b| (b.center - eye).dot(forward) + b.radius)
                    .fold(near * 1.01, f64::max)
                    .min(f64::from(cam.far));
                let z = cascade_splits(near, far, cascades);
                let k = sh.cascade as usize;
                let slice = slice_sphere(cam, aspect, z[k], z[k + 1]);
                let dir = DVec3::from(direction.map(f64::from));
                let f = fit_cascade(dir, slice, &spheres, sh.desc.map_size);
                (f, Some((z[k], z[k + 1])))
            }
            // A spot light (or a sun without receivers) has one map: its other cascades rest.
            _ if sh.cascade > 0 => (None, None),
            _ => (
                LightFrustum::fit(&light_desc, &receivers, &spheres, sh.desc.map_size),
                None,
            ),
        };
        let Some(frustum) = fitted else {
            gpu[index].mode = [slot as u32, FILTER_NONE, 0, 1];
            continue;
        };
        let mut mask = vec![false; ex.drawables.len()];
        for &(i, b) in &casters {
            mask[i] = frustum.culler.classify(ex.drawables[i].mesh, &b)? != Containment::Outside;
        }
        gpu[index] = ShadowerGpu::new(&sh.desc, slot, &frustum, eye);
        if let Some((from, to)) = split {
            gpu[index].range[1] = from as f32;
            gpu[index].range[2] = to as f32;
        }
        layers.push(ShadowLayer {
            index,
            map_size: sh.desc.map_size,
            frustum,
            casters: mask,
        });
    }
    Ok((layers, gpu))
}
