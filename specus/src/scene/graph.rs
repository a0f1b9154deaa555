//! The scene graph and the message lifecycle: Create → Set → Initialize → Attach, Detach, Delete.
//!
//! Every message is validated in full before anything is mutated, so a rejected message leaves the
//! scene exactly as it was.

use std::collections::VecDeque;

use rustc_hash::FxHashMap;
use std::sync::atomic::{AtomicU64, Ordering};

use ermes::{CameraDesc, NodeId, SgMessage, SgNodeDesc, SgNodeKind, Transform};

use super::bounds::BoundingSphere;
use super::error::SceneError;
use super::hash::content_key;
use super::node::{Node, Slot, slot_for};
use super::validate::{DescFault, validate_desc};

/// Gives every scene graph (and every clone) its own identity, for caches keyed by revision.
static NEXT_IDENTITY: AtomicU64 = AtomicU64::new(1);

/// The scene graph of one Ultraport instance, built only from [`SgMessage`]s.
#[derive(Debug)]
pub struct SceneGraph {
    /// Ordered by id so that iteration (hashing, sweeps) is deterministic.
    /// By id (a hash map: the extraction looks every node up by id; what must follow the ids'
    /// order, the snapshot and [`SceneGraph::node_ids`], sorts them).
    pub(crate) nodes: FxHashMap<NodeId, Node>,
    /// Scene-wide change counter; each change stamps the changed node with the next value.
    generation: u64,
    /// Counts accepted messages that can change what extraction finds besides camera and light
    /// descriptions (see [`revision`](Self::revision)).
    revision: u64,
    /// Unique per graph and per clone: a revision means something only together with it.
    identity: u64,
    /// The ultranaut's view, when it has taken the active camera (`SetUltranautView`).
    ultranaut: Option<CameraDesc>,
    /// The camera this graph's renderer looks through instead of the first one
    /// ([`set_viewpoint`](Self::set_viewpoint)); not part of the scene.
    pub(crate) viewpoint: Option<NodeId>,
    /// The groups and meshes whose transform or visibility alone changed since the last revision,
    /// oldest first (at most [`MOVE_LOG`]; see [`moves_since`](Self::moves_since)).
    moves: VecDeque<Move>,
    /// The sequence number of `moves[0]`.
    moves_first: u64,
}

/// How many moves the graph remembers: an extraction cache further behind re-extracts.
pub const MOVE_LOG: usize = 1 << 16;

/// A group or mesh that moved or was shown or hidden, with nothing else changed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Move {
    pub node: NodeId,
    /// Shown or hidden (else its transform changed).
    pub toggled: bool,
}

/// What a message changes for extraction.
enum Change {
    /// Nothing extraction sees (a repeated visibility or initialization, an equal description).
    Nothing,
    /// A camera or light description, or the ultranaut's view: re-read every frame.
    View,
    /// The transform or visibility of a group or mesh: the drawables under it move, or are shown
    /// or hidden.
    Moved(Move),
    /// Anything else.
    Structure,
}

impl Clone for SceneGraph {
    /// A clone is a new graph: same content, its own [`identity`](SceneGraph::identity).
    fn clone(&self) -> Self {
        SceneGraph {
            nodes: self.nodes.clone(),
            generation: self.generation,
            revision: self.revision,
            identity: NEXT_IDENTITY.fetch_add(1, Ordering::Relaxed),
            ultranaut: self.ultranaut,
            viewpoint: self.viewpoint,
            moves: self.moves.clone(),
            moves_first: self.moves_first,
        }
    }
}

impl Default for SceneGraph {
    fn default() -> Self {
        Self::new()
    }
}

impl SceneGraph {
    /// A scene holding only [`NodeId::ROOT`], an initialized identity Group.
    pub fn new() -> SceneGraph {
        let mut root = Node::new(SgNodeKind::Group, 0);
        root.desc = Some(SgNodeDesc::Group {
            transform: Transform::IDENTITY,
        });
        root.initialized = true;
        let mut nodes = FxHashMap::default();
        nodes.insert(NodeId::ROOT, root);
        SceneGraph {
            nodes,
            generation: 0,
            revision: 0,
            identity: NEXT_IDENTITY.fetch_add(1, Ordering::Relaxed),
            ultranaut: None,
            viewpoint: None,
            moves: VecDeque::new(),
            moves_first: 0,
        }
    }

    /// Looks through camera node `camera` instead of the first visible camera of the DFS (a
    /// visitor's avatar's camera, `ultraport watch --avatar`), while it exists, is a visible camera
    /// and is attached under the root; `None`: the first camera again. A local choice of this
    /// graph's viewer, like the image size: no message sets it and the scene hash leaves it out.
    pub fn set_viewpoint(&mut self, camera: Option<NodeId>) {
        if self.viewpoint != camera {
            self.viewpoint = camera;
            self.revision += 1;
        }
    }

    /// The node with this id, if it exists (attached or not).
    pub fn node(&self, id: NodeId) -> Option<&Node> {
        self.nodes.get(&id)
    }

    pub fn contains(&self, id: NodeId) -> bool {
        self.nodes.contains_key(&id)
    }

    /// The number of live nodes, the root included.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Always false: the root always exists.
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// All live node ids, in no particular order (no sort, for who visits them all alike).
    pub(crate) fn node_ids_any_order(&self) -> impl Iterator<Item = NodeId> + '_ {
        self.nodes.keys().copied()
    }

    /// All live node ids, ascending.
    pub fn node_ids(&self) -> impl Iterator<Item = NodeId> + '_ {
        let mut ids: Vec<NodeId> = self.nodes.keys().copied().collect();
        ids.sort_unstable();
        ids.into_iter()
    }

    /// The scene-wide change counter: it grows on every accepted message that changes the scene.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The extraction revision: it grows on every accepted message that changes what extraction
    /// finds, except a new description of a camera or light node (those
    /// [`ExtractCache`](super::ExtractCache) re-reads every frame) and a new transform of a group
    /// or mesh that was already described and initialized, or a group or mesh shown or hidden (a
    /// move, logged for [`moves_since`](Self::moves_since)), so that a moving camera, a few moving
    /// cars or generation hiding a few windows do not make the renderer re-extract ten thousand
    /// meshes. A message that changes nothing (the same visibility, a second initialization, an
    /// equal description) does not count.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// The sequence number the next move will get: [`moves_since`](Self::moves_since) of it is
    /// empty.
    pub fn move_seq(&self) -> u64 {
        self.moves_first + self.moves.len() as u64
    }

    /// The groups and meshes moved (their transform alone set anew) or shown or hidden since move
    /// `seq` at this revision, in order, repeats included; `None` when the log no longer reaches
    /// back that far.
    pub fn moves_since(&self, seq: u64) -> Option<impl Iterator<Item = Move> + '_> {
        let skip = seq.checked_sub(self.moves_first)?;
        Some(self.moves.iter().copied().skip(skip as usize))
    }

    /// What `msg` would change for extraction, judged before it is applied.
    fn change_of(&self, msg: &SgMessage) -> Change {
        let node = |id: &NodeId| self.nodes.get(id);
        match msg {
            SgMessage::SetUltranautView { .. } => Change::View,
            SgMessage::InitializeSgNode { id } if node(id).is_some_and(|n| n.initialized) => {
                Change::Nothing
            }
            SgMessage::SetSgNodeVisible { id, visible } => match node(id) {
                Some(n) if n.visible == *visible => Change::Nothing,
                Some(n) if matches!(n.kind, SgNodeKind::Group | SgNodeKind::Mesh) => {
                    Change::Moved(Move {
                        node: *id,
                        toggled: true,
                    })
                }
                _ => Change::Structure,
            },
            SgMessage::SetSgNode { id, desc } => match (desc.as_ref(), node(id)) {
                (SgNodeDesc::Camera(_) | SgNodeDesc::Light(_), _) => Change::View,
                (_, Some(n)) if n.initialized && n.desc.as_ref() == Some(desc.as_ref()) => {
                    Change::Nothing
                }
                (
                    SgNodeDesc::Group { transform: new } | SgNodeDesc::Mesh { transform: new },
                    Some(n),
                ) if n.initialized && n.kind == desc.kind() => match &n.desc {
                    Some(SgNodeDesc::Group { transform } | SgNodeDesc::Mesh { transform })
                        if transform == new =>
                    {
                        Change::Nothing
                    }
                    Some(_) => Change::Moved(Move {
                        node: *id,
                        toggled: false,
                    }),
                    None => Change::Structure,
                },
                _ => Change::Structure,
            },
            _ => Change::Structure,
        }
    }

    /// This graph's identity, unique among the graphs (and clones) of the process, so that a cache of
    /// one graph's extraction is never taken for another's at the same revision.
    pub fn identity(&self) -> u64 {
        self.identity
    }

    /// Applies one message, or rejects it and leaves the scene unchanged.
    pub fn apply(&mut self, msg: &SgMessage) -> Result<(), SceneError> {
        let change = self.change_of(msg);
        self.apply_inner(msg)?;
        match change {
            Change::Nothing | Change::View => {}
            Change::Moved(m) => {
                if self.moves.len() == MOVE_LOG {
                    self.moves.pop_front();
                    self.moves_first += 1;
                }
                self.moves.push_back(m);
            }
            Change::Structure => {
                self.revision += 1;
                // A new revision re-extracts everything: the moves before it are moot.
                self.moves_first = self.move_seq();
                self.moves.clear();
            }
        }
        Ok(())
    }

    fn apply_inner(&mut self, msg: &SgMessage) -> Result<(), SceneError> {
        let m = msg.kind_name();
        match msg {
            SgMessage::CreateSgNode { id, kind } => self.create(m, *id, *kind),
            SgMessage::SetSgNode { id, desc } => self.set(m, *id, desc),
            SgMessage::InitializeSgNode { id } => self.initialize(m, *id),
            SgMessage::AttachSgNodeToSgNode { child, parent } => self.attach(m, *child, *parent),
            SgMessage::DetachSgNode { id } => self.detach(m, *id),
            SgMessage::DeleteSgNode { id } => self.delete(m, *id),
            SgMessage::SetSgNodeVisible { id, visible } => self.set_visible(m, *id, *visible),
            SgMessage::SetUltranautView { view } => {
                if let Some(c) = view {
                    super::validate::validate_camera(c)
                        .map_err(|reason| SceneError::InvalidView { msg: m, reason })?;
                }
                self.ultranaut = view.as_deref().copied();
                Ok(())
            }
        }
    }

    /// The ultranaut's view, if it has taken the active camera (see `SetUltranautView`).
    pub fn ultranaut_view(&self) -> Option<&CameraDesc> {
        self.ultranaut.as_ref()
    }

    /// What the active camera node `c` shows: the ultranaut's view while it holds one.
    pub(crate) fn active_view<'a>(&'a self, c: &'a CameraDesc) -> &'a CameraDesc {
        self.ultranaut.as_ref().unwrap_or(c)
    }

    /// Applies messages in order, stopping at the first rejected one (earlier ones stay applied).
    pub fn apply_all<'a>(
        &mut self,
        msgs: impl IntoIterator<Item = &'a SgMessage>,
    ) -> Result<(), SceneError> {
        msgs.into_iter().try_for_each(|m| self.apply(m))
    }

    /// The direct-API equivalent of the four messages that bring a node to life: creates node `id`
    /// of `desc`'s kind, sets `desc`, initializes it and attaches it under `parent`. Stops at the first
    /// step refused (earlier steps stay applied, as with [`Self::apply_all`]).
    pub fn add_node(
        &mut self,
        id: NodeId,
        desc: SgNodeDesc,
        parent: NodeId,
    ) -> Result<(), SceneError> {
        let kind = desc.kind();
        self.apply_all(&[
            SgMessage::CreateSgNode { id, kind },
            SgMessage::SetSgNode {
                id,
                desc: Box::new(desc),
            },
            SgMessage::InitializeSgNode { id },
            SgMessage::AttachSgNodeToSgNode { child: id, parent },
        ])
    }

    fn bump(&mut self) -> u64 {
        self.generation += 1;
        self.generation
    }

    fn get(&self, msg: &'static str, id: NodeId) -> Result<&Node, SceneError> {
        self.nodes
            .get(&id)
            .ok_or(SceneError::UnknownNode { msg, id })
    }

    fn create(
        &mut self,
        msg: &'static str,
        id: NodeId,
        kind: SgNodeKind,
    ) -> Result<(), SceneError> {
        if self.nodes.contains_key(&id) {
            return Err(SceneError::DuplicateId { msg, id });
        }
        let g = self.bump();
        self.nodes.insert(id, Node::new(kind, g));
        Ok(())
    }

    fn set(&mut self, msg: &'static str, id: NodeId, desc: &SgNodeDesc) -> Result<(), SceneError> {
        let node = self.get(msg, id)?;
        if node.kind != desc.kind() {
            return Err(SceneError::KindMismatch {
                msg,
                id,
                node_kind: node.kind,
                desc_kind: desc.kind(),
            });
        }
        validate_desc(desc).map_err(|fault| match fault {
            DescFault::Primitives(fault) => SceneError::InvalidPrimitives { msg, id, fault },
            DescFault::Texture(fault) => SceneError::InvalidTexture { msg, id, fault },
            DescFault::Other(reason) => SceneError::InvalidDesc { msg, id, reason },
        })?;
        let g = self.bump();
        if let Some(node) = self.nodes.get_mut(&id) {
            node.bounds = match desc {
                SgNodeDesc::Primitives(p) => BoundingSphere::from_primitives(p),
                _ => None,
            };
            node.content = match desc {
                SgNodeDesc::Primitives(_)
                | SgNodeDesc::Material(_)
                | SgNodeDesc::Texture(_)
                | SgNodeDesc::ViewTexture(_) => Some(content_key(desc)),
                _ => None,
            };
            node.desc = Some(desc.clone());
            node.generation = g;
        }
        Ok(())
    }

    fn initialize(&mut self, msg: &'static str, id: NodeId) -> Result<(), SceneError> {
        let node = self.get(msg, id)?;
        if node.desc.is_none() {
            return Err(SceneError::NotSet { msg, id });
        }
        if node.initialized {
            return Ok(()); // idempotent
        }
        let g = self.bump();
        if let Some(node) = self.nodes.get_mut(&id) {
            node.initialized = true;
            node.generation = g;
        }
        Ok(())
    }

    /// True when `ancestor` is `id` or one of its ancestors.
    pub(crate) fn is_ancestor_or_self(&self, ancestor: NodeId, mut id: NodeId) -> bool {
        loop {
            if id == ancestor {
                return true;
            }
            match self.nodes.get(&id).and_then(|n| n.parent) {
                Some(p) => id = p,
                None => return false,
            }
        }
    }

    fn attach(
        &mut self,
        msg: &'static str,
        child: NodeId,
        parent: NodeId,
    ) -> Result<(), SceneError> {
        if child == NodeId::ROOT {
            return Err(SceneError::RootImmutable { msg, id: child });
        }
        let c = self.get(msg, child)?;
        let p = self.get(msg, parent)?;
        if !c.initialized {
            return Err(SceneError::NotInitialized { msg, id: child });
        }
        if !p.initialized {
            return Err(SceneError::NotInitialized { msg, id: parent });
        }
        if let Some(current) = c.parent {
            return Err(SceneError::AlreadyAttached {
                msg,
                child,
                parent: current,
            });
        }
        let slot = slot_for(p.kind, c.kind).ok_or(SceneError::InvalidParent {
            msg,
            child,
            child_kind: c.kind,
            parent,
            parent_kind: p.kind,
        })?;
        if self.is_ancestor_or_self(child, parent) {
            return Err(SceneError::Cycle { msg, child, parent });
        }
        if let Slot::UpTo(max) = slot {
            let held = p
                .children
                .iter()
                .filter(|id| self.nodes.get(id).is_some_and(|n| n.kind == c.kind))
                .count();
            if held >= max {
                return Err(SceneError::SlotsFull {
                    msg,
                    parent,
                    child,
                    kind: c.kind,
                    max,
                });
            }
        }
        if slot == Slot::One {
            let existing = p
                .children
                .iter()
                .copied()
                .find(|id| self.nodes.get(id).is_some_and(|n| n.kind == c.kind));
            if let Some(existing) = existing {
                return Err(SceneError::SlotTaken {
                    msg,
                    parent,
                    child,
                    existing,
                    kind: c.kind,
                });
            }
        }
        self.bump();
        // Structure changes bump only the scene-wide counter: a node's own generation tracks its
        // content, so re-attaching a texture does not re-upload it.
        if let Some(c) = self.nodes.get_mut(&child) {
            c.parent = Some(parent);
        }
        if let Some(p) = self.nodes.get_mut(&parent) {
            p.children.push(child);
        }
        Ok(())
    }

    fn unlink(&mut self, child: NodeId) {
        let parent = self.nodes.get_mut(&child).and_then(|c| c.parent.take());
        if let Some(p) = parent.and_then(|p| self.nodes.get_mut(&p)) {
            p.children.retain(|&c| c != child);
        }
    }

    fn set_visible(
        &mut self,
        msg: &'static str,
        id: NodeId,
        visible: bool,
    ) -> Result<(), SceneError> {
        if id == NodeId::ROOT {
            return Err(SceneError::RootImmutable { msg, id });
        }
        self.get(msg, id)?;
        if let Some(node) = self.nodes.get_mut(&id) {
            node.visible = visible;
        }
        Ok(())
    }

    fn detach(&mut self, msg: &'static str, id: NodeId) -> Result<(), SceneError> {
        if id == NodeId::ROOT {
            return Err(SceneError::RootImmutable { msg, id });
        }
        if self.get(msg, id)?.parent.is_none() {
            return Err(SceneError::NotAttached { msg, id });
        }
        self.bump();
        self.unlink(id);
        Ok(())
    }

    fn delete(&mut self, msg: &'static str, id: NodeId) -> Result<(), SceneError> {
        if id == NodeId::ROOT {
            return Err(SceneError::RootImmutable { msg, id });
        }
        self.get(msg, id)?;
        self.bump();
        self.unlink(id);
        let mut stack = vec![id];
        while let Some(n) = stack.pop() {
            if let Some(node) = self.nodes.remove(&n) {
                stack.extend(node.children);
            }
        }
        Ok(())
    }
}
