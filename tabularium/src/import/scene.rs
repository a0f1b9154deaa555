//! The glTF node tree as cellulae: which nodes a scene reaches, their local transforms (TRS, or a
//! matrix decomposed into TRS, all in f64), the bounding box of everything drawn (composed in f64
//! through every path from the scene's roots), and the Carmina C of the node, scene and view tabulae.
//!
//! glTF is Y-up with the front facing +Z; Ultraport is Z-up. The scene tabula turns its root nodes by
//! +90° about X (so glTF +Y becomes +Z and the front faces -Y), composed into each root's transform;
//! below the roots every transform is glTF's own.

use std::collections::BTreeMap;

use glam::{DMat4, DQuat, DVec3};
use gltf::json::Root;

use super::carmina::{f64_lit, text_comment};
use super::error::{Ctx, ImportError};

/// A node's transform relative to its parent: scale, then rotation, then translation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trs {
    pub translation: DVec3,
    pub rotation: DQuat,
    pub scale: DVec3,
}

impl Trs {
    pub const IDENTITY: Trs = Trs {
        translation: DVec3::ZERO,
        rotation: DQuat::IDENTITY,
        scale: DVec3::ONE,
    };

    pub fn matrix(&self) -> DMat4 {
        DMat4::from_scale_rotation_translation(self.scale, self.rotation, self.translation)
    }

    /// `self` applied after `inner` when `self` is a pure rotation (as the Y-up to Z-up turn is):
    /// exact in TRS form.
    pub(crate) fn rotated(&self, r: DQuat) -> Trs {
        Trs {
            translation: r * self.translation,
            rotation: (r * self.rotation).normalize(),
            scale: self.scale,
        }
    }

    /// The ten numbers `ALI_InstanceCellula` takes after `fixed`: x y z, qx qy qz qw, sx sy sz.
    pub fn carmina_args(&self) -> String {
        let t = self.translation;
        let q = self.rotation;
        let s = self.scale;
        [t.x, t.y, t.z, q.x, q.y, q.z, q.w, s.x, s.y, s.z]
            .map(f64_lit)
            .join(", ")
    }
}

/// The rotation that turns glTF's Y-up frame into Ultraport's Z-up one.
pub fn y_up_to_z_up() -> DQuat {
    DQuat::from_rotation_x(std::f64::consts::FRAC_PI_2)
}

/// The local transform of node `n`.
pub(crate) fn local_trs(ctx: &Ctx, root: &Root, n: usize) -> Result<Trs, ImportError> {
    let path = format!("nodes[{n}]");
    let node = root
        .nodes
        .get(n)
        .ok_or_else(|| ctx.invalid(&path, "does not exist"))?;
    if let Some(m) = node.matrix {
        let path = format!("{path}.matrix");
        if !m.iter().all(|x| x.is_finite()) {
            return Err(ctx.invalid(path, "is not finite"));
        }
        let mat = DMat4::from_cols_array(&m.map(f64::from));
        let (scale, rotation, translation) = mat.to_scale_rotation_translation();
        let trs = Trs {
            translation,
            rotation,
            scale,
        };
        let ok = rotation.is_finite() && scale.is_finite() && {
            let back = trs.matrix().to_cols_array();
            let size = m.iter().fold(1.0f64, |a, x| a.max(f64::from(x.abs())));
            back.iter()
                .zip(m.iter())
                .all(|(a, b)| (a - f64::from(*b)).abs() <= 1e-5 * size)
        };
        if !ok {
            return Err(ctx.invalid(
                path,
                "is not a translation-rotation-scale matrix (shear, projection or zero scale)",
            ));
        }
        return Ok(trs);
    }
    let t = node.translation.unwrap_or([0.0; 3]).map(f64::from);
    let q = node
        .rotation
        .map_or([0.0, 0.0, 0.0, 1.0], |q| q.0)
        .map(f64::from);
    let s = node.scale.unwrap_or([1.0; 3]).map(f64::from);
    if !(t.iter().chain(&q).chain(&s).all(|x| x.is_finite())) {
        return Err(ctx.invalid(path, "translation, rotation or scale is not finite"));
    }
    let rotation = DQuat::from_array(q);
    if rotation.length() < 1e-6 {
        return Err(ctx.invalid(format!("{path}.rotation"), "is not a unit quaternion"));
    }
    Ok(Trs {
        translation: DVec3::from_array(t),
        rotation: rotation.normalize(),
        scale: DVec3::from_array(s),
    })
}

/// The nodes one scene reaches, in JSON order, with their transforms.
#[derive(Debug)]
pub(crate) struct Tree {
    /// The scene's root nodes, in order (the scene tabula's children).
    pub roots: Vec<usize>,
    /// Every reachable node with its local transform and its (reachable) children.
    pub nodes: BTreeMap<usize, (Trs, Vec<usize>)>,
    /// How many cellulae playing the view instances: view, scene, every node and mesh cellula (a node
    /// under two parents counts twice).
    pub instances: u64,
    /// Which glTF scene (`None`: the model has no scenes; every parentless node is a root).
    pub scene: Option<usize>,
}

/// Walks the scene's node hierarchy: rejects cycles and hierarchies that would instance more than
/// `max_instances` cellulae. Iterative, so deep hierarchies cannot overflow the stack.
pub(crate) fn tree(
    ctx: &Ctx,
    root: &Root,
    chosen: Option<usize>,
    max_instances: u64,
) -> Result<Tree, ImportError> {
    let children_of = |n: usize| -> &[gltf::json::Index<gltf::json::Node>] {
        root.nodes
            .get(n)
            .and_then(|node| node.children.as_deref())
            .unwrap_or(&[])
    };
    if let Some(s) = chosen.filter(|&s| s >= root.scenes.len()) {
        return Err(ctx.invalid(
            format!("scenes[{s}]"),
            format!(
                "does not exist (the model has {} scene(s)); choose another with --scene",
                root.scenes.len()
            ),
        ));
    }
    let scene = chosen
        .or(root.scene.map(|s| s.value()))
        .or((!root.scenes.is_empty()).then_some(0));
    let roots: Vec<usize> = match scene {
        Some(s) => {
            let sc = root
                .scenes
                .get(s)
                .ok_or_else(|| ctx.invalid("scene", format!("scene {s} does not exist")))?;
            sc.nodes.iter().map(|n| n.value()).collect()
        }
        None => {
            let mut has_parent = vec![false; root.nodes.len()];
            for n in 0..root.nodes.len() {
                for c in children_of(n) {
                    if let Some(h) = has_parent.get_mut(c.value()) {
                        *h = true;
                    }
                }
            }
            (0..root.nodes.len()).filter(|&n| !has_parent[n]).collect()
        }
    };
    // 0 unvisited, 1 on the DFS stack, 2 done.
    let mut state = vec![0u8; root.nodes.len()];
    // Post-order, so that instance counts can be summed from the leaves up.
    let mut order = Vec::new();
    for (ri, &r) in roots.iter().enumerate() {
        if r >= root.nodes.len() {
            return Err(ctx.invalid(
                format!("scenes[{}].nodes[{ri}]", scene.unwrap_or(0)),
                format!("node {r} does not exist"),
            ));
        }
        if state[r] != 0 {
            continue;
        }
        let mut stack = vec![(r, 0usize)];
        state[r] = 1;
        while let Some(&(n, ci)) = stack.last() {
            let Some(c) = children_of(n).get(ci).map(|c| c.value()) else {
                state[n] = 2;
                order.push(n);
                stack.pop();
                continue;
            };
            if let Some(top) = stack.last_mut() {
                top.1 += 1;
            }
            match state.get(c) {
                None => {
                    return Err(ctx.invalid(
                        format!("nodes[{n}].children[{ci}]"),
                        format!("node {c} does not exist"),
                    ));
                }
                Some(&1) => {
                    return Err(ImportError::Cycle {
                        file: ctx.file.clone(),
                        path: format!("nodes[{n}].children[{ci}]"),
                        node: c,
                    });
                }
                Some(&0) => {
                    state[c] = 1;
                    stack.push((c, 0));
                }
                Some(_) => {}
            }
        }
    }
    // Subtree sizes in instances, leaves first.
    let mut subtree: BTreeMap<usize, u64> = BTreeMap::new();
    for &n in &order {
        let own = 1 + u64::from(root.nodes.get(n).is_some_and(|x| x.mesh.is_some()));
        let size = children_of(n).iter().fold(own, |acc, c| {
            acc.saturating_add(subtree.get(&c.value()).copied().unwrap_or(0))
        });
        subtree.insert(n, size);
    }
    // The scene tabula and each root's subtree; +1 for the view tabula.
    let instances = roots.iter().fold(2u64, |acc, r| {
        acc.saturating_add(subtree.get(r).copied().unwrap_or(0))
    });
    if instances > max_instances {
        return Err(ctx.limit(
            format!("playing it needs {instances} cellulae (a node under several parents counts once per path), which"),
            max_instances,
        ));
    }
    let mut nodes = BTreeMap::new();
    for &n in &order {
        let kids = children_of(n).iter().map(|c| c.value()).collect();
        nodes.insert(n, (local_trs(ctx, root, n)?, kids));
    }
    Ok(Tree {
        roots,
        nodes,
        instances,
        scene,
    })
}

/// World-space (Z-up) bounds of every drawn mesh: `mesh_bounds` gives a mesh's local box.
pub(crate) fn bounds(
    root: &Root,
    tree: &Tree,
    mesh_bounds: &dyn Fn(usize) -> Option<(DVec3, DVec3)>,
) -> Option<(DVec3, DVec3)> {
    bounds_posed(root, tree, mesh_bounds, &|_| None)
}

/// [`bounds`] with some nodes in other poses: `pose(n)`, when given, replaces node `n`'s local
/// matrix (relative to its parent; for a root, before the Z-up turn).
pub(crate) fn bounds_posed(
    root: &Root,
    tree: &Tree,
    mesh_bounds: &dyn Fn(usize) -> Option<(DVec3, DVec3)>,
    pose: &dyn Fn(usize) -> Option<DMat4>,
) -> Option<(DVec3, DVec3)> {
    let turn = DMat4::from_quat(y_up_to_z_up());
    let mut stack: Vec<(usize, DMat4)> = tree.roots.iter().rev().map(|&r| (r, turn)).collect();
    let mut acc: Option<(DVec3, DVec3)> = None;
    while let Some((n, parent)) = stack.pop() {
        let Some((trs, kids)) = tree.nodes.get(&n) else {
            continue;
        };
        let world = parent * pose(n).unwrap_or_else(|| trs.matrix());
        if let Some((lo, hi)) = root
            .nodes
            .get(n)
            .and_then(|node| node.mesh)
            .and_then(|m| mesh_bounds(m.value()))
        {
            for i in 0..8 {
                let corner = DVec3::new(
                    if i & 1 == 0 { lo.x } else { hi.x },
                    if i & 2 == 0 { lo.y } else { hi.y },
                    if i & 4 == 0 { lo.z } else { hi.z },
                );
                let p = world.transform_point3(corner);
                acc = Some(match acc {
                    None => (p, p),
                    Some((a, b)) => (a.min(p), b.max(p)),
                });
            }
        }
        stack.extend(kids.iter().rev().map(|&c| (c, world)));
    }
    acc.filter(|(a, b)| a.is_finite() && b.is_finite())
}

/// The transform and the instancing code of children: `u32 unChild[]`, `f64 fChildTRS[][10]`, the
/// loop's variable and the loop; or nothing.
fn children_code(children: &[(String, Trs)]) -> (String, &'static str, String) {
    if children.is_empty() {
        return (String::new(), "", String::new());
    }
    let n = children.len();
    let mut decl = format!("#define CHILDREN {n}\n\nu32 unChild[CHILDREN] =\n{{\n");
    for (i, (constant, _)) in children.iter().enumerate() {
        decl += &format!("    {constant}{}\n", if i + 1 < n { "," } else { "" });
    }
    decl += "};\n\n/* Each child's transform: translation x y z (m), rotation quaternion x y z w, scale x y z. */\nf64 fChildTRS[CHILDREN][10] =\n{\n";
    for (i, (_, trs)) in children.iter().enumerate() {
        decl += &format!(
            "    {{ {} }}{}\n",
            trs.carmina_args(),
            if i + 1 < n { "," } else { "" }
        );
    }
    decl += "};\n";
    let args: Vec<String> = (0..10).map(|k| format!("fChildTRS[i][{k}]")).collect();
    let body = format!(
        "    for (i = 0; i < CHILDREN; i++)\n        ALI_InstanceCellula(unChild[i], true, {});\n",
        args.join(", ")
    );
    (decl, "    u32 i;\n", body)
}

/// The Carmina C of the tabula of node `n`: it instances its mesh tabula (at identity) and its
/// children with their transforms. `light` describes the node's light, which the scene tabula
/// creates (see [`super::lights`]); `motion` the node's animation, whose keys are the tabula's Data
/// item 0 (see [`super::animation`]).
#[allow(clippy::too_many_arguments)]
pub(crate) fn node_source(
    header: &str,
    file: &str,
    qualified: &str,
    n: usize,
    name: &str,
    mesh: Option<&str>,
    children: &[(String, Trs)],
    light: Option<(&str, &str)>,
    motion: Option<&str>,
) -> String {
    let (decl, locals, body) = children_code(children);
    let light = light.map_or(String::new(), |(what, scene)| {
        format!(
            " * Its {what} (KHR_lights_punctual) is created by {scene}, in the model's root\n * cellula, so that it lights the whole model.\n"
        )
    });
    let mut s = format!(
        "/*\n * {qualified}: glTF node {n} {} of {file}, as a cellula.\n{light} * Generated by `ultraport import`.\n */\n#include \"ali.h\"\n#include \"{header}\"\n\n{decl}\nvoid _new_()\n{{\n{locals}",
        text_comment(name)
    );
    if let Some(motion) = motion {
        s += &format!(
            "    ALI_CellulaAnimate(0); /* {} */\n",
            text_comment(motion)
        );
    }
    if let Some(mesh) = mesh {
        s += &format!(
            "    ALI_InstanceCellula({mesh}, true, {}); /* its mesh */\n",
            Trs::IDENTITY.carmina_args()
        );
    }
    s += &body;
    s += "}\n";
    s
}

/// The Carmina C of the scene tabula: the model's root; it instances the root nodes turned Z-up,
/// and creates the model's lights (`lights`, from [`super::lights::scene_code`]).
pub(crate) fn scene_source(
    header: &str,
    file: &str,
    qualified: &str,
    scene: Option<usize>,
    roots: &[(String, Trs)],
    lights: &super::lights::LightCode,
) -> String {
    let turned: Vec<(String, Trs)> = roots
        .iter()
        .map(|(c, t)| (c.clone(), t.rotated(y_up_to_z_up())))
        .collect();
    let (decl, locals, body) = children_code(&turned);
    let which = scene.map_or("every parentless node".to_string(), |s| {
        format!("scene {s}")
    });
    let super::lights::LightCode {
        comment: light_comment,
        locals: light_locals,
        body: light_body,
    } = lights;
    let generated = if light_comment.is_empty() {
        " Generated by `ultraport import`.\n"
    } else {
        "\n"
    };
    let trailer = if light_comment.is_empty() {
        ""
    } else {
        " * Generated by `ultraport import`.\n"
    };
    format!(
        "/*\n * {qualified}: the root tabula of {file} ({which}), imported from glTF.\n * glTF is Y-up; each root node's transform is turned +90 degrees about X, so the model stands\n * Z-up with its front towards -Y.{generated}{light_comment}{trailer} */\n#include \"ali.h\"\n#include \"{header}\"\n\n{decl}\nvoid _new_()\n{{\n{locals}{light_locals}{light_body}{body}}}\n"
    )
}

/// The Carmina C of the view tabula: a sun (unless the model has its own, `own_sun`), an ambient
/// sky and a camera framing the model's bounds (orbiting slowly with time), and the model's root
/// tabula instanced at the origin.
/// The default view's camera: it frames the bounding box `fMin`..`fMax` and circles it.
const ORBITING_CAMERA: &str = r#"#define FOV_Y 40.0
#define ORBIT_SPEED 0.15 /* radians of the orbit per second */

void place_camera(f64 t)
{
    f64 c[3], r, d, a, e;
    int k;
    r = 0.0;
    for (k = 0; k < 3; k++)
    {
        c[k] = 0.5 * (fMin[k] + fMax[k]);
        r = r + (fMax[k] - fMin[k]) * (fMax[k] - fMin[k]);
    }
    r = 0.5 * sqrt(r);
    if (r < 1e-6)
        r = 1.0;
    /* Far enough for the bounding sphere to fit the vertical field of view, with a margin. */
    d = 1.1 * r / sin(0.5 * FOV_Y * 3.14159265358979 / 180.0);
    a = -1.0472 + ORBIT_SPEED * t; /* from the front (-Y), 30 degrees to the right */
    e = 0.35;                      /* 20 degrees above */
    ALI_SgCamera(camera, c[0] + d * cos(e) * cos(a), c[1] + d * cos(e) * sin(a), c[2] + d * sin(e),
                 c[0], c[1], c[2], FOV_Y);
    ALI_SgCameraClip(camera, 0.05 * (d - r) + 1e-4 * r, 2.0 * (d + r));
}

"#;

/// The default view's tick: the camera moves along its orbit.
const ORBIT_TICK: &str = r#"
/* Every tick moves the camera along its orbit. */
void _tick_(f64 t)
{
    place_camera(t);
    ALI_SgInitialize(camera);
}
"#;

pub(crate) fn view_source(
    header: &str,
    qualified: &str,
    scene_constant: &str,
    bounds: (DVec3, DVec3),
    own_sun: bool,
    sh: Option<super::ShImport>,
    fixed: Option<&super::cameras::ModelCamera>,
) -> String {
    let (lo, hi) = bounds;
    let subdivide = |s: &super::ShImport| {
        let diagonal = (hi - lo).length();
        if s.divisions == 0 || !diagonal.is_finite() || diagonal <= 0.0 {
            return String::new();
        }
        format!(
            "    ALI_SgLighterSubdivide(lighter, {}); /* 1/{} of the bounds' diagonal */\n",
            f64_lit(diagonal / f64::from(s.divisions)),
            s.divisions
        )
    };
    // With SH, a lighter's graded sky lights the model (shadowed) instead of the ambient light.
    let (sky_light, lighter_var, lighter) = match sh {
        None => (
            "    sky = ALI_SgCreateNode(UM_SG_LIGHT);\n    ALI_SgLightAmbient(sky, 0.30, 0.30, 0.33);\n    ALI_SgInitialize(sky);\n    ALI_SgAttach(sky, UM_SG_ROOT);\n\n".to_string(),
            "sky",
            String::new(),
        ),
        Some(s) => (
            String::new(),
            "lighter",
            format!(
                "    /* Spherical-harmonic lighting of the model (order 4, {} samples, shadowed, {} bounces). */\n    lighter = ALI_SgCreateNode(UM_SG_LIGHTER);\n    ALI_SgLighter(lighter, 4, {}, UM_SG_SH_JITTERED, UM_SG_SH_SHADOWED);\n    ALI_SgLighterEnvironment(lighter, 0.30, 0.38, 0.55, 0.55, 0.55, 0.55, 0.12, 0.10, 0.08);\n    ALI_SgLighterBounces(lighter, {});\n{}    ALI_SgInitialize(lighter);\n    ALI_SgAttach(lighter, UM_SG_CELLULA);\n\n",
                s.samples,
                s.bounces,
                s.samples,
                s.bounces,
                subdivide(&s)
            ),
        ),
    };
    let l = |v: f64| f64_lit(v);
    let (lights, sun_var, sun) = if own_sun {
        (
            "an ambient sky (the model's own sun, a\n * KHR_lights_punctual directional light, lights it and casts its shadows)",
            "",
            "",
        )
    } else {
        (
            "an ambient sky, a directional sun",
            ", sun",
            "    sun = ALI_SgCreateNode(UM_SG_LIGHT);\n    ALI_SgLightDirectional(sun, -0.35, 0.55, -0.76, 0.85, 0.82, 0.76);\n    ALI_SgInitialize(sun);\n    ALI_SgAttach(sun, UM_SG_ROOT);\n\n",
        )
    };
    let (camera_what, place, tick) = match fixed {
        None => (
            "a camera that frames the model's bounding box, circling it slowly as time passes"
                .to_string(),
            ORBITING_CAMERA.to_string(),
            ORBIT_TICK,
        ),
        Some(c) => (
            format!("the model's own {}", c.description),
            format!(
                "void place_camera(f64 t)\n{{\n    ALI_SgCamera(camera, {}, {}, {}, {}, {}, {}, {});\n    ALI_SgCameraClip(camera, {}, {});\n}}\n",
                l(c.eye.x),
                l(c.eye.y),
                l(c.eye.z),
                l(c.target.x),
                l(c.target.y),
                l(c.target.z),
                l(c.fov_y_deg),
                l(c.near),
                l(c.far)
            ),
            "",
        ),
    };
    format!(
        r#"/*
 * {qualified}: a view of the imported model {scene_constant}: {lights}
 * and {camera_what}.
 * Generated by `ultraport import`.
 */
#include <math.h>
#include "ali.h"
#include "{header}"

/* The model's bounding box, Z-up, in metres. */
f64 fMin[3] = {{ {}, {}, {} }};
f64 fMax[3] = {{ {}, {}, {} }};

u32 camera;

{place}
void _new_()
{{
    u32 {lighter_var}{sun_var};

{sky_light}{lighter}{sun}    camera = ALI_SgCreateNode(UM_SG_CAMERA);
    place_camera(0.0);
    ALI_SgInitialize(camera);
    ALI_SgAttach(camera, UM_SG_ROOT);

    ALI_InstanceCellula({scene_constant}, true, {});
}}
{tick}"#,
        l(lo.x),
        l(lo.y),
        l(lo.z),
        l(hi.x),
        l(hi.y),
        l(hi.z),
        Trs::IDENTITY.carmina_args()
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_turn_makes_y_up_z_up_and_the_front_face_minus_y() {
        let q = y_up_to_z_up();
        assert!((q * DVec3::Y - DVec3::Z).length() < 1e-12);
        assert!((q * DVec3::Z - DVec3::NEG_Y).length() < 1e-12);
        // Composing the turn into a TRS is exact: R * (T * Q * S) = (R t) (R q) S.
        let trs = Trs {
            translation: DVec3::new(1.0, 2.0, 3.0),
            rotation: DQuat::from_rotation_y(0.3),
            scale: DVec3::new(2.0, -1.5, 0.5),
        };
        let a = DMat4::from_quat(q) * trs.matrix();
        let b = trs.rotated(q).matrix();
        assert!(a.abs_diff_eq(b, 1e-12), "{a} vs {b}");
    }
}
