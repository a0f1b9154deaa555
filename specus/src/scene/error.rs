//! Why a scene-graph message was rejected.
//!
//! Every variant names the message kind (`msg`, from [`SgMessage::kind_name`]) and the node(s)
//! involved, so that a log line is enough to find the offending sender. A rejected message never
//! changes the scene.
//!
//! [`SgMessage::kind_name`]: ermes::SgMessage::kind_name

use ermes::{NodeId, SgNodeKind};

/// A scene-graph message that could not be applied.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SceneError {
    #[error("{msg}: {id} does not exist")]
    UnknownNode { msg: &'static str, id: NodeId },

    #[error("{msg}: {id} already exists")]
    DuplicateId { msg: &'static str, id: NodeId },

    #[error("{msg}: {id} is a {node_kind:?} node but the description is for a {desc_kind:?} node")]
    KindMismatch {
        msg: &'static str,
        id: NodeId,
        node_kind: SgNodeKind,
        desc_kind: SgNodeKind,
    },

    #[error("{msg}: {id} has no description yet (send SetSgNode before InitializeSgNode)")]
    NotSet { msg: &'static str, id: NodeId },

    #[error("{msg}: {id} is not initialized (send InitializeSgNode before attaching)")]
    NotInitialized { msg: &'static str, id: NodeId },

    #[error("{msg}: attaching {child} under {parent} would create a cycle")]
    Cycle {
        msg: &'static str,
        child: NodeId,
        parent: NodeId,
    },

    #[error(
        "{msg}: a {child_kind:?} node ({child}) cannot be attached under a {parent_kind:?} node ({parent})"
    )]
    InvalidParent {
        msg: &'static str,
        child: NodeId,
        child_kind: SgNodeKind,
        parent: NodeId,
        parent_kind: SgNodeKind,
    },

    #[error(
        "{msg}: {parent} already has a {kind:?} node attached ({existing}); detach it before attaching {child}"
    )]
    SlotTaken {
        msg: &'static str,
        parent: NodeId,
        child: NodeId,
        existing: NodeId,
        kind: SgNodeKind,
    },

    #[error(
        "{msg}: {parent} already holds {max} {kind:?} nodes, the most it may; {child} not attached"
    )]
    SlotsFull {
        msg: &'static str,
        parent: NodeId,
        child: NodeId,
        kind: SgNodeKind,
        max: usize,
    },

    #[error("{msg}: {child} is already attached under {parent}; detach it first")]
    AlreadyAttached {
        msg: &'static str,
        child: NodeId,
        parent: NodeId,
    },

    #[error("{msg}: {id} is not attached to any node")]
    NotAttached { msg: &'static str, id: NodeId },

    #[error("{msg}: {id} is the scene root, which cannot be attached, detached or deleted")]
    RootImmutable { msg: &'static str, id: NodeId },

    #[error("{msg}: invalid primitives for {id}: {fault}")]
    InvalidPrimitives {
        msg: &'static str,
        id: NodeId,
        fault: PrimitivesFault,
    },

    #[error("{msg}: invalid texture for {id}: {fault}")]
    InvalidTexture {
        msg: &'static str,
        id: NodeId,
        fault: TextureFault,
    },

    #[error("{msg}: invalid description for {id}: {reason}")]
    InvalidDesc {
        msg: &'static str,
        id: NodeId,
        reason: &'static str,
    },

    #[error("{msg}: invalid ultranaut view: {reason}")]
    InvalidView {
        msg: &'static str,
        reason: &'static str,
    },
}

impl SceneError {
    /// The message kind that was rejected (e.g. `"SetSgNode"`).
    pub fn message_kind(&self) -> &'static str {
        match self {
            SceneError::UnknownNode { msg, .. }
            | SceneError::DuplicateId { msg, .. }
            | SceneError::KindMismatch { msg, .. }
            | SceneError::NotSet { msg, .. }
            | SceneError::NotInitialized { msg, .. }
            | SceneError::Cycle { msg, .. }
            | SceneError::InvalidParent { msg, .. }
            | SceneError::SlotTaken { msg, .. }
            | SceneError::SlotsFull { msg, .. }
            | SceneError::AlreadyAttached { msg, .. }
            | SceneError::NotAttached { msg, .. }
            | SceneError::RootImmutable { msg, .. }
            | SceneError::InvalidPrimitives { msg, .. }
            | SceneError::InvalidTexture { msg, .. }
            | SceneError::InvalidDesc { msg, .. }
            | SceneError::InvalidView { msg, .. } => msg,
        }
    }

    /// The node the error is about (for attach errors, the child; the root for the ultranaut's
    /// view, which belongs to no node).
    pub fn node(&self) -> NodeId {
        match *self {
            SceneError::UnknownNode { id, .. }
            | SceneError::DuplicateId { id, .. }
            | SceneError::KindMismatch { id, .. }
            | SceneError::NotSet { id, .. }
            | SceneError::NotInitialized { id, .. }
            | SceneError::NotAttached { id, .. }
            | SceneError::RootImmutable { id, .. }
            | SceneError::InvalidPrimitives { id, .. }
            | SceneError::InvalidTexture { id, .. }
            | SceneError::InvalidDesc { id, .. } => id,
            SceneError::InvalidView { .. } => NodeId::ROOT,
            SceneError::Cycle { child, .. }
            | SceneError::InvalidParent { child, .. }
            | SceneError::SlotTaken { child, .. }
            | SceneError::SlotsFull { child, .. }
            | SceneError::AlreadyAttached { child, .. } => child,
        }
    }
}

/// What is wrong with a [`PrimitivesDesc`](ermes::PrimitivesDesc).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PrimitivesFault {
    #[error("indices[{at}] = {index} but there are only {vertex_count} vertices")]
    IndexOutOfRange {
        at: usize,
        index: u32,
        vertex_count: usize,
    },

    #[error("{attribute} has {len} entries; expected 0 or {expected} (one per position)")]
    LengthMismatch {
        attribute: &'static str,
        len: usize,
        expected: usize,
    },

    #[error("{attribute}[{vertex}] is not finite")]
    NonFinite {
        attribute: &'static str,
        vertex: usize,
    },

    #[error("tangents[{vertex}] has w = {w}: the bitangent's sign is 1 or -1")]
    TangentSign { vertex: usize, w: f32 },

    #[error("{count} indices is not a multiple of 3 (triangle list)")]
    IndexCountNotTriangles { count: usize },

    #[error("{count} indices is not a multiple of 2 (line list)")]
    IndexCountNotLines { count: usize },
}

/// What is wrong with a [`TextureDesc`](ermes::TextureDesc).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TextureFault {
    #[error("zero-size texture ({width}x{height})")]
    ZeroSize { width: u32, height: u32 },

    #[error("{len} bytes of RGBA8 data for {width}x{height}; expected {expected}")]
    ByteLength {
        len: usize,
        width: u32,
        height: u32,
        expected: u64,
    },

    #[error("it samples UV set {set}; primitives carry sets 0 and 1")]
    UvSet { set: u32 },

    #[error("its UV transform has a value that is not finite")]
    UvTransformNotFinite,
}
