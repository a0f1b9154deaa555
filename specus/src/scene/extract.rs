//! World transforms and the extraction of what a frame draws: drawables, the active camera, lights.
//!
//! Traversal is a depth-first walk from [`NodeId::ROOT`], children in attach order, so the result is
//! deterministic. Only nodes reachable from the root are extracted. Transforms stay in f64 here; the
//! renderer makes them camera-relative before casting to f32.
//!
//! **Path-relative (seed C5).** The frame's "world" is the frame of its **anchor**: the group the
//! active camera is attached to ([`SceneGraph::anchor`]), not the root. Every transform is composed
//! along the tree path between the anchor and the node, through their lowest common ancestor
//! ([`SceneGraph::anchored_transform`]): the anchor's ancestors get the inverse of the chain from them
//! down to the anchor, and everything else is composed down from the nearest of those. So the numbers
//! involved are at the scale of the distance between the camera and the object: a 1 cm brick beside
//! the camera on a planet 1.5e11 m from its star, 2.5e20 m from the galaxy's centre, is composed in
//! the planet's frame, and the root's coordinates never enter (in them an f64 step is ~5e4 m).
//! [`Anchoring::Root`] composes from the root instead, as naive engines do (for comparison only).
//!
//! Render state propagates down the tree: a fog node attached to a group applies to every mesh of that
//! group's subtree, the nearest enclosing fog winning. A light lights the subtree of the group it is
//! attached to (one attached to the root lights everything): each drawable carries the mask of the
//! frame's lights in its scope. Positions and directions are in world space.

use ermes::{
    ApplyMode, CameraDesc, FogDesc, LightDesc, MaterialDesc, NodeId, ProjectorDesc, SgNodeDesc,
    SgNodeKind, Transform,
};
use glam::{DMat3, DMat4, DQuat, DVec3};

use super::bounds::BoundingSphere;
use super::graph::SceneGraph;
use super::hash::ContentKey;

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
    /// All textures of the material, in attach order: its colour layers (the first is `texture`) and
    /// its surface maps, as `texture_roles` says.
    pub textures: Vec<NodeId>,
    /// The role of each of `textures` (view textures are colour layers).
    pub texture_roles: Vec<ermes::TextureRole>,
    /// The UV set and transform each of `textures` samples with (view textures: the default).
    pub texture_uvs: Vec<ermes::UvMapping>,
    pub primitives: NodeId,
    /// Content digests of the primitives, the material (`None`: default) and its textures: drawables
    /// with equal digests share GPU resources and are drawn instanced.
    pub primitives_key: ContentKey,
    pub material_key: Option<ContentKey>,
    pub texture_keys: Vec<ContentKey>,
    /// The primitives' bounding sphere in world space (`None`: no vertices).
    pub bounds: Option<BoundingSphere>,
    /// False under a hidden group or mesh: kept (with the state it will have when shown) so that
    /// showing and hiding it again re-extracts nothing, but drawn, cast and picked by nobody.
    /// Only subtrees of groups, meshes, materials, primitives and textures are kept so
    /// ([`SceneGraph::is_plain_subtree`]); others are left out while hidden.
    pub shown: bool,
    /// The fog of the nearest enclosing group that has one.
    pub fog: Option<FogDesc>,
    /// The projector whose subtree it is in.
    pub projector: Option<NodeId>,
    /// How its textures are sampled: its first layer's settings.
    pub sampler: ermes::SamplerDesc,
    /// Bit `i` set: `Extracted::lights[i]` lights this drawable (lights beyond the 64th light
    /// everything).
    pub light_mask: u64,
    /// Bit `s` set: the drawable is in the subtree of `Extracted::shadowers[s]` (it casts and
    /// receives that shadower's shadows).
    pub shadowers: u8,
    /// The index in `Extracted::lighters` of the lighter whose subtree it is in (the nearest
    /// enclosing one), if any.
    pub lighter: Option<usize>,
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

/// A light in world space: directions rotated and positions transformed (in f64) by the light node's
/// parents.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtractedLight {
    pub node: NodeId,
    pub light: LightDesc,
    /// The group whose subtree it lights (the node it is attached to).
    pub scope: NodeId,
}

/// Which frame a frame's transforms are composed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Anchoring {
    /// The frame of the group the active camera is attached to (path-relative, seed C5).
    #[default]
    Camera,
    /// The root's frame: every transform composed from the root (loses precision far from it).
    Root,
}

/// Everything a frame needs from the scene.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Extracted {
    /// The node whose frame every position and matrix here is in (see the module doc).
    pub anchor: NodeId,
    pub drawables: Vec<Drawable>,
    /// The first camera met by the DFS from the root.
    pub camera: Option<ExtractedCamera>,
    pub lights: Vec<ExtractedLight>,
    /// The view textures the drawables sample, once each: (texture node, its content key, what it
    /// shows).
    pub view_textures: Vec<(NodeId, ContentKey, ermes::ViewTextureDesc)>,
    /// The first projector met by the DFS (one projector per frame; drawables in the scope of
    /// another get none).
    pub projector: Option<ExtractedProjector>,
    /// The shadowers met, in DFS order, at most [`ermes::MAX_SHADOWERS`].
    pub shadowers: Vec<ExtractedShadower>,
    /// The lighters met, in DFS order, at most [`ermes::MAX_LIGHTERS`].
    pub lighters: Vec<ExtractedLighter>,
    /// The camera, light and projector nodes met, in DFS order: what [`ExtractCache`] re-reads every
    /// frame.
    ///
    /// [`ExtractCache`]: super::ExtractCache
    pub view_nodes: Vec<NodeId>,
}

/// A shadower (seed D8) and the group whose subtree it shadows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtractedShadower {
    pub node: NodeId,
    pub desc: ermes::ShadowerDesc,
    pub scope: NodeId,
    /// Which of the shadower's cascades this map is (0 when it has one).
    pub cascade: u32,
}

/// A lighter (seed H6), the group whose subtree it lights, and that group's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtractedLighter {
    pub node: NodeId,
    pub desc: ermes::LighterDesc,
    pub scope: NodeId,
    /// The group's frame → the frame's world (the anchor's).
    pub world: DMat4,
    /// The group's directions in the root's frame ([`SceneGraph::root_linear`]): the world of the
    /// sky's up and of the environment map, wherever the camera is anchored.
    pub to_root: DMat3,
    /// The texture node attached to the lighter (its environment map) and its content, if any.
    pub environment: Option<(NodeId, ContentKey)>,
}

/// A texture projector in world space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtractedProjector {
    pub node: NodeId,
    /// Its frustum, as a camera in world space.
    pub view: ExtractedCamera,
    pub apply_mode: ApplyMode,
    /// The texture it projects, and its content key (`None`: no texture attached yet).
    pub texture: Option<(NodeId, ContentKey)>,
}

/// The render state a subtree inherits: the nearest fog, projector, and the enclosing shadowers' bits.
type SubtreeState = (Option<FogDesc>, Option<NodeId>, u8, Option<usize>);

/// The inverse of an affine matrix (linear part inverted, translation carried through it), in f64.
fn inverse_affine(m: &DMat4) -> DMat4 {
    DMat4::from(glam::DAffine3::from_mat4(*m).inverse())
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

pub(crate) fn local_matrix(desc: Option<&SgNodeDesc>) -> DMat4 {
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

    /// How `id`'s frame turns (and scales) directions into the root's: the linear parts of the
    /// local transforms of it and its ancestors, composed. No translation enters, so this holds
    /// at any distance from the root. `None` if unknown.
    pub fn root_linear(&self, id: NodeId) -> Option<DMat3> {
        let linear = |n: &super::node::Node| DMat3::from_mat4(local_matrix(n.desc.as_ref()));
        let mut m = linear(self.nodes.get(&id)?);
        let mut cur = self.nodes.get(&id)?.parent;
        while let Some(p) = cur {
            let node = self.nodes.get(&p)?;
            m = linear(node) * m;
            cur = node.parent;
        }
        Some(m)
    }

    /// The ancestors of `id` from the top down, `id` last.
    fn lineage(&self, id: NodeId) -> Option<Vec<NodeId>> {
        let mut out = vec![id];
        let mut cur = self.nodes.get(&id)?.parent;
        while let Some(p) = cur {
            out.push(p);
            cur = self.nodes.get(&p)?.parent;
            if out.len() > self.nodes.len() {
                return None;
            }
        }
        out.reverse();
        Some(out)
    }

    /// The local transforms of `path[from + 1..]`, composed parent→child.
    fn chain(&self, path: &[NodeId], from: usize) -> DMat4 {
        path.iter().skip(from + 1).fold(DMat4::IDENTITY, |m, id| {
            m * local_matrix(self.nodes.get(id).and_then(|n| n.desc.as_ref()))
        })
    }

    /// The matrix from node `id`'s frame to node `anchor`'s, composed along the tree path through
    /// their lowest common ancestor (never through the root's coordinates unless the root is that
    /// ancestor). `None` if either is unknown or they are in different trees.
    pub fn anchored_transform(&self, anchor: NodeId, id: NodeId) -> Option<DMat4> {
        let (a, b) = (self.lineage(anchor)?, self.lineage(id)?);
        if a.first() != b.first() {
            return None;
        }
        let common = a.iter().zip(&b).take_while(|(x, y)| x == y).count() - 1;
        let up = self.chain(&a, common);
        let down = self.chain(&b, common);
        Some(inverse_affine(&up) * down)
    }

    /// Node `id`'s matrix in the frame of `anchor` composed exactly as
    /// [`extract_frame`](Self::extract_frame) composes it (the same products in the same order, so
    /// the same bits): the lowest common ancestor's matrix into the anchor's frame, then the local
    /// transforms down to `id`. `None` if either is unknown or they are in different trees.
    pub(crate) fn extracted_transform(&self, anchor: NodeId, id: NodeId) -> Option<DMat4> {
        let (a, b) = (self.lineage(anchor)?, self.lineage(id)?);
        if a.first() != b.first() {
            return None;
        }
        let common = a.iter().zip(&b).take_while(|(x, y)| x == y).count() - 1;
        let mut up = DMat4::IDENTITY;
        for &n in a.iter().skip(common + 1).rev() {
            up = local_matrix(self.nodes.get(&n).and_then(|n| n.desc.as_ref())) * up;
        }
        let mut m = inverse_affine(&up);
        for &n in b.iter().skip(common + 1) {
            m *= local_matrix(self.nodes.get(&n).and_then(|n| n.desc.as_ref()));
        }
        Some(m)
    }

    /// The frame the next extraction composes in: the parent of the first visible camera met by
    /// the DFS from the root (the root when there is none), or the root for [`Anchoring::Root`].
    pub fn anchor(&self, anchoring: Anchoring) -> NodeId {
        if anchoring == Anchoring::Root {
            return NodeId::ROOT;
        }
        self.active_camera()
            .and_then(|(id, _)| self.nodes.get(&id))
            .and_then(|n| n.parent)
            .unwrap_or(NodeId::ROOT)
    }

    /// The viewpoint ([`SceneGraph::set_viewpoint`]) if it is a visible camera attached under the
    /// root through visible groups.
    pub(crate) fn viewpoint_camera(&self) -> Option<NodeId> {
        let v = self.viewpoint?;
        let path = self.lineage(v)?;
        let shown = path.first() == Some(&NodeId::ROOT)
            && path
                .iter()
                .all(|id| self.nodes.get(id).is_some_and(|n| n.visible));
        let camera = matches!(
            self.nodes.get(&v).and_then(|n| n.desc.as_ref()),
            Some(SgNodeDesc::Camera(_))
        );
        (shown && camera).then_some(v)
    }

    /// Whether camera `id` is the one a frame looks through, `taken` saying whether an earlier one
    /// of the DFS already is: the viewpoint if there is one, else the first.
    pub(crate) fn takes_view(viewpoint: Option<NodeId>, id: NodeId, taken: bool) -> bool {
        match viewpoint {
            Some(v) => v == id,
            None => !taken,
        }
    }

    /// The active camera: the viewpoint if set and shown, else the first visible camera node met
    /// by the DFS from the root, with its own description (what its owner set, whether or not the
    /// ultranaut holds the view).
    pub fn active_camera(&self) -> Option<(NodeId, &CameraDesc)> {
        if let Some(v) = self.viewpoint_camera()
            && let Some(SgNodeDesc::Camera(c)) = self.nodes.get(&v).and_then(|n| n.desc.as_ref())
        {
            return Some((v, c));
        }
        let mut stack = vec![NodeId::ROOT];
        while let Some(id) = stack.pop() {
            let Some(node) = self.nodes.get(&id).filter(|n| n.visible) else {
                continue;
            };
            if let Some(SgNodeDesc::Camera(c)) = &node.desc {
                return Some((id, c));
            }
            if matches!(node.kind, SgNodeKind::Group) {
                stack.extend(node.children.iter().rev().copied());
            }
        }
        None
    }

    /// The child of `id` of the given kind, if any (mesh slots, material texture).
    fn child_of_kind(&self, id: NodeId, kind: SgNodeKind) -> Option<NodeId> {
        let node = self.nodes.get(&id)?;
        node.children
            .iter()
            .copied()
            .find(|c| self.nodes.get(c).is_some_and(|n| n.kind == kind))
    }

    /// Walks the tree from the root and collects drawables, the active camera and the lights, in
    /// the frame of the anchor chosen by `anchoring` (see the module doc).
    pub fn extract_frame(&self, anchoring: Anchoring) -> Extracted {
        let anchor = self.anchor(anchoring);
        let viewpoint = self.viewpoint_camera();
        // The anchor's ancestors (and itself), each with its matrix into the anchor's frame.
        let mut rebased: Vec<(NodeId, DMat4)> = Vec::new();
        if let Some(path) = self.lineage(anchor) {
            let mut up = DMat4::IDENTITY;
            for (k, &id) in path.iter().enumerate().rev() {
                rebased.push((id, inverse_affine(&up)));
                if k > 0 {
                    up = local_matrix(self.nodes.get(&id).and_then(|n| n.desc.as_ref())) * up;
                }
            }
        }
        let mut out = Extracted {
            anchor,
            ..Extracted::default()
        };
        let mut stack: Vec<(NodeId, DMat4, SubtreeState, bool)> =
            vec![(NodeId::ROOT, DMat4::IDENTITY, (None, None, 0, None), true)];
        while let Some((
            id,
            parent_world,
            (parent_fog, parent_projector, shadowers, lighter),
            shown,
        )) = stack.pop()
        {
            let Some(node) = self.nodes.get(&id) else {
                continue;
            };
            // A hidden plain subtree is kept, not shown (its first hidden node checks it).
            if !node.visible && shown && !self.is_plain_subtree(id) {
                continue;
            }
            let shown = shown && node.visible;
            let world = match rebased.iter().find(|(a, _)| *a == id) {
                Some((_, m)) => *m,
                None => parent_world * local_matrix(node.desc.as_ref()),
            };
            match node.desc.as_ref() {
                Some(SgNodeDesc::Mesh { .. }) => {
                    let state = (parent_fog, parent_projector, shadowers, lighter);
                    self.extract_mesh(id, world, state, shown, &mut out)
                }
                Some(SgNodeDesc::Projector(p)) => {
                    out.view_nodes.push(id);
                    if out.projector.is_none() {
                        out.projector = Some(self.world_projector(id, p, &world));
                    }
                }
                Some(SgNodeDesc::Camera(c)) => {
                    out.view_nodes.push(id);
                    if Self::takes_view(viewpoint, id, out.camera.is_some()) {
                        out.camera = Some(world_camera(id, self.active_view(c), &world));
                    }
                }
                Some(SgNodeDesc::Light(l)) => {
                    out.view_nodes.push(id);
                    let light = world_light(l, &world);
                    let scope = node.parent.unwrap_or(NodeId::ROOT);
                    out.lights.push(ExtractedLight {
                        node: id,
                        light,
                        scope,
                    });
                }
                _ => {}
            }
            if matches!(node.kind, SgNodeKind::Group) {
                let fog = self
                    .child_of_kind(id, SgNodeKind::Fog)
                    .and_then(|f| self.nodes.get(&f))
                    .filter(|n| n.visible)
                    .and_then(|n| match n.desc.as_ref() {
                        Some(SgNodeDesc::Fog(fog)) => Some(*fog),
                        _ => None,
                    })
                    .or(parent_fog);
                let projector = self
                    .child_of_kind(id, SgNodeKind::Projector)
                    .filter(|p| self.nodes.get(p).is_some_and(|n| n.visible))
                    .or(parent_projector);
                let shadowers = shadowers | self.extract_shadower(id, &mut out);
                let lighter = self.extract_lighter(id, &world, &mut out).or(lighter);
                // Reverse so that the first-attached child is visited first.
                stack.extend(
                    node.children
                        .iter()
                        .rev()
                        .map(|&c| (c, world, (fog, projector, shadowers, lighter), shown)),
                );
            }
        }
        self.scope_lights(&mut out);
        out
    }

    /// The visible, described shadower attached to group `group`, added to the frame's shadowers:
    /// its bits, one per cascade (0 when there is none, or when the frame already has
    /// [`ermes::MAX_SHADOWERS`]).
    fn extract_shadower(&self, group: NodeId, out: &mut Extracted) -> u8 {
        let Some(id) = self.child_of_kind(group, SgNodeKind::Shadower) else {
            return 0;
        };
        let Some(node) = self.nodes.get(&id).filter(|n| n.visible) else {
            return 0;
        };
        let Some(SgNodeDesc::Shadower(desc)) = node.desc.as_ref() else {
            return 0;
        };
        // One map per cascade, as many as the frame's slots still allow.
        let mut bits = 0;
        for cascade in 0..desc.cascades.max(1) {
            if out.shadowers.len() >= ermes::MAX_SHADOWERS {
                break;
            }
            out.shadowers.push(ExtractedShadower {
                node: id,
                desc: *desc,
                scope: group,
                cascade,
            });
            bits |= 1 << (out.shadowers.len() - 1);
        }
        bits
    }

    /// Sets each drawable's light mask: the lights attached to one of its mesh's ancestors.
    /// The lighter attached to `group` (visible, and within [`ermes::MAX_LIGHTERS`]): its index.
    fn extract_lighter(&self, group: NodeId, world: &DMat4, out: &mut Extracted) -> Option<usize> {
        let id = self.child_of_kind(group, SgNodeKind::Lighter)?;
        let node = self.nodes.get(&id).filter(|n| n.visible)?;
        let Some(SgNodeDesc::Lighter(desc)) = node.desc.as_ref() else {
            return None;
        };
        if out.lighters.len() >= ermes::MAX_LIGHTERS {
            return None;
        }
        let environment = self.child_of_kind(id, SgNodeKind::Texture).and_then(|t| {
            let n = self.nodes.get(&t)?;
            Some((t, n.content?))
        });
        out.lighters.push(ExtractedLighter {
            node: id,
            desc: *desc,
            scope: group,
            world: *world,
            to_root: self.root_linear(group).unwrap_or(DMat3::IDENTITY),
            environment,
        });
        Some(out.lighters.len() - 1)
    }

    fn scope_lights(&self, out: &mut Extracted) {
        let mut ancestors = Vec::new();
        for d in &mut out.drawables {
            ancestors.clear();
            let mut cur = self.nodes.get(&d.mesh).and_then(|n| n.parent);
            while let Some(p) = cur {
                ancestors.push(p);
                cur = self.nodes.get(&p).and_then(|n| n.parent);
            }
            d.light_mask = 0;
            for (i, l) in out.lights.iter().enumerate() {
                if i >= 64 || ancestors.contains(&l.scope) {
                    d.light_mask |= 1u64.checked_shl(i as u32).unwrap_or(0);
                }
            }
        }
    }

    /// Projector `id` (description `p`, world matrix `world`) in world space.
    pub(crate) fn world_projector(
        &self,
        id: NodeId,
        p: &ProjectorDesc,
        world: &DMat4,
    ) -> ExtractedProjector {
        let texture = self.child_of_kind(id, SgNodeKind::Texture).and_then(|t| {
            let n = self.nodes.get(&t)?;
            Some((t, n.content?))
        });
        ExtractedProjector {
            node: id,
            view: world_camera(id, &p.view, world),
            apply_mode: p.apply_mode,
            texture,
        }
    }

    fn extract_mesh(
        &self,
        mesh: NodeId,
        world: DMat4,
        (fog, projector, shadowers, lighter): SubtreeState,
        shown: bool,
        out: &mut Extracted,
    ) {
        let Some(primitives) = self.child_of_kind(mesh, SgNodeKind::Primitives) else {
            return;
        };
        let material = self.child_of_kind(mesh, SgNodeKind::Material);
        let material_node = material.and_then(|m| self.nodes.get(&m));
        let (material_desc, material_key) = match material_node {
            Some(n) => match n.desc.as_ref() {
                Some(SgNodeDesc::Material(d)) => (*d, n.content),
                _ => (MaterialDesc::default(), None),
            },
            None => (MaterialDesc::default(), None),
        };
        let textures: Vec<NodeId> = material_node.map_or_else(Vec::new, |m| {
            m.children
                .iter()
                .copied()
                .filter(|c| {
                    // Only textures with a description (and so a content key): `textures`,
                    // `texture_roles` and `texture_keys` then run in step.
                    self.nodes
                        .get(c)
                        .is_some_and(|n| n.kind == SgNodeKind::Texture && n.content.is_some())
                })
                .collect()
        });
        let (texture_roles, texture_uvs): (Vec<ermes::TextureRole>, Vec<ermes::UvMapping>) =
            textures
                .iter()
                .map(|t| match self.nodes.get(t).and_then(|n| n.desc.as_ref()) {
                    Some(SgNodeDesc::Texture(d)) => (d.role, d.uv),
                    _ => (ermes::TextureRole::Color, ermes::UvMapping::default()),
                })
                .unzip();
        let texture = textures
            .iter()
            .zip(&texture_roles)
            .find(|(_, r)| **r == ermes::TextureRole::Color)
            .map(|(t, _)| *t);
        let sampler = match texture.and_then(|t| self.nodes.get(&t)?.desc.as_ref()) {
            Some(SgNodeDesc::Texture(t)) => t.sampler,
            Some(SgNodeDesc::ViewTexture(v)) => v.sampler,
            _ => ermes::SamplerDesc::default(),
        };
        let texture_keys = textures
            .iter()
            .filter_map(|t| self.nodes.get(t)?.content)
            .collect();
        for &t in &textures {
            if let Some(n) = self.nodes.get(&t)
                && let (Some(SgNodeDesc::ViewTexture(v)), Some(key)) = (n.desc.as_ref(), n.content)
                && !out.view_textures.iter().any(|(_, k, _)| *k == key)
            {
                out.view_textures.push((t, key, *v));
            }
        }
        let Some(prims) = self.nodes.get(&primitives) else {
            return;
        };
        let Some(primitives_key) = prims.content else {
            return;
        };
        let bounds = prims.bounds.map(|b| b.transformed(&world));
        // Spherical harmonics light surfaces; lines and points are lit directly.
        let triangles = matches!(
            prims.desc.as_ref(),
            Some(SgNodeDesc::Primitives(p)) if p.topology == ermes::Topology::Triangles
        );
        let lighter = lighter.filter(|_| triangles);
        out.drawables.push(Drawable {
            mesh,
            world,
            material,
            material_desc,
            texture,
            textures,
            texture_roles,
            texture_uvs,
            primitives,
            primitives_key,
            material_key,
            texture_keys,
            bounds,
            shown,
            fog,
            light_mask: u64::MAX,
            projector,
            sampler,
            shadowers,
            lighter,
        });
    }

    /// The shown drawables of [`extract_frame`](Self::extract_frame), in DFS order.
    pub fn extract_drawables(&self) -> Vec<Drawable> {
        let mut d = self.extract_frame(Anchoring::Camera).drawables;
        d.retain(|d| d.shown);
        d
    }

    /// Whether `id` and all its ancestors are visible (it may still be detached from the root).
    pub(crate) fn is_shown(&self, mut id: NodeId) -> bool {
        loop {
            let Some(node) = self.nodes.get(&id) else {
                return false;
            };
            if !node.visible {
                return false;
            }
            match node.parent {
                Some(p) => id = p,
                None => return true,
            }
        }
    }

    /// Whether the subtree of `id` holds only groups, meshes, materials, primitives and textures:
    /// hidden, it is extracted but not shown, and showing or hiding it changes nothing else of
    /// the frame (no light, camera, fog, projector, shadower, lighter or view texture).
    pub(crate) fn is_plain_subtree(&self, id: NodeId) -> bool {
        let mut stack = vec![id];
        while let Some(id) = stack.pop() {
            let Some(node) = self.nodes.get(&id) else {
                continue;
            };
            match node.kind {
                SgNodeKind::Group | SgNodeKind::Mesh | SgNodeKind::Material => {}
                SgNodeKind::Primitives => continue,
                SgNodeKind::Texture
                    if node
                        .desc
                        .as_ref()
                        .is_some_and(|d| matches!(d, SgNodeDesc::Texture(_))) =>
                {
                    continue;
                }
                _ => return false,
            }
            stack.extend(node.children.iter().copied());
        }
        true
    }
}

/// A camera description carried to world space by `world` (the camera node's world matrix).
pub(crate) fn world_camera(node: NodeId, c: &CameraDesc, world: &DMat4) -> ExtractedCamera {
    ExtractedCamera {
        node,
        eye: world.transform_point3(DVec3::from(c.eye)),
        target: world.transform_point3(DVec3::from(c.target)),
        up: world.transform_vector3(DVec3::from(c.up.map(f64::from))),
        fov_y_deg: c.fov_y_deg,
        near: c.near,
        far: c.far,
    }
}

/// A light description carried to world space by `world` (the light node's world matrix).
pub(crate) fn world_light(l: &LightDesc, world: &DMat4) -> LightDesc {
    let dir = |d: [f32; 3]| {
        let d = world.transform_vector3(DVec3::from(d.map(f64::from)));
        d.normalize_or(DVec3::NEG_Z).as_vec3().to_array()
    };
    let pos = |p: [f64; 3]| world.transform_point3(DVec3::from(p)).to_array();
    match *l {
        LightDesc::Ambient { color } => LightDesc::Ambient { color },
        LightDesc::Directional { direction, color } => LightDesc::Directional {
            direction: dir(direction),
            color,
        },
        LightDesc::Point {
            position,
            color,
            attenuation,
        } => LightDesc::Point {
            position: pos(position),
            color,
            attenuation,
        },
        LightDesc::Spot {
            position,
            direction,
            color,
            cutoff_deg,
            exponent,
            attenuation,
        } => LightDesc::Spot {
            position: pos(position),
            direction: dir(direction),
            color,
            cutoff_deg,
            exponent,
            attenuation,
        },
    }
}
