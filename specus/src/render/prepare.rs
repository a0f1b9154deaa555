//! What the renderer derives from an extraction once, and per frame only what the camera changes.
//!
//! On a new extraction ([`Prepared::build`]): every drawable's resources are made resident (so culled
//! objects cost nothing when they come into view), its draw key and the static part of its instance
//! data (linear model matrix, normal matrix, vertex-colour flag, fog) are computed, and the opaque
//! objects are sorted by state. Per frame ([`Prepared::frame`]): the visible opaque objects are taken
//! in that order, the visible transparent ones sorted far to near, and each instance gets its
//! camera-relative translation (world translation minus eye, in f64, then cast).

use glam::DVec3;

use super::RenderError;
use super::batch::{DrawKey, DrawPlan, opaque_state_order, plan_in_order, transparent_order};
use super::pipeline::MeshPipeline;
use super::resources::{MaterialKey, Resources};
use super::sh_lighting::{MAX_SH_COEFFS, ShLighting};
use super::uniforms::{
    InstanceGpu, InstanceState, instance_gpu, instance_matrices, light_slots, slot_masks,
};
use crate::gpu::Gpu;
use crate::scene::{BoundingSphere, CullError, Extracted, Frustum, SceneGraph, visible_set};
use ermes::NodeId;

/// Per-object data of one extraction, indexed by key.
#[derive(Debug, Default)]
pub(crate) struct Prepared {
    keys: Vec<DrawKey>,
    /// The drawable index of each key.
    drawable: Vec<usize>,
    /// The key of each drawable (`None`: no geometry).
    key_of: Vec<Option<usize>>,
    opaque_order: Vec<usize>,
    /// Instance data with a zero translation, filled per frame.
    instances: Vec<InstanceGpu>,
    translations: Vec<DVec3>,
    /// Every drawable's mesh node and world bounds, packed for the per-frame culling pass.
    spheres: Vec<(NodeId, Option<BoundingSphere>)>,
    /// Whether each drawable is shown (a hidden one is culled whatever its bounds), and how many are.
    shown: Vec<bool>,
    shown_count: usize,
}

impl Prepared {
    /// Uploads what the drawables need and derives their static data. Drawables without geometry
    /// (no indices) get no key.
    pub fn build(
        res: &mut Resources,
        gpu: &Gpu,
        pipeline: &MeshPipeline,
        scene: &SceneGraph,
        ex: &Extracted,
        sh: &ShLighting,
    ) -> Result<Prepared, RenderError> {
        let (drawables, lights) = (&ex.drawables, &ex.lights);
        let projector = ex.projector.map(|p| p.node);
        let slots = light_slots(lights);
        res.sweep(scene, sh.subdivided_keys());
        let mut p = Prepared {
            spheres: drawables.iter().map(|d| (d.mesh, d.bounds)).collect(),
            shown: drawables.iter().map(|d| d.shown).collect(),
            shown_count: drawables.iter().filter(|d| d.shown).count(),
            ..Prepared::default()
        };
        for (i, d) in drawables.iter().enumerate() {
            // A lighter's subdivided mesh is drawn instead of the node's primitives.
            let primitives = match sh.subdivided(d.mesh) {
                Some((key, desc)) => {
                    res.prepare_primitives_desc(gpu, d.mesh, key, desc)?;
                    key
                }
                None => {
                    res.prepare_primitives(gpu, scene, d)?;
                    super::resources::vertex_key(d)
                }
            };
            res.prepare_textures(&gpu.device, &gpu.queue, scene, d)?;
            res.prepare_material(gpu, pipeline, d);
            let Some(prims) = res.primitives(&primitives) else {
                continue;
            };
            let t = d.world.w_axis.truncate();
            p.keys.push(DrawKey {
                mesh: d.mesh,
                primitives,
                material: MaterialKey::of(d),
                transparent: matches!(d.material_desc.alpha, ermes::AlphaMode::Blend),
                distance: 0.0,
            });
            p.drawable.push(i);
            let material = res.material(&MaterialKey::of(d)).map_or(0, |m| m.slot);
            let state = InstanceState {
                vertex_colors: prims.has_colors,
                material,
                fog: d.fog.as_ref(),
                slots: slot_masks(d.light_mask, &slots),
                projected: d.projector.is_some() && d.projector == projector,
                shadowers: d.shadowers,
                sh: sh.slot(d.mesh),
            };
            p.instances.push(instance_gpu(&d.world, t, state));
            p.translations.push(t);
        }
        res.count_resident();
        // The vertex shader finds a vertex's SH coefficients from `vertex_index`, which counts
        // from the start of the geometry arena's buffer: the first coefficient moves back by the
        // mesh's base vertex (wrapping, as the shader's u32 sum wraps back). Every upload of the
        // extraction is done, so the base vertices stand until the next one.
        for (inst, key) in p.instances.iter_mut().zip(&p.keys) {
            let (count, vectors) = (inst.sh[1].min(MAX_SH_COEFFS as u32), inst.sh[3]);
            if count == 0 {
                continue;
            }
            let per_vertex = if vectors == 3 { 3 * count } else { count };
            let base = res
                .primitives(&key.primitives)
                .map_or(0, |m| m.vertices.offset);
            inst.sh[0] = inst.sh[0].wrapping_sub(base.wrapping_mul(per_vertex));
        }
        p.opaque_order = opaque_state_order(&p.keys);
        p.key_of = vec![None; drawables.len()];
        for (k, &i) in p.drawable.iter().enumerate() {
            p.key_of[i] = Some(k);
        }
        Ok(p)
    }

    /// Follows the drawables `moved` (indices into `ex.drawables`, whose world matrices, bounds
    /// and shown flags the extraction cache recomposed): their instance matrices, translations,
    /// culling spheres and whether culling may keep them. Nothing else of theirs changes with a
    /// move.
    pub fn update_moved(&mut self, ex: &Extracted, moved: &[usize]) {
        for &i in moved {
            let (Some(d), Some(sphere)) = (ex.drawables.get(i), self.spheres.get_mut(i)) else {
                continue;
            };
            sphere.1 = d.bounds;
            if self.shown[i] != d.shown {
                self.shown[i] = d.shown;
                self.shown_count = if d.shown {
                    self.shown_count + 1
                } else {
                    self.shown_count - 1
                };
            }
            let Some(k) = self.key_of.get(i).copied().flatten() else {
                continue;
            };
            let t = d.world.w_axis.truncate();
            let (model, normal) = instance_matrices(&d.world, t);
            self.instances[k].model = model;
            self.instances[k].normal = normal;
            self.translations[k] = t;
        }
    }

    /// Culls the drawables against `frustum`: whether each is visible, and how many are.
    pub fn cull(&self, frustum: &Frustum) -> Result<(Vec<bool>, usize), CullError> {
        let visible = visible_set(frustum, self.spheres.iter().copied())?;
        let mut mask = vec![false; self.spheres.len()];
        let mut count = 0;
        for &i in &visible {
            if self.shown[i] {
                mask[i] = true;
                count += 1;
            }
        }
        Ok((mask, count))
    }

    /// The bounding spheres of the drawables marked in `visible` (those culling kept).
    pub fn visible_spheres<'a>(
        &'a self,
        visible: &'a [bool],
    ) -> impl Iterator<Item = BoundingSphere> + 'a {
        self.spheres
            .iter()
            .zip(visible)
            .filter_map(|(&(_, s), &v)| s.filter(|_| v))
    }

    /// The number of shown drawables (in view or not).
    pub fn drawables(&self) -> usize {
        self.shown_count
    }

    /// The plan of the drawables marked in `visible` (`visible[i]`: drawable `i` passed culling),
    /// their instance data appended to `out`: opaque objects in state order, then (unless
    /// `opaque_only`, as for shadow casters) the transparent ones far to near from `eye`. The
    /// batches index `out` from where it ended before. Shadow casters (`opaque_only`) draw depth
    /// only, so their instances leave out the SH relighting the vertex shader would do.
    pub fn frame_into(
        &mut self,
        visible: &[bool],
        eye: DVec3,
        opaque_only: bool,
        out: &mut Vec<InstanceGpu>,
    ) -> DrawPlan {
        let seen = |k: usize| visible.get(self.drawable[k]).copied().unwrap_or(false);
        let mut order: Vec<usize> = self
            .opaque_order
            .iter()
            .copied()
            .filter(|&k| seen(k))
            .collect();
        if !opaque_only {
            let transparent: Vec<usize> = (0..self.keys.len())
                .filter(|&k| self.keys[k].transparent && seen(k))
                .collect();
            for &k in &transparent {
                let bounds = self.spheres[self.drawable[k]].1;
                self.keys[k].distance = bounds.map_or(0.0, |b| (b.center - eye).length());
            }
            order.extend(transparent_order(&self.keys, transparent));
        }
        let base = out.len() as u32;
        out.extend(order.iter().map(|&k| {
            let mut inst = self.instances[k];
            let rel = (self.translations[k] - eye).as_vec3();
            inst.model[3] = [rel.x, rel.y, rel.z, 1.0];
            if opaque_only {
                inst.sh = [0; 4];
            }
            inst
        }));
        let mut plan = plan_in_order(&self.keys, order);
        plan.batches.iter_mut().for_each(|b| b.first += base);
        plan
    }
}
