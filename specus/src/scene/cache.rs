//! Extraction kept between frames: the drawables (world matrices, bounds, render state, content keys)
//! are extracted again only when the scene's [`revision`](SceneGraph::revision) changed; the camera and
//! the lights, which move every frame, are re-read from their nodes each frame (their world transforms
//! recomposed in f64 through their parents).

use ermes::{NodeId, SgNodeDesc};

use super::extract::{Anchoring, Extracted, ExtractedLight, world_camera, world_light};
use super::graph::SceneGraph;

/// A frame's extraction, reused while the scene's structure and meshes do not change.
#[derive(Debug, Clone, Default)]
pub struct ExtractCache {
    /// The (identity, revision) of the graph extracted.
    revision: Option<(u64, u64)>,
    anchoring: Anchoring,
    extracted: Extracted,
}

impl ExtractCache {
    /// Brings the cache up to date with `scene`; returns true when the drawables were re-extracted
    /// (so anything derived from them must be rebuilt).
    /// A camera re-parented into another group moves the anchor, and re-extracts everything.
    pub fn refresh(&mut self, scene: &SceneGraph, anchoring: Anchoring) -> bool {
        let now = (scene.identity(), scene.revision());
        if self.revision == Some(now) && self.anchoring == anchoring {
            let anchor = self.current_anchor(scene, anchoring);
            if anchor == self.extracted.anchor {
                self.refresh_views(scene);
                return false;
            }
        }
        self.extracted = scene.extract_frame(anchoring);
        self.revision = Some(now);
        self.anchoring = anchoring;
        true
    }

    /// The extraction as of the last [`refresh`](Self::refresh).
    pub fn extracted(&self) -> &Extracted {
        &self.extracted
    }

    /// The extraction, to rewrite after a refresh that re-extracted (render overrides); camera and
    /// lights are re-read from the scene on later refreshes.
    pub fn extracted_mut(&mut self) -> &mut Extracted {
        &mut self.extracted
    }

    /// Forgets everything: the next refresh re-extracts.
    pub fn invalidate(&mut self) {
        self.revision = None;
    }

    /// The parent of the first camera among the extracted view nodes (the anchor, unless the
    /// structure changed, which changes the revision).
    fn current_anchor(&self, scene: &SceneGraph, anchoring: Anchoring) -> NodeId {
        if anchoring == Anchoring::Root {
            return NodeId::ROOT;
        }
        let viewpoint = scene.viewpoint_camera();
        self.extracted
            .view_nodes
            .iter()
            .filter_map(|&id| Some((id, scene.node(id)?)))
            .filter(|(_, n)| matches!(n.desc(), Some(SgNodeDesc::Camera(_))))
            .find(|&(id, _)| SceneGraph::takes_view(viewpoint, id, false))
            .map_or(NodeId::ROOT, |(_, n)| n.parent().unwrap_or(NodeId::ROOT))
    }

    fn refresh_views(&mut self, scene: &SceneGraph) {
        let ex = &mut self.extracted;
        ex.camera = None;
        ex.lights.clear();
        let viewpoint = scene.viewpoint_camera();
        for &id in &ex.view_nodes {
            let (Some(node), Some(world)) =
                (scene.node(id), scene.anchored_transform(ex.anchor, id))
            else {
                continue;
            };
            match node.desc() {
                Some(SgNodeDesc::Camera(c))
                    if SceneGraph::takes_view(viewpoint, id, ex.camera.is_some()) =>
                {
                    ex.camera = Some(world_camera(id, scene.active_view(c), &world));
                }
                Some(SgNodeDesc::Projector(p)) if ex.projector.is_some_and(|q| q.node == id) => {
                    ex.projector = Some(scene.world_projector(id, p, &world));
                }
                Some(SgNodeDesc::Light(l)) => ex.lights.push(ExtractedLight {
                    node: id,
                    light: world_light(l, &world),
                    scope: node.parent().unwrap_or(NodeId::ROOT),
                }),
                _ => {}
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use ermes::{CameraDesc, LightDesc, NodeId, SgMessage, SgNodeDesc, Transform};

    use super::*;

    fn add(sg: &mut SceneGraph, n: u32, desc: SgNodeDesc, parent: u32) {
        let id = NodeId(n);
        sg.apply_all(&[
            SgMessage::CreateSgNode {
                id,
                kind: desc.kind(),
            },
            SgMessage::SetSgNode {
                id,
                desc: Box::new(desc),
            },
            SgMessage::InitializeSgNode { id },
            SgMessage::AttachSgNodeToSgNode {
                child: id,
                parent: NodeId(parent),
            },
        ])
        .expect("valid");
    }

    #[test]
    fn camera_and_light_changes_are_seen_without_re_extraction() {
        let mut sg = SceneGraph::new();
        let t = Transform::from_translation([1e11, 0.0, 0.0]);
        add(&mut sg, 1, SgNodeDesc::Group { transform: t }, 0);
        add(&mut sg, 2, SgNodeDesc::Camera(CameraDesc::default()), 1);
        let sun = |c: f32| SgNodeDesc::Light(LightDesc::Ambient { color: [c; 3] });
        add(&mut sg, 3, sun(0.5), 1);
        let mut cache = ExtractCache::default();
        assert!(cache.refresh(&sg, Anchoring::Camera));
        assert!(!cache.refresh(&sg, Anchoring::Camera));
        let moved = CameraDesc {
            eye: [0.0, -20.0, 5.0],
            ..CameraDesc::default()
        };
        sg.apply_all(&[
            SgMessage::SetSgNode {
                id: NodeId(2),
                desc: Box::new(SgNodeDesc::Camera(moved)),
            },
            SgMessage::SetSgNode {
                id: NodeId(3),
                desc: Box::new(sun(0.25)),
            },
        ])
        .expect("set");
        assert!(
            !cache.refresh(&sg, Anchoring::Camera),
            "camera and light edits do not re-extract"
        );
        let fresh = sg.extract_frame(Anchoring::Camera);
        assert_eq!(cache.extracted().camera, fresh.camera);
        assert_eq!(cache.extracted().lights, fresh.lights);
        // In the frame of the camera's group; through the root, 1e11 m out.
        assert_eq!(fresh.anchor, NodeId(1));
        assert_eq!(fresh.camera.map(|c| c.eye.x), Some(0.0));
        let naive = sg.extract_frame(Anchoring::Root);
        assert_eq!(naive.camera.map(|c| c.eye.x), Some(1e11));
        // Hiding the light is structural: re-extracted, and the light is gone.
        sg.apply(&SgMessage::SetSgNodeVisible {
            id: NodeId(3),
            visible: false,
        })
        .expect("hide");
        assert!(cache.refresh(&sg, Anchoring::Camera));
        assert!(cache.extracted().lights.is_empty());
        // Another graph (here a clone, then changed) at the same revision is not taken for this one.
        let mut other = sg.clone();
        assert!(
            cache.refresh(&other, Anchoring::Camera),
            "a clone is another graph"
        );
        other
            .apply(&SgMessage::DeleteSgNode { id: NodeId(3) })
            .expect("delete");
        let mut sg2 = sg.clone();
        sg2.apply(&SgMessage::DetachSgNode { id: NodeId(3) })
            .expect("detach");
        assert_eq!(other.revision(), sg2.revision());
        assert!(cache.refresh(&other, Anchoring::Camera));
        assert!(cache.refresh(&sg2, Anchoring::Camera));
    }
}
