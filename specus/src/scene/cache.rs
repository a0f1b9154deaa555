//! Extraction kept between frames: the drawables (world matrices, bounds, render state, content keys)
//! are extracted again only when the scene's [`revision`](SceneGraph::revision) changed; the camera and
//! the lights, which move every frame, are re-read from their nodes each frame (their world transforms
//! recomposed in f64 through their parents), and a moved group or mesh
//! ([`SceneGraph::moves_since`]) has the world matrices and bounds of the drawables under it
//! recomposed in place.

use std::collections::HashMap;

use ermes::{NodeId, SgNodeDesc, SgNodeKind};
use glam::DMat4;

use super::extract::{
    Anchoring, Extracted, ExtractedLight, local_matrix, world_camera, world_light,
};
use super::graph::{Move, SceneGraph};

/// A frame's extraction, reused while the scene's structure and meshes do not change.
#[derive(Debug, Clone, Default)]
pub struct ExtractCache {
    /// The (identity, revision) of the graph extracted.
    revision: Option<(u64, u64)>,
    anchoring: Anchoring,
    extracted: Extracted,
    /// The scene's move sequence number up to which the drawables follow its moves.
    moves_seen: u64,
    /// Each extracted mesh node's drawable.
    mesh_index: HashMap<NodeId, usize>,
    /// The drawables the last refresh moved (sorted, once each).
    moved: Vec<usize>,
}

impl ExtractCache {
    /// Brings the cache up to date with `scene`; returns true when the drawables were re-extracted
    /// (so anything derived from them must be rebuilt). Otherwise [`moved`](Self::moved) lists the
    /// drawables whose world matrix and bounds changed.
    /// A camera re-parented into another group moves the anchor, and re-extracts everything; so
    /// does a move of the anchor or one of its ancestors, of a subtree holding a projector, or of
    /// a drawable lit by a lighter (its spherical-harmonic transfer is for a static subtree), and
    /// a cache more than [`MOVE_LOG`](super::graph::MOVE_LOG) moves behind.
    pub fn refresh(&mut self, scene: &SceneGraph, anchoring: Anchoring) -> bool {
        self.moved.clear();
        let now = (scene.identity(), scene.revision());
        if self.revision == Some(now) && self.anchoring == anchoring {
            let anchor = self.current_anchor(scene, anchoring);
            if anchor == self.extracted.anchor && self.follow_moves(scene) {
                self.refresh_views(scene);
                return false;
            }
        }
        self.moved.clear(); // a failed follow may have moved some
        self.extracted = scene.extract_frame(anchoring);
        self.revision = Some(now);
        self.anchoring = anchoring;
        self.moves_seen = scene.move_seq();
        self.mesh_index = self
            .extracted
            .drawables
            .iter()
            .enumerate()
            .map(|(i, d)| (d.mesh, i))
            .collect();
        true
    }

    /// The drawables the last [`refresh`](Self::refresh) moved without re-extracting.
    pub fn moved(&self) -> &[usize] {
        &self.moved
    }

    /// Applies the scene's moves since the last refresh to the drawables; false where they call
    /// for a new extraction.
    fn follow_moves(&mut self, scene: &SceneGraph) -> bool {
        let seq = scene.move_seq();
        if seq == self.moves_seen {
            return true;
        }
        let Some(moves) = scene.moves_since(self.moves_seen) else {
            return false;
        };
        let mut moves: Vec<Move> = moves.collect();
        moves.sort_unstable_by_key(|m| (m.node, !m.toggled));
        moves.dedup_by_key(|m| m.node);
        let anchor = self.extracted.anchor;
        for m in moves {
            if scene.is_ancestor_or_self(m.node, anchor)
                || (m.toggled && !scene.is_plain_subtree(m.node))
            {
                return false;
            }
            let Some(world) = scene.extracted_transform(anchor, m.node) else {
                continue;
            };
            let shown = scene.is_shown(m.node);
            if !self.move_subtree(scene, m.node, world, shown) {
                return false;
            }
        }
        self.moved.sort_unstable();
        self.moved.dedup();
        self.moves_seen = seq;
        true
    }

    /// Recomposes the drawables under `top` (of world matrix `world`, shown if `shown`) depth
    /// first; false at a projector or a lighter's drawable, or a shown mesh never extracted.
    fn move_subtree(&mut self, scene: &SceneGraph, top: NodeId, world: DMat4, shown: bool) -> bool {
        let mut stack = vec![(top, world, shown)];
        while let Some((id, world, shown)) = stack.pop() {
            let Some(node) = scene.node(id) else {
                continue;
            };
            let shown = shown && node.visible;
            match node.kind() {
                SgNodeKind::Projector | SgNodeKind::Lighter => return false,
                SgNodeKind::Mesh => match self.mesh_index.get(&id) {
                    Some(&i) => {
                        let d = &mut self.extracted.drawables[i];
                        if d.lighter.is_some() {
                            return false;
                        }
                        d.world = world;
                        d.shown = shown;
                        d.bounds = scene
                            .node(d.primitives)
                            .and_then(|p| p.bounds)
                            .map(|b| b.transformed(&world));
                        self.moved.push(i);
                    }
                    // Without primitives a mesh is no drawable; shown, one left out is wanted.
                    None if shown
                        && node.children().iter().any(|&c| {
                            scene
                                .node(c)
                                .is_some_and(|n| n.kind() == SgNodeKind::Primitives)
                        }) =>
                    {
                        return false;
                    }
                    None => {}
                },
                SgNodeKind::Group => {
                    for &c in node.children() {
                        let local = scene
                            .node(c)
                            .map_or(DMat4::IDENTITY, |n| local_matrix(n.desc()));
                        stack.push((c, world * local, shown));
                    }
                }
                _ => {}
            }
        }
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
    use ermes::{CameraDesc, LightDesc, NodeId, SgMessage, SgNodeDesc, SgNodeKind, Transform};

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

    /// Moves `n` to `t` (a group's or mesh's new transform).
    fn move_to(sg: &mut SceneGraph, n: u32, desc: SgNodeDesc) {
        sg.apply(&SgMessage::SetSgNode {
            id: NodeId(n),
            desc: Box::new(desc),
        })
        .expect("move");
    }

    #[test]
    fn moved_groups_and_meshes_follow_without_re_extraction() {
        use crate::scene::tests::{element, group};
        let mut sg = SceneGraph::new();
        let at = |x: f64, y: f64| Transform::from_translation([x, y, 0.0]);
        // A camera in a group far from the root (the anchor), blocks of cars in other groups.
        group(&mut sg, 1, at(1e9, 0.0), 0);
        add(&mut sg, 2, SgNodeDesc::Camera(CameraDesc::default()), 1);
        for b in 0..4u32 {
            let g = 100 + 100 * b;
            group(&mut sg, g, at(f64::from(b) * 50.0, 3.0), 0);
            for c in 0..3u32 {
                group(&mut sg, g + 10 + 10 * c, at(1.0, f64::from(c)), g);
                element(&mut sg, g + 11 + 10 * c, at(0.5, 0.0), g + 10 + 10 * c);
            }
        }
        let mut cache = ExtractCache::default();
        assert!(cache.refresh(&sg, Anchoring::Camera));
        let revision = sg.revision();
        let mut s = 7u64;
        let mut next = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            s >> 33
        };
        for frame in 0..40 {
            for _ in 0..3 {
                let b = (next() % 4) as u32;
                let g = 100 + 100 * b;
                let x = (next() % 1000) as f64 * 0.37 - 150.0;
                let target = match next() % 3 {
                    0 => g,
                    1 => g + 10 + 10 * (next() % 3) as u32,
                    _ => g + 11 + 10 * (next() % 3) as u32,
                };
                let desc = if sg.node(NodeId(target)).map(|n| n.kind()) == Some(SgNodeKind::Mesh) {
                    SgNodeDesc::Mesh {
                        transform: at(x, 1.0),
                    }
                } else {
                    SgNodeDesc::Group {
                        transform: at(x, 2.0),
                    }
                };
                move_to(&mut sg, target, desc);
            }
            assert!(
                !cache.refresh(&sg, Anchoring::Camera),
                "frame {frame}: moved, not re-extracted"
            );
            assert!(!cache.moved().is_empty());
            let fresh = sg.extract_frame(Anchoring::Camera);
            assert_eq!(
                cache.extracted().drawables,
                fresh.drawables,
                "frame {frame}"
            );
        }
        assert_eq!(sg.revision(), revision, "moves leave the revision");
        // The same transform again, a repeated visibility or initialization: nothing at all.
        let same = sg.node(NodeId(100)).and_then(|n| n.desc()).cloned();
        move_to(&mut sg, 100, same.expect("desc"));
        sg.apply(&SgMessage::SetSgNodeVisible {
            id: NodeId(100),
            visible: true,
        })
        .expect("show");
        sg.apply(&SgMessage::InitializeSgNode { id: NodeId(100) })
            .expect("init");
        assert_eq!(sg.revision(), revision);
        assert!(!cache.refresh(&sg, Anchoring::Camera));
        assert!(cache.moved().is_empty());
        // Moving the camera's group (the anchor) moves everything else in its frame: re-extracted.
        move_to(
            &mut sg,
            1,
            SgNodeDesc::Group {
                transform: at(2e9, 5.0),
            },
        );
        assert!(cache.refresh(&sg, Anchoring::Camera));
        assert_eq!(
            cache.extracted().drawables,
            sg.extract_frame(Anchoring::Camera).drawables
        );
        // Hiding and showing a plain subtree (groups and meshes only) and moving it while hidden
        // follow too: its drawables are kept, not shown.
        let fresh = |sg: &SceneGraph| sg.extract_frame(Anchoring::Camera).drawables;
        sg.apply(&SgMessage::SetSgNodeVisible {
            id: NodeId(200),
            visible: false,
        })
        .expect("hide");
        assert!(
            !cache.refresh(&sg, Anchoring::Camera),
            "hiding a plain subtree"
        );
        assert_eq!(cache.moved().len(), 3);
        assert_eq!(cache.extracted().drawables, fresh(&sg));
        assert_eq!(
            cache
                .extracted()
                .drawables
                .iter()
                .filter(|d| !d.shown)
                .count(),
            3
        );
        move_to(
            &mut sg,
            210,
            SgNodeDesc::Group {
                transform: at(-9.0, 9.0),
            },
        );
        assert!(!cache.refresh(&sg, Anchoring::Camera));
        assert_eq!(cache.extracted().drawables, fresh(&sg));
        sg.apply(&SgMessage::SetSgNodeVisible {
            id: NodeId(200),
            visible: true,
        })
        .expect("show");
        assert!(!cache.refresh(&sg, Anchoring::Camera), "showing it again");
        assert_eq!(cache.extracted().drawables, fresh(&sg));
        assert!(cache.extracted().drawables.iter().all(|d| d.shown));
        // A subtree hidden with a light in it is left out, and showing it re-extracts.
        add(
            &mut sg,
            250,
            SgNodeDesc::Light(LightDesc::Ambient { color: [0.1; 3] }),
            200,
        );
        sg.apply(&SgMessage::SetSgNodeVisible {
            id: NodeId(200),
            visible: false,
        })
        .expect("hide");
        assert!(cache.refresh(&sg, Anchoring::Camera), "a light was added");
        assert_eq!(cache.extracted().drawables, fresh(&sg));
        assert_eq!(
            cache.extracted().drawables.len(),
            9,
            "not kept: it holds a light"
        );
        sg.apply(&SgMessage::SetSgNodeVisible {
            id: NodeId(200),
            visible: true,
        })
        .expect("show");
        assert!(
            cache.refresh(&sg, Anchoring::Camera),
            "not plain: re-extracted"
        );
        assert_eq!(cache.extracted().drawables, fresh(&sg));
        assert_eq!(cache.extracted().lights.len(), 1);
        // A cache further behind than the move log re-extracts.
        for k in 0..crate::scene::graph::MOVE_LOG + 1 {
            move_to(
                &mut sg,
                300,
                SgNodeDesc::Group {
                    transform: at(k as f64, 0.0),
                },
            );
        }
        assert!(cache.refresh(&sg, Anchoring::Camera), "fell behind the log");
        assert_eq!(
            cache.extracted().drawables,
            sg.extract_frame(Anchoring::Camera).drawables
        );
    }
}
