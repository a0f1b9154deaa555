//! glTF node animations as cellula motion (seed C2): the channels of one animation that move a node's
//! translation, rotation or scale become that node's motion item ([`super::motion`]), which its node
//! tabula hands to the Nucleus with `ALI_CellulaAnimate` in its constructor. Every tick the Nucleus
//! samples it at simulation time (repeating with the animation's length) with the file's
//! interpolation — step, linear (spherical for rotations) or cubic spline.
//!
//! Keys are read with every accessor bound checked ([`super::accessor`]); times must be finite,
//! non-negative and strictly increasing (glTF 2.0 §3.11.2), values finite, rotations non-zero (and
//! normalised, except cubic-spline tangents). A root node's keys are turned from Y-up to Z-up as its
//! rest transform is. Morph-target weights are not played (noted); a second channel for the same
//! node and property replaces the first (noted).

use std::collections::BTreeMap;

use gltf::json::Root;
use gltf::json::animation::{Interpolation as GltfInterpolation, Property};
use gltf::json::validation::Checked;

use super::accessor::{Attr, Reader};
use super::error::ImportError;
use super::motion::{Interpolation, MotionChannel, MotionData, MotionPath};
use super::scene::y_up_to_z_up;

/// The motions of one animation, by node.
#[derive(Debug, Default)]
pub(crate) struct Animated {
    pub motions: BTreeMap<usize, MotionData>,
    /// The animation played (`None`: the model has none).
    pub animation: Option<usize>,
    pub notes: Vec<String>,
}

/// Reads animation `chosen` (default: the first) of the model; `roots` are the scene's root nodes
/// (their keys are turned Z-up).
pub(crate) fn read(
    reader: &Reader<'_>,
    root: &Root,
    chosen: Option<usize>,
    roots: &[usize],
) -> Result<Animated, ImportError> {
    let ctx = reader.ctx;
    let mut out = Animated::default();
    if let Some(a) = chosen.filter(|&a| a >= root.animations.len()) {
        return Err(ctx.invalid(
            format!("animations[{a}]"),
            format!(
                "does not exist (the model has {} animation(s)); choose another with --animation",
                root.animations.len()
            ),
        ));
    }
    let Some(a) = chosen.or((!root.animations.is_empty()).then_some(0)) else {
        return Ok(out);
    };
    out.animation = Some(a);
    if root.animations.len() > 1 {
        out.notes.push(format!(
            "the model has {} animations; animations[{a}] is played (another with --animation N)",
            root.animations.len()
        ));
    }
    let anim = &root.animations[a];
    let apath = format!("animations[{a}]");
    let mut channels: BTreeMap<(usize, MotionPath), MotionChannel> = BTreeMap::new();
    let mut duration = 0f32;
    for (c, ch) in anim.channels.iter().enumerate() {
        let cpath = format!("{apath}.channels[{c}]");
        let node = ch.target.node.value();
        if node >= root.nodes.len() {
            return Err(ctx.invalid(
                format!("{cpath}.target.node"),
                format!("node {node} does not exist"),
            ));
        }
        let path = match ch.target.path {
            Checked::Valid(Property::Translation) => MotionPath::Translation,
            Checked::Valid(Property::Rotation) => MotionPath::Rotation,
            Checked::Valid(Property::Scale) => MotionPath::Scale,
            Checked::Valid(Property::MorphTargetWeights) => {
                out.notes
                    .push(format!("{cpath}: morph target weights are not played"));
                continue;
            }
            Checked::Invalid => {
                return Err(ctx.invalid(format!("{cpath}.target.path"), "invalid"));
            }
        };
        let s = ch.sampler.value();
        let spath = format!("{apath}.samplers[{s}]");
        let sampler = anim.samplers.get(s).ok_or_else(|| {
            ctx.invalid(
                format!("{cpath}.sampler"),
                format!("sampler {s} does not exist"),
            )
        })?;
        let interpolation = match sampler.interpolation {
            Checked::Valid(GltfInterpolation::Step) => Interpolation::Step,
            Checked::Valid(GltfInterpolation::Linear) => Interpolation::Linear,
            Checked::Valid(GltfInterpolation::CubicSpline) => Interpolation::CubicSpline,
            Checked::Invalid => {
                return Err(ctx.invalid(format!("{spath}.interpolation"), "invalid"));
            }
        };
        let ipath = format!("{spath}.input");
        let (times, _) = reader.floats(sampler.input.value(), Attr::KeyTimes, &ipath)?;
        if times.is_empty() {
            return Err(ctx.accessor(&ipath, "has no keys"));
        }
        if let Some(k) = times.iter().position(|&t| t < 0.0) {
            return Err(ctx.accessor(&ipath, format!("key {k} is at a negative time")));
        }
        if let Some(k) = times.windows(2).position(|w| w[1] <= w[0]) {
            return Err(ctx.accessor(
                &ipath,
                format!("key times do not increase at key {}", k + 1),
            ));
        }
        let attr = match path {
            MotionPath::Rotation => Attr::KeyRotation,
            _ => Attr::KeyVec3,
        };
        let opath = format!("{spath}.output");
        let (mut values, width) = reader.floats(sampler.output.value(), attr, &opath)?;
        let per_key = width * interpolation.values_per_key();
        if values.len() != times.len() * per_key {
            return Err(ctx.accessor(
                &opath,
                format!(
                    "has {} elements; {} keys of {:?} need {}",
                    values.len() / width,
                    times.len(),
                    interpolation,
                    times.len() * interpolation.values_per_key()
                ),
            ));
        }
        if path == MotionPath::Rotation {
            // Each key's value (the middle of a cubic spline's triple) must be a direction.
            let at = if interpolation == Interpolation::CubicSpline {
                4
            } else {
                0
            };
            for (k, key) in values.chunks_exact_mut(per_key).enumerate() {
                let q = &mut key[at..at + 4];
                let len = q.iter().map(|x| x * x).sum::<f32>().sqrt();
                if !(len > 1e-6 && len.is_finite()) {
                    return Err(ctx.accessor(&opath, format!("key {k}: the rotation is zero")));
                }
                if interpolation != Interpolation::CubicSpline {
                    q.iter_mut().for_each(|x| *x /= len);
                }
            }
        }
        if roots.contains(&node) {
            turn_z_up(path, &mut values);
        }
        duration = duration.max(times[times.len() - 1]);
        let channel = MotionChannel {
            path,
            interpolation,
            times,
            values,
        };
        if channels.insert((node, path), channel).is_some() {
            out.notes.push(format!(
                "{cpath}: a second {path:?} channel for nodes[{node}]; it replaces the first"
            ));
        }
    }
    // A clip of one instant still repeats: give it a length.
    let duration = if duration > 0.0 { duration } else { 1.0 };
    for ((node, _), channel) in channels {
        out.motions
            .entry(node)
            .or_insert_with(|| MotionData {
                duration,
                channels: Vec::new(),
            })
            .channels
            .push(channel);
    }
    for (node, m) in &out.motions {
        m.check()
            .map_err(|e| ctx.invalid(format!("{apath} (nodes[{node}])"), e))?;
    }
    Ok(out)
}

/// Poses sampled per clip to bound what an animation sweeps (besides the keys' times).
const BOUND_SAMPLES: usize = 64;
/// The most key times sampled for the bounds (a longer clip's keys are thinned evenly).
const MAX_BOUND_TIMES: usize = 1024;

/// The union of the scene's bounds over the clip: at the key times and at [`BOUND_SAMPLES`] times
/// evenly spread, each animated node in its sampled pose (the same sampling the Nucleus plays), so
/// the default view frames the model wherever the animation takes it. `None` without motions.
pub(crate) fn swept_bounds(
    root: &Root,
    tree: &super::scene::Tree,
    animated: &Animated,
    mesh_bounds: &dyn Fn(usize) -> Option<(glam::DVec3, glam::DVec3)>,
) -> Option<(glam::DVec3, glam::DVec3)> {
    let motions: BTreeMap<usize, super::keyframes::Keyframed> = animated
        .motions
        .iter()
        .filter_map(|(&n, m)| Some((n, super::keyframes::Keyframed::new(m.clone()).ok()?)))
        .collect();
    let duration = motions.values().next()?.duration();
    // Every key, and the end of the clip approached from below (at the duration itself the motion
    // starts again); keys shared by several channels once, and at most MAX_BOUND_TIMES of them.
    let end = duration * (1.0 - 1e-9);
    let mut keys: Vec<f64> = animated
        .motions
        .values()
        .flat_map(|m| &m.channels)
        .flat_map(|c| c.times.iter().map(|&t| f64::from(t).min(end)))
        .collect();
    keys.sort_by(f64::total_cmp);
    keys.dedup();
    let stride = keys.len().div_ceil(MAX_BOUND_TIMES).max(1);
    let mut times: Vec<f64> = (0..BOUND_SAMPLES)
        .map(|i| duration * i as f64 / BOUND_SAMPLES as f64)
        .collect();
    times.push(end);
    times.extend(keys.iter().step_by(stride));
    let turn = y_up_to_z_up();
    let unturn = glam::DMat4::from_quat(turn.inverse());
    let mut acc: Option<(glam::DVec3, glam::DVec3)> = None;
    for t in times {
        let pose = |n: usize| -> Option<glam::DMat4> {
            let k = motions.get(&n)?;
            let (rest, _) = tree.nodes.get(&n)?;
            let is_root = tree.roots.contains(&n);
            // Root keys are turned Z-up (as the scene tabula instances roots); so is the rest here.
            let mut trs = if is_root { rest.rotated(turn) } else { *rest };
            let p = k.sample(t);
            trs.translation = p.translation.unwrap_or(trs.translation);
            trs.rotation = p.rotation.unwrap_or(trs.rotation);
            trs.scale = p.scale.unwrap_or(trs.scale);
            Some(if is_root {
                unturn * trs.matrix()
            } else {
                trs.matrix()
            })
        };
        if let Some((lo, hi)) = super::scene::bounds_posed(root, tree, mesh_bounds, &pose) {
            acc = Some(acc.map_or((lo, hi), |(a, b)| (a.min(lo), b.max(hi))));
        }
    }
    acc
}

/// Turns a root node's keys (values and tangents alike: the turn is linear) from Y-up to Z-up, as
/// its rest transform is turned: translations rotated, rotations multiplied on the left.
fn turn_z_up(path: MotionPath, values: &mut [f32]) {
    let turn = y_up_to_z_up();
    match path {
        MotionPath::Translation => {
            for v in values.chunks_exact_mut(3) {
                let r = turn * glam::DVec3::new(v[0].into(), v[1].into(), v[2].into());
                v.copy_from_slice(&[r.x as f32, r.y as f32, r.z as f32]);
            }
        }
        MotionPath::Rotation => {
            for q in values.chunks_exact_mut(4) {
                let r = turn
                    * glam::DQuat::from_xyzw(q[0].into(), q[1].into(), q[2].into(), q[3].into());
                q.copy_from_slice(&[r.x as f32, r.y as f32, r.z as f32, r.w as f32]);
            }
        }
        MotionPath::Scale => {}
    }
}
