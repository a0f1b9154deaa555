//! The scene-graph family of ALI calls (seed S2): creating nodes, their transforms, materials,
//! textures, geometry, ambient and directional lights, the camera (kept in its cellula's frame when
//! attached to it, [`camera_in`]), initializing, showing and attaching. Their signatures are in
//! [`crate::ali::ALI_FUNCTIONS`]; the other families live in the `ali_*` files beside this one.

use ermes::{CameraDesc, LightDesc, SgNodeDesc, SgNodeKind};
use psaltria::Value;
use tabularium::Serial;

use crate::ali::{AliCall, AliFn, f, finite, u};
use crate::cellula_frame::CellulaFrame;
use crate::scene_out::{self, Owner};

impl AliCall<'_> {
    /// One call of the scene-graph family.
    pub(crate) fn scene_call(&mut self, function: AliFn, a: &[Value]) -> Result<Value, String> {
        match function {
            AliFn::SgCreateNode => {
                let kind = match u(a, 0) {
                    0 => SgNodeKind::Group,
                    1 => SgNodeKind::Mesh,
                    2 => SgNodeKind::Material,
                    3 => SgNodeKind::Primitives,
                    4 => SgNodeKind::Texture,
                    5 => SgNodeKind::Light,
                    6 => SgNodeKind::Camera,
                    7 => SgNodeKind::Fog,
                    8 => SgNodeKind::Projector,
                    9 => SgNodeKind::Shadower,
                    10 => SgNodeKind::Lighter,
                    k => {
                        return Err(format!(
                            "node kind {k} is not one of UM_SG_GROUP..UM_SG_LIGHTER"
                        ));
                    }
                };
                let owner = self.owner();
                return Ok(Value::U32(self.state.scene.create(owner, kind).0));
            }
            AliFn::SgSetTranslation => {
                let t = [f(a, 1), f(a, 2), f(a, 3)];
                finite(&t, "the translation")?;
                scene_out::transform(self.desc(u(a, 0))?)?.translation = t;
            }
            AliFn::SgMaterialColor => {
                let c = [
                    f(a, 2) as f32,
                    f(a, 3) as f32,
                    f(a, 4) as f32,
                    f(a, 5) as f32,
                ];
                finite(&c.map(f64::from), "a colour")?;
                let m = scene_out::material(self.desc(u(a, 0))?)?;
                match u(a, 1) {
                    0 => m.ambient = [c[0], c[1], c[2]],
                    1 => m.diffuse = c,
                    2 => m.specular = [c[0], c[1], c[2]],
                    3 => m.emissive = [c[0], c[1], c[2]],
                    w => {
                        return Err(format!(
                            "material colour {w} is not one of UM_SG_AMBIENT..UM_SG_EMISSIVE"
                        ));
                    }
                }
            }
            AliFn::SgMaterialShininess => {
                let s = f(a, 1);
                finite(&[s], "the shininess")?;
                scene_out::material(self.desc(u(a, 0))?)?.shininess = s as f32;
            }
            AliFn::SgMaterialApplyMode => {
                let mode = scene_out::apply_mode(u(a, 1))?;
                scene_out::material(self.desc(u(a, 0))?)?.apply_mode = mode;
            }
            AliFn::SgTextureFromTabula => {
                let tex = self.texture(Serial(u64::from(u(a, 1))))?;
                match self.desc(u(a, 0))? {
                    SgNodeDesc::Texture(t) => {
                        // The image and its sampler come from the tabula; the role stays.
                        let role = t.role;
                        *t = (*tex).clone();
                        t.role = role;
                    }
                    other => {
                        return Err(format!(
                            "expected a texture node, found a {:?} node",
                            other.kind()
                        ));
                    }
                }
            }
            AliFn::SgAddVertex => {
                let v: Vec<f64> = (1..9).map(|i| f(a, i)).collect();
                finite(&v, "vertex attributes")?;
                let p = scene_out::primitives(self.desc(u(a, 0))?)?;
                let index = u32::try_from(p.positions.len())
                    .map_err(|_| "too many vertices".to_string())?;
                p.positions.push([v[0] as f32, v[1] as f32, v[2] as f32]);
                p.normals.push([v[3] as f32, v[4] as f32, v[5] as f32]);
                p.uvs.push([v[6] as f32, v[7] as f32]);
                if !p.colors.is_empty() {
                    p.colors.push([1.0; 4]);
                }
                return Ok(Value::U32(index));
            }
            AliFn::SgAddTriangle => {
                let tri = [u(a, 1), u(a, 2), u(a, 3)];
                let p = scene_out::primitives(self.desc(u(a, 0))?)?;
                let n = p.positions.len();
                if let Some(bad) = tri.iter().find(|&&i| i as usize >= n) {
                    return Err(format!(
                        "vertex index {bad} out of range (the node has {n} vertices)"
                    ));
                }
                p.indices.extend_from_slice(&tri);
            }
            AliFn::SgLightAmbient => {
                let color = [f(a, 1) as f32, f(a, 2) as f32, f(a, 3) as f32];
                finite(&color.map(f64::from), "a colour")?;
                match self.desc(u(a, 0))? {
                    SgNodeDesc::Light(l) => *l = LightDesc::Ambient { color },
                    other => {
                        return Err(format!(
                            "expected a light node, found a {:?} node",
                            other.kind()
                        ));
                    }
                }
            }
            AliFn::SgLightDirectional => {
                let v: Vec<f32> = (1..7).map(|i| f(a, i) as f32).collect();
                finite(
                    &v.iter().map(|&x| f64::from(x)).collect::<Vec<_>>(),
                    "the light",
                )?;
                if v[0] == 0.0 && v[1] == 0.0 && v[2] == 0.0 {
                    return Err("a directional light needs a non-zero direction".into());
                }
                match self.desc(u(a, 0))? {
                    SgNodeDesc::Light(l) => {
                        *l = LightDesc::Directional {
                            direction: [v[0], v[1], v[2]],
                            color: [v[3], v[4], v[5]],
                        }
                    }
                    other => {
                        return Err(format!(
                            "expected a light node, found a {:?} node",
                            other.kind()
                        ));
                    }
                }
            }
            AliFn::SgCamera => {
                let v: Vec<f64> = (1..8).map(|i| f(a, i)).collect();
                finite(&v, "the camera")?;
                let fov = v[6] as f32;
                if !(1.0..=179.0).contains(&fov) {
                    return Err(format!(
                        "camera field of view {fov} is not within 1..179 degrees"
                    ));
                }
                let node = self.node(u(a, 0));
                self.state.ultranaut = Some((self.caller, [v[0], v[1], v[2]]));
                let local = ([v[0], v[1], v[2]], [v[3], v[4], v[5]]);
                let cellula = self.cellula_frame;
                // Attached to the caller's cellula (or not yet attached), the camera stays in its
                // frame (path-relative: Specus composes from there); attached anywhere else its eye
                // is composed into the root's.
                let local_frame = self
                    .state
                    .scene
                    .parent(node)
                    .is_none_or(|p| p == self.cellula_group);
                let frame = if local_frame {
                    CellulaFrame::ROOT
                } else {
                    cellula
                };
                let (eye, target, up) = camera_in(frame, local)?;
                self.state.cameras.insert(node, (local.0, local.1, cellula));
                match self.desc(u(a, 0))? {
                    SgNodeDesc::Camera(c) => {
                        *c = CameraDesc {
                            eye,
                            target,
                            up,
                            fov_y_deg: fov,
                            ..CameraDesc::default()
                        }
                    }
                    other => {
                        return Err(format!(
                            "expected a camera node, found a {:?} node",
                            other.kind()
                        ));
                    }
                }
            }
            AliFn::SgInitialize => {
                let owner = self.owner();
                let id = self.node(u(a, 0));
                self.state.scene.initialize(owner, id)?;
            }
            AliFn::SgSetVisible => {
                let id = self.node(u(a, 0));
                // A tabula may hide its own cellula (owned by the Nucleus) as well as its nodes.
                let owner = if id == self.cellula_group {
                    Owner::Nucleus
                } else {
                    self.owner()
                };
                self.state.scene.set_visible(owner, id, u(a, 1) != 0)?;
            }
            AliFn::SgAttach => {
                let owner = self.owner();
                let (child, parent) = (self.node(u(a, 0)), self.node(u(a, 1)));
                if parent == self.cellula_group {
                    self.state.scene.desc_mut(owner, child)?;
                    self.state.scene.attach_any(child, parent);
                } else {
                    self.state.scene.attach(owner, child, parent)?;
                }
                // A placed camera is re-expressed in its new parent's frame.
                if let Some(&(eye, target, cellula)) = self.state.cameras.get(&child) {
                    let frame = if parent == self.cellula_group {
                        CellulaFrame::ROOT
                    } else {
                        cellula
                    };
                    let (eye, target, up) = camera_in(frame, (eye, target))?;
                    let mut changed = false;
                    if let SgNodeDesc::Camera(c) = self.state.scene.desc_mut(owner, child)? {
                        changed = (c.eye, c.target, c.up) != (eye, target, up);
                        (c.eye, c.target, c.up) = (eye, target, up);
                    }
                    if changed {
                        self.state.scene.resend(owner, child)?;
                    }
                }
            }
            _ => return Err(format!("{function:?} is not a scene-graph call")),
        }
        Ok(Value::Void)
    }
}

/// A camera's eye, target and up vector, as its description holds them.
type CameraPlacement = ([f64; 3], [f64; 3], [f32; 3]);

/// A camera's eye and target given in a cellula's frame, expressed through `frame` (the identity
/// for a camera attached to that cellula), with its up vector (the cellula's Z); refused when eye
/// and target coincide or the view runs along the up axis.
fn camera_in(
    frame: CellulaFrame,
    (eye, target): ([f64; 3], [f64; 3]),
) -> Result<CameraPlacement, String> {
    let (eye, target) = (frame.point(eye), frame.point(target));
    if eye == target {
        return Err("the camera eye and target coincide".into());
    }
    let d = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
    let up = frame.vector([0.0, 0.0, 1.0]);
    let along_up = match frame.linear {
        None => d[0].hypot(d[1]) <= 1e-9 * d[2].abs(),
        Some(_) => {
            let c = [
                d[1] * up[2] - d[2] * up[1],
                d[2] * up[0] - d[0] * up[2],
                d[0] * up[1] - d[1] * up[0],
            ];
            let len = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            len(c) <= 1e-9 * len(d) * len(up)
        }
    };
    if along_up {
        return Err("the camera looks straight up or down, along its up axis (Z)".into());
    }
    let up = match frame.linear {
        None => CameraDesc::default().up,
        Some(_) => up.map(|x| x as f32),
    };
    Ok((eye, target, up))
}
