//! The scene as the Nucleus builds it: node handles owned by tabula instances, descriptions assembled
//! by ALI calls, and the Ermes scene-graph messages they turn into (seed S2).
//!
//! `ALI_SgCreateNode` sends `CreateSgNode` at once; the description calls (`ALI_SgAddVertex`,
//! `ALI_SgMaterialColor`, ...) edit a pending description; `ALI_SgInitialize` sends `SetSgNode` with it
//! and then `InitializeSgNode`; `ALI_SgAttach` sends `AttachSgNodeToSgNode`.

use std::collections::BTreeMap;

use ermes::{
    ApplyMode, CameraDesc, FogDesc, LightDesc, MaterialDesc, NodeId, PrimitivesDesc, SgMessage,
    SgNodeDesc, SgNodeKind, TextureDesc, Transform,
};

/// Who owns a node: the tabula instance (by index) that created it, or the Nucleus itself.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Owner {
    Nucleus,
    Instance(usize),
}

#[derive(Debug)]
struct PendingNode {
    owner: Owner,
    desc: SgNodeDesc,
}

/// Scene-graph state on the Nucleus side and the outgoing messages.
#[derive(Debug, Default)]
pub struct SceneOut {
    next_id: u32,
    nodes: BTreeMap<NodeId, PendingNode>,
    /// The node each node was last attached to.
    parents: BTreeMap<NodeId, NodeId>,
    out: Vec<SgMessage>,
}

fn empty_desc(kind: SgNodeKind) -> SgNodeDesc {
    match kind {
        SgNodeKind::Group => SgNodeDesc::Group {
            transform: Transform::IDENTITY,
        },
        SgNodeKind::Mesh => SgNodeDesc::Mesh {
            transform: Transform::IDENTITY,
        },
        SgNodeKind::Material => SgNodeDesc::Material(MaterialDesc::default()),
        SgNodeKind::Primitives => SgNodeDesc::Primitives(PrimitivesDesc::default()),
        SgNodeKind::Texture => SgNodeDesc::Texture(TextureDesc::default()),
        SgNodeKind::Light => SgNodeDesc::Light(LightDesc::Ambient { color: [0.0; 3] }),
        SgNodeKind::Camera => SgNodeDesc::Camera(CameraDesc::default()),
        SgNodeKind::Fog => SgNodeDesc::Fog(FogDesc::default()),
        SgNodeKind::Projector => SgNodeDesc::Projector(ermes::ProjectorDesc::default()),
        // No light until ALI_SgShadower names one (Specus refuses to render it so).
        SgNodeKind::Shadower => SgNodeDesc::Shadower(ermes::ShadowerDesc::new(NodeId::ROOT)),
        SgNodeKind::Lighter => SgNodeDesc::Lighter(ermes::LighterDesc::default()),
    }
}

impl SceneOut {
    pub fn new() -> Self {
        SceneOut {
            next_id: 1,
            ..Default::default()
        }
    }

    /// Numbers the nodes made from now on from `id` (a part of a distributed Nucleus: its own
    /// range, `crate::nucleus` parts).
    pub fn start_ids_at(&mut self, id: u32) {
        self.next_id = self.next_id.max(id);
    }

    /// Creates a node and sends `CreateSgNode`.
    pub fn create(&mut self, owner: Owner, kind: SgNodeKind) -> NodeId {
        let id = NodeId(self.next_id);
        self.next_id += 1;
        self.nodes.insert(
            id,
            PendingNode {
                owner,
                desc: empty_desc(kind),
            },
        );
        self.out.push(SgMessage::CreateSgNode { id, kind });
        id
    }

    /// The pending description of a node owned by `owner`.
    pub fn desc_mut(&mut self, owner: Owner, id: NodeId) -> Result<&mut SgNodeDesc, String> {
        match self.nodes.get_mut(&id) {
            Some(n) if n.owner == owner => Ok(&mut n.desc),
            Some(_) => Err(format!("{id} belongs to another tabula")),
            None => Err(format!("{id} does not exist")),
        }
    }

    pub fn owner(&self, id: NodeId) -> Option<Owner> {
        self.nodes.get(&id).map(|n| n.owner)
    }

    /// Sends `SetSgNode` with the pending description, then `InitializeSgNode`.
    pub fn initialize(&mut self, owner: Owner, id: NodeId) -> Result<(), String> {
        let desc = self.desc_mut(owner, id)?.clone();
        self.out.push(SgMessage::SetSgNode {
            id,
            desc: Box::new(desc),
        });
        self.out.push(SgMessage::InitializeSgNode { id });
        Ok(())
    }

    /// Sends `SetSgNode` with the pending description again (after the Nucleus re-expressed it).
    pub fn resend(&mut self, owner: Owner, id: NodeId) -> Result<(), String> {
        let desc = self.desc_mut(owner, id)?.clone();
        self.out.push(SgMessage::SetSgNode {
            id,
            desc: Box::new(desc),
        });
        Ok(())
    }

    /// Sends `AttachSgNodeToSgNode`. The child must be the caller's; the parent the caller's, or ROOT.
    pub fn attach(&mut self, owner: Owner, child: NodeId, parent: NodeId) -> Result<(), String> {
        self.desc_mut(owner, child)?;
        if parent != NodeId::ROOT && self.owner(parent) != Some(owner) {
            return Err(format!(
                "cannot attach {child} to {parent}: the parent is not the tabula's own node"
            ));
        }
        self.parents.insert(child, parent);
        self.out
            .push(SgMessage::AttachSgNodeToSgNode { child, parent });
        Ok(())
    }

    /// The node `id` was last attached to.
    pub fn parent(&self, id: NodeId) -> Option<NodeId> {
        self.parents.get(&id).copied()
    }

    /// Sends `SetSgNodeVisible` for one of the caller's nodes.
    pub fn set_visible(&mut self, owner: Owner, id: NodeId, visible: bool) -> Result<(), String> {
        self.desc_mut(owner, id)?;
        self.out.push(SgMessage::SetSgNodeVisible { id, visible });
        Ok(())
    }

    /// Attaches on behalf of the Nucleus, to any parent (used for cellula groups).
    pub fn attach_any(&mut self, child: NodeId, parent: NodeId) {
        self.parents.insert(child, parent);
        self.out
            .push(SgMessage::AttachSgNodeToSgNode { child, parent });
    }

    /// Whether node `id` is a camera.
    pub fn is_camera(&self, id: NodeId) -> bool {
        self.nodes
            .get(&id)
            .is_some_and(|n| matches!(n.desc, SgNodeDesc::Camera(_)))
    }

    /// The nodes `owner` made, in id order.
    pub fn owned_by(&self, owner: Owner) -> Vec<NodeId> {
        self.nodes
            .iter()
            .filter(|(_, n)| n.owner == owner)
            .map(|(&id, _)| id)
            .collect()
    }

    /// Deletes the nodes `ids` (and, in Specus, everything attached below them): one
    /// `DeleteSgNode` for each that is not below another of them.
    pub fn delete_all(&mut self, ids: &[NodeId]) {
        let set: std::collections::BTreeSet<NodeId> = ids.iter().copied().collect();
        for &id in ids {
            let mut covered = false;
            let mut at = self.parents.get(&id).copied();
            let mut steps = 0;
            while let Some(p) = at {
                if set.contains(&p) {
                    covered = true;
                    break;
                }
                at = self.parents.get(&p).copied();
                steps += 1;
                if steps > self.parents.len() {
                    break;
                }
            }
            if !covered && self.nodes.contains_key(&id) {
                self.out.push(SgMessage::DeleteSgNode { id });
            }
        }
        for id in ids {
            self.nodes.remove(id);
            self.parents.remove(id);
        }
    }

    /// Takes the messages produced since the last call.
    pub fn drain(&mut self) -> Vec<SgMessage> {
        std::mem::take(&mut self.out)
    }
}

/// Helpers for the description edits ALI calls make; each returns an error text for a wrong node kind.
pub fn primitives(desc: &mut SgNodeDesc) -> Result<&mut PrimitivesDesc, String> {
    match desc {
        SgNodeDesc::Primitives(p) => Ok(p),
        other => Err(format!(
            "expected a primitives node, found a {:?} node",
            other.kind()
        )),
    }
}

pub fn material(desc: &mut SgNodeDesc) -> Result<&mut MaterialDesc, String> {
    match desc {
        SgNodeDesc::Material(m) => Ok(m),
        other => Err(format!(
            "expected a material node, found a {:?} node",
            other.kind()
        )),
    }
}

pub fn transform(desc: &mut SgNodeDesc) -> Result<&mut Transform, String> {
    match desc {
        SgNodeDesc::Group { transform } | SgNodeDesc::Mesh { transform } => Ok(transform),
        other => Err(format!("a {:?} node has no transform", other.kind())),
    }
}

pub fn apply_mode(index: u32) -> Result<ApplyMode, String> {
    ApplyMode::from_index(i64::from(index))
        .ok_or_else(|| format!("apply mode {index} is not 0..=4"))
}
