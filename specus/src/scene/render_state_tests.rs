//! Unit tests of render state in the scene graph: point and spot lights carried to world space in
//! f64, fog propagated to subtrees, their validation, content keys and bounds.

use ermes::{
    FogDesc, FogMode, LightDesc, MaterialDesc, NodeId, PrimitivesDesc, SgMessage, SgNodeDesc,
    SgNodeKind, Transform,
};

use super::*;

fn add(sg: &mut SceneGraph, n: u32, desc: SgNodeDesc, parent: u32) {
    sg.add_node(NodeId(n), desc, NodeId(parent))
        .expect("valid node");
}

fn tri() -> PrimitivesDesc {
    PrimitivesDesc {
        positions: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        indices: vec![0, 1, 2],
        ..Default::default()
    }
}

fn group(t: Transform) -> SgNodeDesc {
    SgNodeDesc::Group { transform: t }
}

fn mesh_with_prims(sg: &mut SceneGraph, n: u32, parent: u32) {
    add(
        sg,
        n,
        SgNodeDesc::Mesh {
            transform: Transform::IDENTITY,
        },
        parent,
    );
    add(sg, n + 1, SgNodeDesc::Primitives(tri()), n);
}

fn spot_with(direction: [f32; 3], cutoff_deg: f32, exponent: f32) -> LightDesc {
    LightDesc::Spot {
        position: [1.0, 2.0, 3.0],
        direction,
        color: [1.0; 3],
        cutoff_deg,
        exponent,
        attenuation: [1.0, 0.0, 0.0],
    }
}

fn spot() -> LightDesc {
    spot_with([1.0, 0.0, 0.0], 30.0, 4.0)
}

#[test]
fn point_and_spot_lights_are_carried_to_world_space_in_f64() {
    let mut sg = SceneGraph::new();
    let quarter_turn_z = [
        0.0,
        0.0,
        std::f32::consts::FRAC_1_SQRT_2,
        std::f32::consts::FRAC_1_SQRT_2,
    ];
    let t = Transform {
        translation: [1.5e11, -3.0e10, 0.25],
        rotation: quarter_turn_z,
        scale: [1.0; 3],
    };
    add(&mut sg, 1, group(t), 0);
    let point = LightDesc::Point {
        position: [0.5, 0.0, 0.0],
        color: [1.0; 3],
        attenuation: [1.0, 0.5, 0.25],
    };
    add(&mut sg, 2, SgNodeDesc::Light(point), 1);
    add(&mut sg, 3, SgNodeDesc::Light(spot()), 1);
    let lights = sg.extract_frame(super::Anchoring::Camera).lights;
    let LightDesc::Point { position, .. } = lights[0].light else {
        panic!("{:?}", lights[0]);
    };
    // (0.5, 0, 0) turned a quarter about Z is (0, 0.5, 0); the offset is kept to the last bit.
    assert_eq!(position, [1.5e11, -3.0e10 + 0.5, 0.25]);
    let LightDesc::Spot {
        position,
        direction,
        cutoff_deg,
        ..
    } = lights[1].light
    else {
        panic!("{:?}", lights[1]);
    };
    assert!((position[0] - (1.5e11 - 2.0)).abs() < 1e-4, "{position:?}");
    assert!((position[1] - (-3.0e10 + 1.0)).abs() < 1e-4, "{position:?}");
    assert!(direction[0].abs() < 1e-6 && (direction[1] - 1.0).abs() < 1e-6);
    assert_eq!(cutoff_deg, 30.0);
}

#[test]
fn bad_lights_and_fog_are_rejected_naming_the_node() {
    let bad_lights = [
        LightDesc::Point {
            position: [f64::NAN, 0.0, 0.0],
            color: [1.0; 3],
            attenuation: [1.0, 0.0, 0.0],
        },
        LightDesc::Point {
            position: [0.0; 3],
            color: [1.0; 3],
            attenuation: [0.0; 3],
        },
        spot_with([1.0, 0.0, 0.0], 95.0, 4.0),
        spot_with([0.0; 3], 30.0, 4.0),
        spot_with([1.0, 0.0, 0.0], 30.0, -1.0),
    ];
    let bad_fogs = [
        FogMode::Linear {
            start: 10.0,
            end: 10.0,
        },
        FogMode::Exp { density: -0.1 },
        FogMode::Exp2 {
            density: f32::INFINITY,
        },
    ];
    let descs = bad_lights
        .into_iter()
        .map(SgNodeDesc::Light)
        .chain(bad_fogs.into_iter().map(|mode| {
            SgNodeDesc::Fog(FogDesc {
                mode,
                color: [0.5; 3],
            })
        }));
    for desc in descs {
        let mut sg = SceneGraph::new();
        let id = NodeId(9);
        sg.apply(&SgMessage::CreateSgNode {
            id,
            kind: desc.kind(),
        })
        .expect("create");
        let err = sg
            .apply(&SgMessage::SetSgNode {
                id,
                desc: Box::new(desc.clone()),
            })
            .expect_err("invalid");
        assert!(err.to_string().contains("node#9"), "{desc:?}: {err}");
        assert!(err.to_string().contains("SetSgNode"), "{err}");
    }
}

#[test]
fn fog_propagates_to_the_subtree_and_the_nearest_wins() {
    let fog = |density| FogDesc {
        mode: FogMode::Exp { density },
        color: [0.5; 3],
    };
    let mut sg = SceneGraph::new();
    add(&mut sg, 1, group(Transform::IDENTITY), 0);
    add(&mut sg, 2, SgNodeDesc::Fog(fog(0.1)), 1);
    add(&mut sg, 3, group(Transform::IDENTITY), 1);
    add(&mut sg, 4, SgNodeDesc::Fog(fog(0.2)), 3);
    mesh_with_prims(&mut sg, 10, 1);
    mesh_with_prims(&mut sg, 20, 3);
    mesh_with_prims(&mut sg, 30, 0);
    let d = sg.extract_drawables();
    let fogs: Vec<_> = d.iter().map(|d| (d.mesh.0, d.fog)).collect();
    assert_eq!(
        fogs,
        vec![(20, Some(fog(0.2))), (10, Some(fog(0.1))), (30, None)]
    );
    // One fog per group, and only under a group.
    let mut sg2 = sg.clone();
    let id = NodeId(5);
    let msgs = [
        SgMessage::CreateSgNode {
            id,
            kind: SgNodeKind::Fog,
        },
        SgMessage::SetSgNode {
            id,
            desc: Box::new(SgNodeDesc::Fog(fog(0.3))),
        },
        SgMessage::InitializeSgNode { id },
    ];
    sg2.apply_all(&msgs).expect("fog node");
    assert!(matches!(
        sg2.apply(&SgMessage::AttachSgNodeToSgNode {
            child: id,
            parent: NodeId(1)
        }),
        Err(SceneError::SlotTaken { .. })
    ));
    assert!(matches!(
        sg2.apply(&SgMessage::AttachSgNodeToSgNode {
            child: id,
            parent: NodeId(10)
        }),
        Err(SceneError::InvalidParent { .. })
    ));
    // Hiding the fog node lifts its fog.
    sg.apply(&SgMessage::SetSgNodeVisible {
        id: NodeId(4),
        visible: false,
    })
    .expect("hide");
    assert_eq!(sg.extract_drawables()[0].fog, Some(fog(0.1)));
}

#[test]
fn equal_content_gives_equal_keys_and_bounds_follow_the_mesh() {
    let mut sg = SceneGraph::new();
    let t = |x: f64| Transform::from_translation([x, 0.0, 0.0]);
    add(&mut sg, 1, SgNodeDesc::Mesh { transform: t(10.0) }, 0);
    add(&mut sg, 2, SgNodeDesc::Primitives(tri()), 1);
    add(&mut sg, 3, SgNodeDesc::Material(MaterialDesc::default()), 1);
    add(
        &mut sg,
        4,
        SgNodeDesc::Mesh {
            transform: t(-1e12),
        },
        0,
    );
    add(&mut sg, 5, SgNodeDesc::Primitives(tri()), 4);
    add(&mut sg, 6, SgNodeDesc::Material(MaterialDesc::default()), 4);
    let d = sg.extract_drawables();
    assert_eq!(d[0].primitives_key, d[1].primitives_key);
    assert_eq!(d[0].material_key, d[1].material_key);
    assert_ne!(Some(d[0].primitives_key), d[0].material_key);
    let b = d[1].bounds.expect("bounds");
    assert_eq!(b.center.x, -1e12 + 0.5);
    // Any change to the content changes the key.
    let mut other = tri();
    other.positions[2][1] = 1.0 + f32::EPSILON;
    sg.apply(&SgMessage::SetSgNode {
        id: NodeId(5),
        desc: Box::new(SgNodeDesc::Primitives(other)),
    })
    .expect("set");
    let d = sg.extract_drawables();
    assert_ne!(d[0].primitives_key, d[1].primitives_key);
}
