//! A scene graph as the messages that rebuild it: what a served world sends a watcher joining late
//! instead of everything it ever published, so the world keeps no history that grows with time.

use ermes::{NodeId, SgMessage};

use super::graph::SceneGraph;

impl SceneGraph {
    /// Messages that, applied in order to a new scene graph, give one with this graph's
    /// [`scene_hash`](SceneGraph::scene_hash): every node created, described and initialized as
    /// it is now (in id order), hidden where hidden, then attached as it is (each parent's
    /// children in their order), then the ultranaut's view.
    pub fn snapshot(&self) -> Vec<SgMessage> {
        let mut out = Vec::with_capacity(self.nodes.len() * 4);
        // In id order (the nodes are kept in a hash map).
        let all: Vec<(NodeId, &super::node::Node)> = self
            .node_ids()
            .filter_map(|id| self.nodes.get(&id).map(|n| (id, n)))
            .collect();
        for &(id, node) in all.iter().filter(|(id, _)| *id != NodeId::ROOT) {
            out.push(SgMessage::CreateSgNode {
                id,
                kind: node.kind,
            });
            if let Some(desc) = &node.desc {
                out.push(SgMessage::SetSgNode {
                    id,
                    desc: Box::new(desc.clone()),
                });
            }
            if node.initialized {
                out.push(SgMessage::InitializeSgNode { id });
            }
        }
        for &(parent, node) in &all {
            for &child in &node.children {
                out.push(SgMessage::AttachSgNodeToSgNode { child, parent });
            }
        }
        for &(id, node) in &all {
            if !node.visible {
                out.push(SgMessage::SetSgNodeVisible { id, visible: false });
            }
        }
        if let Some(view) = self.ultranaut_view() {
            out.push(SgMessage::SetUltranautView {
                view: Some(Box::new(*view)),
            });
        }
        out
    }
}
