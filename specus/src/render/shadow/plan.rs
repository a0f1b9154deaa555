//! A frame's shadow plan: each shadower's light resolved, its frustum fitted and its casters culled.

use ermes::{AlphaMode, LightDesc, MAX_SHADOWERS, ShadowWarp};
use glam::DVec3;

use super::cube::{SINGLE_MAP_HALF_ANGLE, atlas_extent, fit_cube, guard_texels, receivers_axis};
use super::fit::{
    LightFrustum, cascade_splits, fit_cascade, fit_orthographic, fit_perspective, slice_sphere,
};
use super::gpu::ShadowerGpu;
use super::lispsm::fit_lispsm;
use crate::render::error::{RenderError, ShadowerFault};
use crate::render::uniforms::{LightSlot, light_slots};
use crate::scene::{BoundingSphere, Containment, Extracted, ExtractedCamera};

/// The filter value of a shadower that shadows nothing this frame (`shaders/mesh.wgsl`).
const FILTER_NONE: u32 = 3;

/// One shadower's depth map (or one face of a point light's cube) to draw this frame.
#[derive(Debug, Clone)]
pub(crate) struct ShadowLayer {
    /// Its index among the frame's shadowers (the map slot and the instance bit).
    pub index: usize,
    pub map_size: u32,
    /// A point light's cube face (0..6, [`super::cube::FACES`]), drawn into its cell of the atlas.
    pub face: Option<u8>,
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
        if let LightDesc::Ambient { .. } = ex.lights[li].light {
            return Err(fault(ShadowerFault::AmbientLight(light)));
        }
        let point = matches!(ex.lights[li].light, LightDesc::Point { .. });
        let Some(LightSlot::Light(slot)) = slots[li] else {
            return Err(fault(ShadowerFault::LightNotDrawn(light)));
        };
        let size = sh.desc.map_size;
        if point && atlas_extent(size).0 > max_size {
            return Err(fault(ShadowerFault::CubeTooLarge {
                size,
                max: max_size,
            }));
        }
        if size > max_size {
            return Err(fault(ShadowerFault::MapTooLarge {
                size,
                max: max_size,
            }));
        }
        let bit = 1u8 << index;
        let mut receivers = Vec::new();
        let mut casters: Vec<(usize, BoundingSphere)> = Vec::new();
        for (i, d) in ex.drawables.iter().enumerate() {
            let Some(b) = d.bounds.filter(|_| d.shown && d.shadowers & bit != 0) else {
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
        let warp = sh.desc.warp == ShadowWarp::Lispsm;
        if warp && !matches!(light_desc, LightDesc::Directional { .. }) {
            return Err(fault(ShadowerFault::WarpNeedsSun(light)));
        }
        let (fitted, split): (Vec<(Option<u8>, LightFrustum)>, _) = match light_desc {
            LightDesc::Directional { direction, .. } if cascades > 1 && !receivers.is_empty() => {
                // Cascades: the view frustum from the near plane to the farthest visible receiver.
                let far = receivers_far(cam, &receivers);
                let z = cascade_splits(f64::from(cam.near), far, cascades);
                let k = sh.cascade as usize;
                let slice = slice_sphere(cam, aspect, z[k], z[k + 1]);
                let dir = DVec3::from(direction.map(f64::from));
                let f = fit_cascade(dir, slice, &spheres, size);
                (unfaced(f), Some((z[k], z[k + 1])))
            }
            LightDesc::Directional { direction, .. } if warp => {
                let dir = DVec3::from(direction.map(f64::from));
                let far = receivers_far(cam, &receivers);
                let warped = fit_lispsm(
                    dir,
                    (cam, aspect, far),
                    &receivers,
                    &spheres,
                    sh.desc.map_size,
                );
                // Looking along the light, the warp gains nothing: the uniform map.
                let f = warped.unwrap_or_else(|()| {
                    let dir = dir.try_normalize()?;
                    fit_orthographic(dir, &receivers, &spheres, size)
                });
                (unfaced(f), None)
            }
            // A spot or point light (or a sun without receivers) has one map: its other cascades
            // rest.
            _ if sh.cascade > 0 => (Vec::new(), None),
            LightDesc::Point { position, .. } => {
                let position = DVec3::from(position);
                match receivers_axis(position, &receivers) {
                    // What it lights lies in one direction: one perspective map aimed there.
                    Some(axis) if !spheres.is_empty() => {
                        let f = fit_perspective(
                            position,
                            axis,
                            SINGLE_MAP_HALF_ANGLE,
                            &receivers,
                            &spheres,
                            size,
                        );
                        (unfaced(f), None)
                    }
                    _ => {
                        let guard = guard_texels(&sh.desc.filter, size);
                        let faces = fit_cube(position, &receivers, &spheres, (size, guard));
                        (faces.into_iter().map(|(k, f)| (Some(k), f)).collect(), None)
                    }
                }
            }
            _ => (
                unfaced(LightFrustum::fit(&light_desc, &receivers, &spheres, size)),
                None,
            ),
        };
        let Some((_, first)) = fitted.first() else {
            gpu[index].mode = [slot as u32, FILTER_NONE, 0, 1];
            continue;
        };
        gpu[index] = ShadowerGpu::new(&sh.desc, slot, first, eye);
        if let Some((from, to)) = split {
            gpu[index].range[1] = from as f32;
            gpu[index].range[2] = to as f32;
        }
        for (face, frustum) in fitted {
            let mut mask = vec![false; ex.drawables.len()];
            for &(i, b) in &casters {
                mask[i] =
                    frustum.culler.classify(ex.drawables[i].mesh, &b)? != Containment::Outside;
            }
            layers.push(ShadowLayer {
                index,
                map_size: size,
                face,
                frustum,
                casters: mask,
            });
        }
    }
    Ok((layers, gpu))
}

impl ShadowLayer {
    /// The size of the slot's depth texture: the map, or a cube's 3x2 atlas of faces.
    pub fn extent(&self) -> (u32, u32) {
        match self.face {
            Some(_) => atlas_extent(self.map_size),
            None => (self.map_size, self.map_size),
        }
    }

    /// Where in the texture this layer draws: `(x, y, side)` in texels.
    pub fn viewport(&self) -> (u32, u32, u32) {
        let s = self.map_size;
        match self.face {
            Some(k) => (u32::from(k % 3) * s, u32::from(k / 3) * s, s),
            None => (0, 0, s),
        }
    }
}

/// A single map's frustum, if any, as the frame's layers of one shadower.
fn unfaced(f: Option<LightFrustum>) -> Vec<(Option<u8>, LightFrustum)> {
    f.map(|f| (None, f)).into_iter().collect()
}

/// The distance along camera `cam`'s axis to the far side of the farthest receiver (at least just
/// past the near plane, at most the far plane).
fn receivers_far(cam: &ExtractedCamera, receivers: &[BoundingSphere]) -> f64 {
    let forward = (cam.target - cam.eye).normalize();
    let near = f64::from(cam.near);
    receivers
        .iter()
        .map(|b| (b.center - cam.eye).dot(forward) + b.radius)
        .fold(near * 1.01, f64::max)
        .min(f64::from(cam.far))
}
