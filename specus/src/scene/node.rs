//! One scene-graph node and the containment rules between node kinds.

use ermes::{NodeId, SgNodeDesc, SgNodeKind};

use super::bounds::BoundingSphere;
use super::hash::ContentKey;

/// A node of the scene graph, as built by the messages so far.
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    pub(crate) kind: SgNodeKind,
    pub(crate) desc: Option<SgNodeDesc>,
    pub(crate) initialized: bool,
    /// Hidden nodes (and their subtrees) are skipped by extraction.
    pub(crate) visible: bool,
    pub(crate) parent: Option<NodeId>,
    /// Children in attach order (the deterministic traversal order).
    pub(crate) children: Vec<NodeId>,
    /// Scene-wide monotonic stamp of the last change to this node's description or lifecycle (not its
    /// attachment: moving a node does not make the renderer re-upload it). A node
    /// re-created under a reused id always gets a larger generation than the node it replaces.
    pub(crate) generation: u64,
    /// Object-space bounds of a primitives node's positions, computed when its description is set.
    pub(crate) bounds: Option<BoundingSphere>,
    /// The content digest of a primitives, material or texture node's description.
    pub(crate) content: Option<ContentKey>,
}

impl Node {
    pub(crate) fn new(kind: SgNodeKind, generation: u64) -> Node {
        Node {
            kind,
            desc: None,
            initialized: false,
            visible: true,
            parent: None,
            children: Vec::new(),
            generation,
            bounds: None,
            content: None,
        }
    }

    /// The content digest of a primitives, material or texture node (`None` for other kinds).
    pub fn content(&self) -> Option<ContentKey> {
        self.content
    }

    /// The object-space bounding sphere of a primitives node (`None` for other kinds or no vertices).
    pub fn bounds(&self) -> Option<BoundingSphere> {
        self.bounds
    }

    pub fn kind(&self) -> SgNodeKind {
        self.kind
    }

    /// The last description set, if any.
    pub fn desc(&self) -> Option<&SgNodeDesc> {
        self.desc.as_ref()
    }

    pub fn is_initialized(&self) -> bool {
        self.initialized
    }

    pub fn is_visible(&self) -> bool {
        self.visible
    }

    pub fn parent(&self) -> Option<NodeId> {
        self.parent
    }

    pub fn children(&self) -> &[NodeId] {
        &self.children
    }

    /// Change stamp: the renderer re-uploads a node's GPU data when this differs from what it holds.
    pub fn generation(&self) -> u64 {
        self.generation
    }
}

/// How many children of one kind a parent may hold.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Slot {
    /// Any number (in attach order).
    Many,
    /// At most one (a mesh's material and primitives, a group's fog).
    One,
    /// At most this many (a material's texture layers).
    UpTo(usize),
}

/// The containment rules: which kind may be attached under which.
///
/// - Group: Group, Mesh, Light, Camera (any number), one Fog, one Projector, one Shadower and one
///   Lighter (its subtree's render state)
/// - Projector: one Texture (the projected image)
/// - Lighter: one Texture (its environment map)
/// - Mesh: one Material, one Primitives
/// - Material: up to [`MAX_TEXTURE_LAYERS`](ermes::MAX_TEXTURE_LAYERS) Textures (layers in attach
///   order)
/// - Primitives, Texture, Light, Camera, Fog: nothing (leaves)
pub(crate) fn slot_for(parent: SgNodeKind, child: SgNodeKind) -> Option<Slot> {
    use SgNodeKind as K;
    match (parent, child) {
        (K::Group, K::Group | K::Mesh | K::Light | K::Camera) => Some(Slot::Many),
        (K::Mesh, K::Material | K::Primitives) => Some(Slot::One),
        (K::Group, K::Fog | K::Projector | K::Shadower | K::Lighter) => Some(Slot::One),
        (K::Projector | K::Lighter, K::Texture) => Some(Slot::One),
        (K::Material, K::Texture) => Some(Slot::UpTo(ermes::MAX_TEXTURE_LAYERS)),
        _ => None,
    }
}
