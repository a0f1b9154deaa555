//! World transforms and the extraction of what a frame draws: drawables, the active camera, lights.
//!
//! Traversal is a depth-first walk from [`NodeId::ROOT`], children in attach order, so the result is
//! deterministic. Only nodes reachable from the root are extracted. Transforms stay in f64 here; the
//! renderer makes them camera-relative before casting to f32.

use ermes::{LightDesc, MaterialDesc, NodeId, SgNodeDesc, SgNodeKind, Transform};
use glam::{DMat4, DQuat, DVec3};

use super::graph::SceneGraph;

/// A mesh element ready to draw: a mesh node with an initialized primitives node attached.
#[derive(Debug, Clone, PartialEq)]
pub struct Drawable {
    pub mesh: NodeId,
    /// Object → world, f64.
    pub world: DMat4,
    /// The attached material node; `None` draws with [`MaterialDesc::default`].
    pub material: Option<NodeId>,
    pub material_desc: MaterialDesc,
    /// The texture attached to the material, if any.
    pub texture: Option<NodeId>,
    pub primitives: NodeId,
}

/// The active camera, in world space (its parents' transforms applied).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtractedCamera {
    pub node: NodeId,
    pub eye: DVec3,
    pub target: DVec3,
    pub up: DVec3,
    pub fov_y_deg: f32,
    pub near: f32,
    pub far: f32,
}

/// A light in world space (a directional light's direction rotated by its parents' transforms).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtractedLight {
    pub node: NodeId,
    pub light: LightDesc,
}

/// Everything a frame needs from the scene.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Extracted {
    pub drawables: Vec<Drawable>,
    /// The first camera met by the DFS from the root.
    pub camera: Option<ExtractedCamera>,
    pub lights: Vec<ExtractedLight>,
}

/// The local matrix of a transform (scale, then rotation, then translation), in f64.
pub fn transform_matrix(t: &Transform) -> DMat4 {
    let [x, y, z, w] = t.rotation.map(f64::from);
    let q = DQuat::from_xyzw(x, y, z, w).normalize();
    DMat4::from_scale_rotation_translation(
        DVec3::from(t.scale.map(f64::from)),
        q,
        DVec3::from(t.translation),
    )
}

fn local_matrix(desc: Option<&SgNodeDesc>) -> DMat4 {
    match desc {
        Some(SgNodeDesc::Group { transform } | SgNodeDesc::Mesh { transform }) => {
            transform_matrix(transform)
        }
        _ => DMat4::IDENTITY,
    }
}

impl SceneGraph {
    /// The node's world matrix: the local transforms of it and its ancestors, composed parent→child
    /// in f64. For a detached subtree this is relative to the subtree's top. `None` if unknown.
    pub fn world_transform(&self, id: NodeId) -> Option<DMat4> {
        let mut m = local_matrix(self.nodes.get(&id)?.desc.as_ref());
        let mut cur = self.nodes.get(&id)?.parent;
        while let Some(p) = cur {
            let node = self.nodes.get(&p)?;
            m = local_matrix(node.desc.as_ref()) * m;
            cur = node.parent;
        }
        Some(m)
    }

    /// The child of `id` of the given kind, if any (mesh slots, material texture).
    fn child_of_kind(&self, id: NodeId, kind: SgNodeKind) -> Option<NodeId> {
        let node = self.nodes.get(&id)?;
        node.children
            .iter()
            .copied()
            .find(|c| self.nodes.get(c).is_some_and(|n| n.kind == kind))
    }

    /// Walks the tree from the root and collects drawables, the active camera and the lights.
    pub fn extract_frame(&self) -> Extracted {
        let mut out = Extracted::default();
        let mut stack = vec![(NodeId::ROOT, DMat4::IDENTITY)];
        while let Some((id, parent_world)) = stack.pop() {
            let Some(node) = self.nodes.get(&id) else {
                continue;
            };
            if !node.visible {
                continue;
            }
            let world = parent_world * local_matrix(node.desc.as_ref());
            match node.desc.as_ref() {
                Some(SgNodeDesc::Mesh { .. }) => self.extract_mesh(id, world, &mut out),
                Some(SgNodeDesc::Camera(c)) if out.camera.is_none() => {
                    out.camera = Some(ExtractedCamera {
                        node: id,
                        eye: world.transform_point3(DVec3::from(c.eye)),
                        target: world.transform_point3(DVec3::from(c.target)),
                        up: world.transform_vector3(DVec3::from(c.up.map(f64::from))),
                        fov_y_deg: c.fov_y_deg,
                        near: c.near,
                        far: c.far,
                    });
                }
                Some(SgNodeDesc::Light(l)) => {
                    let light = match *l {
                        LightDesc::Directional { direction, color } => {
                            let d = world.transform_vector3(DVec3::from(direction.map(f64::from)));
                            let d = d.normalize_or(DVec3::NEG_Z).as_vec3();
                            LightDesc::Directional {
                                direction: d.to_array(),
                                color,
                            }
                        }
                        ambient => ambient,
                    };
                    out.lights.push(ExtractedLight { node: id, light });
                }
                _ => {}
            }
            if matches!(node.kind, SgNodeKind::Group) {
                // Reverse so that the first-attached child is visited first.
                stack.extend(node.children.iter().rev().map(|&c| (c, world)));
            }
        }
        out
    }

    fn extract_mesh(&self, mesh: NodeId, world: DMat4, out: &mut Extracted) {
        let Some(primitives) = self.child_of_kind(mesh, SgNodeKind::Primitives) else {
            return;
        };
        let material = self.child_of_kind(mesh, SgNodeKind::Material);
        let material_desc = match material.and_then(|m| self.nodes.get(&m)?.desc.as_ref()) {
            Some(SgNodeDesc::Material(d)) => *d,
            _ => MaterialDesc::default(),
        };
        let texture = material.and_then(|m| self.child_of_kind(m, SgNodeKind::Texture));
        out.drawables.push(Drawable {
            mesh,
            world,
            material,
            material_desc,
            texture,
            primitives,
        });
    }

    /// The drawables of [`extract_frame`](Self::extract_frame), in DFS order.
    pub fn extract_drawables(&self) -> Vec<Drawable> {
        self.extract_frame().drawables
    }
}
