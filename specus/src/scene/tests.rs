//! Unit tests of the scene graph: lifecycle validation, transforms, extraction, hashing (the
//! validation of each kind's description is in `desc_tests.rs`), and the helpers both use.

use ermes::{
    CameraDesc, LightDesc, MaterialDesc, NodeId, PrimitivesDesc, SgMessage, SgNodeDesc, SgNodeKind,
    TextureDesc, Transform,
};
use glam::DVec3;

use super::*;

pub(super) const ROOT: NodeId = NodeId::ROOT;

pub(super) fn id(n: u32) -> NodeId {
    NodeId(n)
}

pub(super) fn create(n: u32, kind: SgNodeKind) -> SgMessage {
    SgMessage::CreateSgNode { id: id(n), kind }
}
pub(super) fn set(n: u32, desc: SgNodeDesc) -> SgMessage {
    SgMessage::SetSgNode {
        id: id(n),
        desc: Box::new(desc),
    }
}
pub(super) fn init(n: u32) -> SgMessage {
    SgMessage::InitializeSgNode { id: id(n) }
}
pub(super) fn attach(child: u32, parent: u32) -> SgMessage {
    SgMessage::AttachSgNodeToSgNode {
        child: id(child),
        parent: id(parent),
    }
}

pub(super) fn tri() -> PrimitivesDesc {
    PrimitivesDesc {
        positions: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        indices: vec![0, 1, 2],
        ..Default::default()
    }
}

/// Create + Set + Initialize.
pub(super) fn node(sg: &mut SceneGraph, n: u32, desc: SgNodeDesc) {
    let msgs = [create(n, desc.kind()), set(n, desc), init(n)];
    sg.apply_all(&msgs).expect("valid node");
}

pub(super) fn group(sg: &mut SceneGraph, n: u32, t: Transform, parent: u32) {
    node(sg, n, SgNodeDesc::Group { transform: t });
    sg.apply(&attach(n, parent)).expect("attach group");
}

/// Mesh `n` with material `n+1`, primitives `n+2`, attached under `parent`.
pub(super) fn element(sg: &mut SceneGraph, n: u32, t: Transform, parent: u32) {
    node(sg, n, SgNodeDesc::Mesh { transform: t });
    node(sg, n + 1, SgNodeDesc::Material(MaterialDesc::default()));
    node(sg, n + 2, SgNodeDesc::Primitives(tri()));
    sg.apply_all(&[attach(n + 1, n), attach(n + 2, n), attach(n, parent)])
        .expect("attach element");
}

/// Applies `msg`, expects rejection, and checks the scene did not change.
pub(super) fn rejected(sg: &mut SceneGraph, msg: SgMessage) -> SceneError {
    let before = sg.clone();
    let (hash, generation) = (sg.scene_hash(), sg.generation());
    let err = sg.apply(&msg).expect_err("message should be rejected");
    assert_eq!(err.message_kind(), msg.kind_name(), "{err}");
    assert_eq!(sg.scene_hash(), hash);
    assert_eq!(sg.generation(), generation);
    assert_eq!(sg.nodes, before.nodes);
    err
}

#[test]
fn root_exists_from_the_start() {
    let sg = SceneGraph::new();
    let root = sg.node(ROOT).expect("root");
    assert_eq!(root.kind(), SgNodeKind::Group);
    assert!(root.is_initialized());
    assert_eq!(sg.len(), 1);
}

#[test]
fn unknown_node_is_rejected_for_every_message() {
    let mut sg = SceneGraph::new();
    for msg in [
        set(
            7,
            SgNodeDesc::Group {
                transform: Transform::IDENTITY,
            },
        ),
        init(7),
        attach(7, 0),
        SgMessage::DetachSgNode { id: id(7) },
        SgMessage::DeleteSgNode { id: id(7) },
    ] {
        let e = rejected(&mut sg, msg.clone());
        assert!(
            matches!(e, SceneError::UnknownNode { id: NodeId(7), .. }),
            "{msg:?}: {e}"
        );
    }
    // attach with a known child but unknown parent names the parent
    node(
        &mut sg,
        1,
        SgNodeDesc::Group {
            transform: Transform::IDENTITY,
        },
    );
    let e = rejected(&mut sg, attach(1, 9));
    assert!(
        matches!(e, SceneError::UnknownNode { id: NodeId(9), .. }),
        "{e}"
    );
}

#[test]
fn duplicate_id_is_rejected() {
    let mut sg = SceneGraph::new();
    sg.apply(&create(1, SgNodeKind::Mesh)).expect("create");
    let e = rejected(&mut sg, create(1, SgNodeKind::Group));
    assert_eq!(
        e,
        SceneError::DuplicateId {
            msg: "CreateSgNode",
            id: id(1)
        }
    );
    let e = rejected(&mut sg, create(0, SgNodeKind::Group));
    assert_eq!(e.node(), ROOT);
    assert!(
        e.to_string().contains("CreateSgNode") && e.to_string().contains("node#0"),
        "{e}"
    );
}

#[test]
fn desc_kind_must_match_node_kind() {
    let mut sg = SceneGraph::new();
    sg.apply(&create(1, SgNodeKind::Texture)).expect("create");
    let e = rejected(&mut sg, set(1, SgNodeDesc::Primitives(tri())));
    assert_eq!(
        e,
        SceneError::KindMismatch {
            msg: "SetSgNode",
            id: id(1),
            node_kind: SgNodeKind::Texture,
            desc_kind: SgNodeKind::Primitives
        }
    );
}

#[test]
fn initialize_before_set_is_rejected() {
    let mut sg = SceneGraph::new();
    sg.apply(&create(1, SgNodeKind::Light)).expect("create");
    let e = rejected(&mut sg, init(1));
    assert_eq!(
        e,
        SceneError::NotSet {
            msg: "InitializeSgNode",
            id: id(1)
        }
    );
}

#[test]
fn attach_before_initialize_is_rejected() {
    let mut sg = SceneGraph::new();
    sg.apply_all(&[
        create(1, SgNodeKind::Group),
        set(
            1,
            SgNodeDesc::Group {
                transform: Transform::IDENTITY,
            },
        ),
    ])
    .expect("create+set");
    let e = rejected(&mut sg, attach(1, 0));
    assert_eq!(
        e,
        SceneError::NotInitialized {
            msg: "AttachSgNodeToSgNode",
            id: id(1)
        }
    );
}

#[test]
fn attach_to_non_container_is_rejected() {
    let mut sg = SceneGraph::new();
    node(
        &mut sg,
        1,
        SgNodeDesc::Texture(TextureDesc {
            width: 1,
            height: 1,
            rgba8: vec![0; 4],
            sampler: Default::default(),
            role: ermes::TextureRole::Color,
            uv: Default::default(),
        }),
    );
    node(&mut sg, 2, SgNodeDesc::Primitives(tri()));
    node(&mut sg, 3, SgNodeDesc::Material(MaterialDesc::default()));
    let e = rejected(&mut sg, attach(2, 1));
    assert!(matches!(
        e,
        SceneError::InvalidParent {
            child_kind: SgNodeKind::Primitives,
            parent_kind: SgNodeKind::Texture,
            ..
        }
    ));
    // a material directly under a group, a primitives under a material
    rejected(&mut sg, attach(3, 0));
    rejected(&mut sg, attach(2, 3));
}

#[test]
fn mesh_slots_hold_one_material_and_one_primitives() {
    let mut sg = SceneGraph::new();
    element(&mut sg, 10, Transform::IDENTITY, 0);
    node(&mut sg, 20, SgNodeDesc::Primitives(tri()));
    let e = rejected(&mut sg, attach(20, 10));
    assert!(
        matches!(
            e,
            SceneError::SlotTaken {
                existing: NodeId(12),
                ..
            }
        ),
        "{e}"
    );
}

#[test]
fn double_attach_and_root_misuse_are_rejected() {
    let mut sg = SceneGraph::new();
    group(&mut sg, 1, Transform::IDENTITY, 0);
    group(&mut sg, 2, Transform::IDENTITY, 0);
    let e = rejected(&mut sg, attach(1, 2));
    assert!(
        matches!(
            e,
            SceneError::AlreadyAttached {
                parent: NodeId(0),
                ..
            }
        ),
        "{e}"
    );
    rejected(&mut sg, attach(0, 1));
    rejected(&mut sg, SgMessage::DetachSgNode { id: ROOT });
    let e = rejected(&mut sg, SgMessage::DeleteSgNode { id: ROOT });
    assert!(matches!(e, SceneError::RootImmutable { .. }));
    node(
        &mut sg,
        3,
        SgNodeDesc::Group {
            transform: Transform::IDENTITY,
        },
    );
    let e = rejected(&mut sg, SgMessage::DetachSgNode { id: id(3) });
    assert!(matches!(e, SceneError::NotAttached { .. }));
}

#[test]
fn cycles_are_rejected() {
    let mut sg = SceneGraph::new();
    // 1 -> 2 -> 3 (detached chain), then try 3 <- 1
    node(
        &mut sg,
        1,
        SgNodeDesc::Group {
            transform: Transform::IDENTITY,
        },
    );
    group(&mut sg, 2, Transform::IDENTITY, 1);
    group(&mut sg, 3, Transform::IDENTITY, 2);
    let e = rejected(&mut sg, attach(1, 3));
    assert_eq!(
        e,
        SceneError::Cycle {
            msg: "AttachSgNodeToSgNode",
            child: id(1),
            parent: id(3)
        }
    );
    let e = rejected(&mut sg, attach(1, 1));
    assert!(matches!(e, SceneError::Cycle { .. }));
}

#[test]
fn generations_track_content_changes() {
    let mut sg = SceneGraph::new();
    element(&mut sg, 10, Transform::IDENTITY, 0);
    let g_prims = sg.node(id(12)).expect("prims").generation();
    let g_mat = sg.node(id(11)).expect("mat").generation();
    sg.apply(&set(
        11,
        SgNodeDesc::Material(MaterialDesc {
            shininess: 3.0,
            ..Default::default()
        }),
    ))
    .expect("set");
    assert!(sg.node(id(11)).expect("mat").generation() > g_mat);
    assert_eq!(sg.node(id(12)).expect("prims").generation(), g_prims);
    // structure changes do not touch content generations
    sg.apply_all(&[SgMessage::DetachSgNode { id: id(12) }, attach(12, 10)])
        .expect("re-attach");
    assert_eq!(sg.node(id(12)).expect("prims").generation(), g_prims);
    // a re-created id gets a newer generation
    sg.apply(&SgMessage::DeleteSgNode { id: id(12) })
        .expect("delete");
    node(&mut sg, 12, SgNodeDesc::Primitives(tri()));
    assert!(sg.node(id(12)).expect("prims").generation() > g_prims);
}

#[test]
fn world_transforms_compose_parent_to_child_in_f64() {
    let mut sg = SceneGraph::new();
    let rot = glam::Quat::from_rotation_z(std::f32::consts::FRAC_PI_2).to_array();
    group(
        &mut sg,
        1,
        Transform {
            translation: [1.5e11, 0.0, 0.0],
            rotation: rot,
            scale: [2.0; 3],
        },
        0,
    );
    element(&mut sg, 10, Transform::from_translation([1.0, 0.0, 0.0]), 1);
    let w = sg.world_transform(id(10)).expect("world");
    let p = w.transform_point3(DVec3::ZERO);
    // child at +1 x, rotated 90° about z and scaled 2 → (0, 2, 0) relative to the group
    assert!((p - DVec3::new(1.5e11, 2.0, 0.0)).length() < 1e-3, "{p}");
    assert_eq!(p.x, 1.5e11);
    let d = sg.extract_drawables();
    assert_eq!(d.len(), 1);
    assert_eq!(d[0].world, w);
    assert_eq!(
        (d[0].mesh, d[0].material, d[0].primitives, d[0].texture),
        (id(10), Some(id(11)), id(12), None)
    );
}

/// The seed's precision case (C5): a galaxy root, a star 2.5e20 m from its centre, a planet
/// 1.5e11 m from the star (turned 30° about z), a brick 6.4e6 m up on the planet and the camera's
/// group 1 m from the brick. Composed through the camera's group, the brick lands where the exact
/// sum says to a nanometre; composed through the root (whose f64 step there is ~5e4 m) the brick and
/// the eye round to the same point and the metre between them is lost.
#[test]
fn transforms_compose_through_the_camera_group_not_the_root() {
    let mut sg = SceneGraph::new();
    let turn = glam::Quat::from_rotation_z(std::f32::consts::FRAC_PI_6).to_array();
    group(
        &mut sg,
        1,
        Transform::from_translation([2.5e20, 1.0e19, 0.0]),
        0,
    );
    group(
        &mut sg,
        2,
        Transform {
            translation: [1.5e11, -3.0e10, 0.0],
            rotation: turn,
            scale: [1.0; 3],
        },
        1,
    );
    group(
        &mut sg,
        3,
        Transform::from_translation([0.0, 0.0, 6.4e6]),
        2,
    );
    element(
        &mut sg,
        10,
        Transform::from_translation([0.013, 0.0, 0.0]),
        3,
    );
    group(
        &mut sg,
        4,
        Transform::from_translation([1.0, 0.5, 6.4e6]),
        2,
    );
    sg.apply_all(&[
        create(40, SgNodeKind::Camera),
        set(
            40,
            SgNodeDesc::Camera(CameraDesc {
                eye: [0.0; 3],
                target: [-1.0, -0.5, 0.0],
                up: [0.0, 0.0, 1.0],
                fov_y_deg: 40.0,
                near: 0.01,
                far: 100.0,
            }),
        ),
        init(40),
        attach(40, 4),
    ])
    .expect("camera");
    // The truth, in the planet's frame: brick (0.013, 0, 6.4e6), camera group (1, 0.5, 6.4e6).
    let want = DVec3::new(0.013 - 1.0, -0.5, 0.0);
    assert_eq!(sg.anchor(Anchoring::Camera), id(4));
    let ex = sg.extract_frame(Anchoring::Camera);
    assert_eq!(ex.anchor, id(4));
    let brick = ex.drawables[0].world.transform_point3(DVec3::ZERO);
    let eye = ex.camera.expect("camera").eye;
    assert!(((brick - eye) - want).length() < 1e-9, "{brick} - {eye}");
    let m = sg.anchored_transform(id(4), id(10)).expect("path");
    assert!((m.transform_point3(DVec3::ZERO) - want).length() < 1e-9);
    // Through the root: the same scene, the error of galactic coordinates.
    let ex = sg.extract_frame(Anchoring::Root);
    assert_eq!(ex.anchor, ROOT);
    let brick = ex.drawables[0].world.transform_point3(DVec3::ZERO);
    let eye = ex.camera.expect("camera").eye;
    let err = ((brick - eye) - want).length();
    assert!(err > 0.5, "root composition should lose the brick: {err} m");
    // Unknown or detached nodes have no path.
    assert!(sg.anchored_transform(id(4), id(999)).is_none());
}

#[test]
fn extraction_is_dfs_ordered_with_first_camera_and_all_lights() {
    let mut sg = SceneGraph::new();
    group(&mut sg, 1, Transform::IDENTITY, 0);
    element(&mut sg, 10, Transform::IDENTITY, 1);
    element(&mut sg, 20, Transform::IDENTITY, 0);
    let cam = |eye: f64| {
        SgNodeDesc::Camera(CameraDesc {
            eye: [0.0, -eye, 1.0],
            ..Default::default()
        })
    };
    node(&mut sg, 30, cam(5.0));
    node(&mut sg, 31, cam(9.0));
    sg.apply_all(&[attach(30, 1), attach(31, 0)]).expect("cams");
    node(
        &mut sg,
        40,
        SgNodeDesc::Light(LightDesc::Ambient { color: [0.1; 3] }),
    );
    node(
        &mut sg,
        41,
        SgNodeDesc::Light(LightDesc::Directional {
            direction: [0.0, 0.0, -2.0],
            color: [1.0; 3],
        }),
    );
    sg.apply_all(&[attach(40, 0), attach(41, 1)])
        .expect("lights");
    // a detached element is not drawn
    node(
        &mut sg,
        50,
        SgNodeDesc::Mesh {
            transform: Transform::IDENTITY,
        },
    );
    let ex = sg.extract_frame(super::Anchoring::Camera);
    let meshes: Vec<_> = ex.drawables.iter().map(|d| d.mesh).collect();
    assert_eq!(meshes, vec![id(10), id(20)]);
    let cam = ex.camera.expect("camera");
    assert_eq!(
        cam.node,
        id(30),
        "first camera in DFS (group 1 attached before camera 31)"
    );
    let lights: Vec<_> = ex.lights.iter().map(|l| l.node).collect();
    assert_eq!(lights, vec![id(41), id(40)]);
    assert!(matches!(
        ex.lights[0].light,
        LightDesc::Directional {
            direction: [0.0, 0.0, -1.0],
            ..
        }
    ));
}

#[test]
fn a_viewpoint_chooses_the_camera_while_it_is_shown() {
    let mut sg = SceneGraph::new();
    group(&mut sg, 1, Transform::IDENTITY, 0);
    group(&mut sg, 2, Transform::IDENTITY, 0);
    let cam = |eye: f64| {
        SgNodeDesc::Camera(CameraDesc {
            eye: [0.0, -eye, 1.0],
            ..Default::default()
        })
    };
    node(&mut sg, 30, cam(5.0));
    node(&mut sg, 31, cam(9.0));
    node(&mut sg, 32, cam(7.0));
    sg.apply_all(&[attach(30, 1), attach(31, 2)]).expect("cams");
    let hash = sg.scene_hash();
    let seen = |sg: &SceneGraph| {
        let mut cache = super::ExtractCache::default();
        cache.refresh(sg, super::Anchoring::Camera);
        let cached = cache.extracted().camera.expect("cached camera").node;
        let ex = sg.extract_frame(super::Anchoring::Camera);
        let node = ex.camera.expect("camera").node;
        assert_eq!(cached, node, "the cache and the extraction agree");
        assert_eq!(
            ex.anchor,
            sg.node(node).and_then(|n| n.parent()).expect("parent")
        );
        assert_eq!(sg.active_camera().map(|(c, _)| c), Some(node));
        node
    };
    assert_eq!(seen(&sg), id(30), "the first camera of the DFS");
    sg.set_viewpoint(Some(id(31)));
    assert_eq!(seen(&sg), id(31), "the viewpoint");
    assert_eq!(
        sg.scene_hash(),
        hash,
        "the viewpoint is not part of the scene"
    );
    // A cache kept across the change follows it.
    let mut cache = super::ExtractCache::default();
    sg.set_viewpoint(None);
    cache.refresh(&sg, super::Anchoring::Camera);
    sg.set_viewpoint(Some(id(31)));
    cache.refresh(&sg, super::Anchoring::Camera);
    assert_eq!(cache.extracted().camera.map(|c| c.node), Some(id(31)));
    // Hidden, detached or not a camera: the first camera again.
    sg.apply(&SgMessage::SetSgNodeVisible {
        id: id(2),
        visible: false,
    })
    .expect("hide");
    assert_eq!(seen(&sg), id(30), "a viewpoint in a hidden group");
    sg.set_viewpoint(Some(id(32)));
    assert_eq!(seen(&sg), id(30), "a detached viewpoint");
    sg.set_viewpoint(Some(id(1)));
    assert_eq!(seen(&sg), id(30), "a group is no viewpoint");
    sg.set_viewpoint(Some(id(999)));
    assert_eq!(seen(&sg), id(30), "an unknown viewpoint");
}

#[test]
fn texture_is_extracted_through_the_material() {
    let mut sg = SceneGraph::new();
    element(&mut sg, 10, Transform::IDENTITY, 0);
    node(
        &mut sg,
        13,
        SgNodeDesc::Texture(TextureDesc {
            width: 1,
            height: 1,
            rgba8: vec![9; 4],
            sampler: Default::default(),
            role: ermes::TextureRole::Color,
            uv: Default::default(),
        }),
    );
    sg.apply(&attach(13, 11)).expect("attach texture");
    assert_eq!(sg.extract_drawables()[0].texture, Some(id(13)));
}

#[test]
fn delete_removes_the_subtree() {
    let mut sg = SceneGraph::new();
    group(&mut sg, 1, Transform::IDENTITY, 0);
    element(&mut sg, 10, Transform::IDENTITY, 1);
    element(&mut sg, 20, Transform::IDENTITY, 0);
    assert_eq!(sg.len(), 8);
    sg.apply(&SgMessage::DeleteSgNode { id: id(1) })
        .expect("delete");
    for n in [1, 10, 11, 12] {
        assert!(!sg.contains(id(n)), "{n} should be gone");
    }
    assert_eq!(sg.len(), 4);
    assert_eq!(sg.node(ROOT).expect("root").children(), &[id(20)]);
    assert_eq!(sg.extract_drawables().len(), 1);
    // the id can be reused
    group(&mut sg, 1, Transform::IDENTITY, 0);
}

#[test]
fn detach_keeps_the_node_but_stops_drawing_it() {
    let mut sg = SceneGraph::new();
    element(&mut sg, 10, Transform::IDENTITY, 0);
    sg.apply(&SgMessage::DetachSgNode { id: id(10) })
        .expect("detach");
    assert!(sg.contains(id(12)));
    assert!(sg.extract_drawables().is_empty());
    sg.apply(&attach(10, 0)).expect("re-attach");
    assert_eq!(sg.extract_drawables().len(), 1);
}

#[test]
fn scene_hash_is_deterministic_and_content_sensitive() {
    let build = |shininess: f32| {
        let mut sg = SceneGraph::new();
        element(&mut sg, 10, Transform::IDENTITY, 0);
        sg.apply(&set(
            11,
            SgNodeDesc::Material(MaterialDesc {
                shininess,
                ..Default::default()
            }),
        ))
        .expect("set");
        sg
    };
    let (a, b, c) = (build(8.0), build(8.0), build(9.0));
    assert_eq!(a.scene_hash(), b.scene_hash());
    assert_ne!(a.scene_hash(), c.scene_hash());
    assert_ne!(a.scene_hash(), SceneGraph::new().scene_hash());
    // attachment is part of the content
    let mut d = build(8.0);
    d.apply(&SgMessage::DetachSgNode { id: id(10) })
        .expect("detach");
    assert_ne!(a.scene_hash(), d.scene_hash());
}

#[test]
fn hidden_nodes_hide_their_subtree_and_change_the_hash() {
    let mut sg = SceneGraph::new();
    group(&mut sg, 1, Transform::IDENTITY, 0);
    element(&mut sg, 10, Transform::IDENTITY, 1);
    element(&mut sg, 20, Transform::IDENTITY, 0);
    let shown = sg.scene_hash();
    let hide = SgMessage::SetSgNodeVisible {
        id: id(1),
        visible: false,
    };
    sg.apply(&hide).expect("hide");
    assert_eq!(
        sg.extract_drawables()
            .iter()
            .map(|d| d.mesh)
            .collect::<Vec<_>>(),
        vec![id(20)]
    );
    assert_ne!(sg.scene_hash(), shown);
    sg.apply(&SgMessage::SetSgNodeVisible {
        id: id(1),
        visible: true,
    })
    .expect("show");
    assert_eq!(sg.extract_drawables().len(), 2);
    assert_eq!(sg.scene_hash(), shown);
    let root = SgMessage::SetSgNodeVisible {
        id: ROOT,
        visible: false,
    };
    assert!(matches!(
        sg.apply(&root),
        Err(SceneError::RootImmutable { .. })
    ));
    let unknown = SgMessage::SetSgNodeVisible {
        id: id(99),
        visible: false,
    };
    assert!(matches!(
        sg.apply(&unknown),
        Err(SceneError::UnknownNode { .. })
    ));
}

#[test]
fn the_ultranaut_view_replaces_the_active_camera_in_its_group_frame() {
    let mut sg = SceneGraph::new();
    // A cellula 1e6 m out along x holds the camera: the ultranaut's view is in its frame.
    let far = Transform {
        translation: [1.0e6, 0.0, 0.0],
        ..Transform::IDENTITY
    };
    group(&mut sg, 1, far, 0);
    node(&mut sg, 2, SgNodeDesc::Camera(CameraDesc::default()));
    sg.apply(&attach(2, 1)).expect("attach camera");
    let scripted = sg.extract_frame(Anchoring::Camera).camera.expect("camera");
    let hash = sg.scene_hash();
    let view = CameraDesc {
        eye: [3.0, 4.0, 5.0],
        target: [3.0, 5.0, 5.0],
        ..CameraDesc::default()
    };
    let revision = sg.revision();
    sg.apply(&SgMessage::SetUltranautView {
        view: Some(Box::new(view)),
    })
    .expect("a valid view");
    assert_eq!(sg.revision(), revision, "a view change re-extracts nothing");
    assert_ne!(
        sg.scene_hash(),
        hash,
        "the hash covers the ultranaut's view"
    );
    let frame = sg.extract_frame(Anchoring::Camera);
    let cam = frame.camera.expect("camera");
    assert_eq!(frame.anchor, id(1));
    assert_eq!(cam.node, id(2));
    assert_eq!(cam.eye, DVec3::new(3.0, 4.0, 5.0));
    let root = sg.extract_frame(Anchoring::Root).camera.expect("camera");
    assert_eq!(root.eye, DVec3::new(1.0e6 + 3.0, 4.0, 5.0));
    // The cache sees it without re-extracting, and sees the camera node move under it not at all.
    let mut cache = ExtractCache::default();
    cache.refresh(&sg, Anchoring::Camera);
    let moved = CameraDesc {
        eye: [9.0, 9.0, 9.0],
        ..CameraDesc::default()
    };
    sg.apply(&set(2, SgNodeDesc::Camera(moved))).expect("move");
    assert!(!cache.refresh(&sg, Anchoring::Camera));
    assert_eq!(cache.extracted().camera.map(|c| c.eye), Some(cam.eye));
    // A bad view is refused, naming the message, and changes nothing.
    let bad = CameraDesc {
        eye: [f64::NAN, 0.0, 0.0],
        ..view
    };
    let err = rejected(
        &mut sg,
        SgMessage::SetUltranautView {
            view: Some(Box::new(bad)),
        },
    );
    assert_eq!(err.message_kind(), "SetUltranautView");
    assert!(err.to_string().contains("not finite"), "{err}");
    assert_eq!(sg.ultranaut_view(), Some(&view));
    // None gives the view back to the camera node, wherever it has moved meanwhile.
    sg.apply(&SgMessage::SetUltranautView { view: None })
        .expect("give back");
    assert!(!cache.refresh(&sg, Anchoring::Camera));
    let back = cache.extracted().camera.expect("camera");
    assert_eq!(back.eye, DVec3::new(9.0, 9.0, 9.0));
    assert_ne!(back.eye, scripted.eye);
}

#[test]
fn a_lighter_lights_the_surfaces_of_its_subtree_not_its_lines_or_points() {
    let mut sg = SceneGraph::new();
    group(&mut sg, 1, Transform::IDENTITY, 0);
    node(
        &mut sg,
        2,
        SgNodeDesc::Lighter(ermes::LighterDesc::default()),
    );
    sg.apply(&attach(2, 1)).expect("attach lighter");
    element(&mut sg, 10, Transform::IDENTITY, 1);
    for (n, topology) in [(20, ermes::Topology::Lines), (30, ermes::Topology::Points)] {
        node(
            &mut sg,
            n,
            SgNodeDesc::Mesh {
                transform: Transform::IDENTITY,
            },
        );
        let prims = PrimitivesDesc {
            indices: vec![0, 1],
            topology,
            ..tri()
        };
        node(&mut sg, n + 2, SgNodeDesc::Primitives(prims));
        sg.apply_all(&[attach(n + 2, n), attach(n, 1)])
            .expect("attach element");
    }
    let ex = sg.extract_frame(Anchoring::Root);
    let lit: Vec<(NodeId, Option<usize>)> =
        ex.drawables.iter().map(|d| (d.mesh, d.lighter)).collect();
    assert_eq!(lit, [(id(10), Some(0)), (id(20), None), (id(30), None)]);
}

#[test]
fn a_snapshot_rebuilds_the_same_scene() {
    let mut sg = SceneGraph::new();
    let t = |x: f64| Transform {
        translation: [x, 0.0, 0.0],
        ..Transform::IDENTITY
    };
    group(&mut sg, 1, t(1.0), 0);
    group(&mut sg, 2, t(2.0), 1);
    element(&mut sg, 10, t(0.5), 2);
    element(&mut sg, 20, t(-0.5), 1);
    element(&mut sg, 30, t(3.0), 0);
    // Children out of id order, a hidden group, a detached node, one never initialized.
    sg.apply_all(&[
        SgMessage::DetachSgNode { id: id(1) },
        attach(1, 0),
        SgMessage::SetSgNodeVisible {
            id: id(2),
            visible: false,
        },
        SgMessage::DetachSgNode { id: id(30) },
        create(40, SgNodeKind::Group),
        set(40, SgNodeDesc::Group { transform: t(4.0) }),
    ])
    .expect("changes");
    node(
        &mut sg,
        50,
        SgNodeDesc::Camera(CameraDesc {
            eye: [0.0, -5.0, 1.0],
            ..Default::default()
        }),
    );
    sg.apply_all(&[
        attach(50, 1),
        SgMessage::SetUltranautView {
            view: Some(Box::new(CameraDesc {
                eye: [1.0, -4.0, 2.0],
                ..Default::default()
            })),
        },
    ])
    .expect("camera");
    let mut rebuilt = SceneGraph::new();
    rebuilt
        .apply_all(&sg.snapshot())
        .expect("the snapshot applies");
    assert_eq!(rebuilt.scene_hash(), sg.scene_hash());
    // Everything but the change stamps.
    let shape = |g: &SceneGraph| -> Vec<_> {
        g.nodes
            .iter()
            .map(|(id, n)| {
                let n = n.clone();
                (
                    *id,
                    n.kind,
                    n.desc,
                    n.initialized,
                    n.visible,
                    n.parent,
                    n.children,
                )
            })
            .collect()
    };
    assert_eq!(shape(&rebuilt), shape(&sg));
    assert_eq!(rebuilt.ultranaut_view(), sg.ultranaut_view());
    assert_eq!(
        rebuilt.node(ROOT).map(|n| n.children().to_vec()),
        Some(vec![id(1)])
    );
}
