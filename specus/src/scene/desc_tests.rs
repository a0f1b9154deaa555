//! Unit tests of the validation of node descriptions: primitives, textures, cameras and transforms,
//! lighters — each bad description rejected with its node, the scene unchanged.

use ermes::{CameraDesc, NodeId, PrimitivesDesc, SgNodeDesc, SgNodeKind, TextureDesc, Transform};

use super::tests::*;
use super::*;

#[test]
fn invalid_primitives_are_rejected() {
    let mut sg = SceneGraph::new();
    sg.apply(&create(1, SgNodeKind::Primitives))
        .expect("create");
    type Check = fn(&PrimitivesFault) -> bool;
    let cases: Vec<(PrimitivesDesc, Check)> = vec![
        (
            PrimitivesDesc {
                indices: vec![0, 1, 3],
                ..tri()
            },
            |f| {
                matches!(
                    f,
                    PrimitivesFault::IndexOutOfRange {
                        at: 2,
                        index: 3,
                        vertex_count: 3
                    }
                )
            },
        ),
        (
            PrimitivesDesc {
                normals: vec![[0.0, 0.0, 1.0]],
                ..tri()
            },
            |f| {
                matches!(
                    f,
                    PrimitivesFault::LengthMismatch {
                        attribute: "normals",
                        ..
                    }
                )
            },
        ),
        (
            PrimitivesDesc {
                uvs: vec![[0.0; 2]; 4],
                ..tri()
            },
            |f| {
                matches!(
                    f,
                    PrimitivesFault::LengthMismatch {
                        attribute: "uvs",
                        ..
                    }
                )
            },
        ),
        (
            PrimitivesDesc {
                colors: vec![[1.0; 4]; 2],
                ..tri()
            },
            |f| {
                matches!(
                    f,
                    PrimitivesFault::LengthMismatch {
                        attribute: "colors",
                        ..
                    }
                )
            },
        ),
        (
            PrimitivesDesc {
                positions: vec![[0.0; 3], [f32::NAN, 0.0, 0.0], [0.0; 3]],
                ..tri()
            },
            |f| {
                matches!(
                    f,
                    PrimitivesFault::NonFinite {
                        attribute: "positions",
                        vertex: 1
                    }
                )
            },
        ),
        (
            PrimitivesDesc {
                positions: vec![[0.0; 3], [0.0; 3], [0.0, f32::INFINITY, 0.0]],
                ..tri()
            },
            |f| {
                matches!(
                    f,
                    PrimitivesFault::NonFinite {
                        attribute: "positions",
                        vertex: 2
                    }
                )
            },
        ),
        (
            PrimitivesDesc {
                indices: vec![0, 1, 2, 0],
                ..tri()
            },
            |f| matches!(f, PrimitivesFault::IndexCountNotTriangles { count: 4 }),
        ),
        (
            PrimitivesDesc {
                tangents: vec![[1.0, 0.0, 0.0, 1.0]; 2],
                ..tri()
            },
            |f| {
                matches!(
                    f,
                    PrimitivesFault::LengthMismatch {
                        attribute: "tangents",
                        len: 2,
                        expected: 3
                    }
                )
            },
        ),
        (
            PrimitivesDesc {
                tangents: vec![
                    [1.0, 0.0, 0.0, 1.0],
                    [0.0, 1.0, 0.0, 0.0],
                    [1.0, 0.0, 0.0, -1.0],
                ],
                ..tri()
            },
            |f| matches!(f, PrimitivesFault::TangentSign { vertex: 1, w } if *w == 0.0),
        ),
        (
            PrimitivesDesc {
                indices: vec![0, 1, 2],
                topology: ermes::Topology::Lines,
                ..tri()
            },
            |f| matches!(f, PrimitivesFault::IndexCountNotLines { count: 3 }),
        ),
        (
            PrimitivesDesc {
                indices: vec![0, 3],
                topology: ermes::Topology::Points,
                ..tri()
            },
            |f| {
                matches!(
                    f,
                    PrimitivesFault::IndexOutOfRange {
                        at: 1,
                        index: 3,
                        ..
                    }
                )
            },
        ),
    ];
    for (desc, check) in cases {
        let e = rejected(&mut sg, set(1, SgNodeDesc::Primitives(desc)));
        match &e {
            SceneError::InvalidPrimitives {
                id: NodeId(1),
                fault,
                ..
            } => assert!(check(fault), "{e}"),
            other => panic!("unexpected {other}"),
        }
    }
    sg.apply(&set(1, SgNodeDesc::Primitives(tri())))
        .expect("valid primitives");
}

#[test]
fn invalid_textures_are_rejected() {
    let mut sg = SceneGraph::new();
    sg.apply(&create(1, SgNodeKind::Texture)).expect("create");
    let e = rejected(
        &mut sg,
        set(
            1,
            SgNodeDesc::Texture(TextureDesc {
                width: 2,
                height: 2,
                rgba8: vec![0; 15],
                sampler: Default::default(),
                role: ermes::TextureRole::Color,
                uv: Default::default(),
            }),
        ),
    );
    assert!(matches!(
        e,
        SceneError::InvalidTexture {
            fault: TextureFault::ByteLength {
                len: 15,
                expected: 16,
                ..
            },
            ..
        }
    ));
    let e = rejected(
        &mut sg,
        set(
            1,
            SgNodeDesc::Texture(TextureDesc {
                width: 0,
                height: 4,
                rgba8: vec![],
                sampler: Default::default(),
                role: ermes::TextureRole::Color,
                uv: Default::default(),
            }),
        ),
    );
    assert!(matches!(
        e,
        SceneError::InvalidTexture {
            fault: TextureFault::ZeroSize { .. },
            ..
        }
    ));
}

#[test]
fn bad_uv_mappings_are_rejected_and_every_texture_setting_changes_the_content_key() {
    let mut sg = SceneGraph::new();
    sg.apply(&create(1, SgNodeKind::Texture)).expect("create");
    let good = TextureDesc {
        width: 1,
        height: 1,
        rgba8: vec![200; 4],
        sampler: Default::default(),
        role: ermes::TextureRole::Color,
        uv: Default::default(),
    };
    let with_uv = |uv: ermes::UvMapping| SgNodeDesc::Texture(TextureDesc { uv, ..good.clone() });
    let e = rejected(
        &mut sg,
        set(
            1,
            with_uv(ermes::UvMapping {
                set: 2,
                ..Default::default()
            }),
        ),
    );
    assert!(
        matches!(
            e,
            SceneError::InvalidTexture {
                fault: TextureFault::UvSet { set: 2 },
                ..
            }
        ),
        "{e}"
    );
    let e = rejected(
        &mut sg,
        set(
            1,
            with_uv(ermes::UvMapping {
                rotation: f32::NAN,
                ..Default::default()
            }),
        ),
    );
    assert!(
        matches!(
            e,
            SceneError::InvalidTexture {
                fault: TextureFault::UvTransformNotFinite,
                ..
            }
        ),
        "{e}"
    );
    // The same image as another role or through other UVs is other content: it is uploaded
    // differently (data maps without sRGB decoding) and its material draws differently.
    let variants = [
        SgNodeDesc::Texture(good.clone()),
        SgNodeDesc::Texture(TextureDesc {
            role: ermes::TextureRole::Emissive,
            ..good.clone()
        }),
        SgNodeDesc::Texture(TextureDesc {
            role: ermes::TextureRole::Normal { scale: 1.0 },
            ..good.clone()
        }),
        SgNodeDesc::Texture(TextureDesc {
            role: ermes::TextureRole::Normal { scale: 0.5 },
            ..good.clone()
        }),
        with_uv(ermes::UvMapping {
            set: 1,
            ..Default::default()
        }),
        with_uv(ermes::UvMapping {
            rotation: 0.5,
            ..Default::default()
        }),
    ];
    let keys: std::collections::HashSet<ContentKey> = variants.iter().map(content_key).collect();
    assert_eq!(keys.len(), variants.len());
}

#[test]
fn invalid_camera_and_transform_are_rejected() {
    let mut sg = SceneGraph::new();
    sg.apply_all(&[create(1, SgNodeKind::Camera), create(2, SgNodeKind::Group)])
        .expect("create");
    let bad = CameraDesc {
        up: [0.0, 1.0, 0.0],
        eye: [0.0, -5.0, 0.0],
        ..Default::default()
    };
    rejected(&mut sg, set(1, SgNodeDesc::Camera(bad)));
    rejected(
        &mut sg,
        set(
            1,
            SgNodeDesc::Camera(CameraDesc {
                near: 0.0,
                ..Default::default()
            }),
        ),
    );
    let t = Transform {
        translation: [f64::NAN, 0.0, 0.0],
        ..Transform::IDENTITY
    };
    let e = rejected(&mut sg, set(2, SgNodeDesc::Group { transform: t }));
    assert!(matches!(e, SceneError::InvalidDesc { id: NodeId(2), .. }));
}

#[test]
fn invalid_lighters_are_rejected_with_the_node() {
    let mut sg = SceneGraph::new();
    sg.apply_all(&[create(3, SgNodeKind::Lighter)])
        .expect("create");
    let good = ermes::LighterDesc::default();
    for bad in [
        ermes::LighterDesc { order: 0, ..good },
        ermes::LighterDesc { order: 9, ..good },
        ermes::LighterDesc {
            samples: 15,
            ..good
        },
        ermes::LighterDesc {
            samples: 65537,
            ..good
        },
        ermes::LighterDesc {
            sky: [f32::NAN, 0.0, 0.0],
            ..good
        },
        ermes::LighterDesc {
            sky: [0.0, -1.0, 0.0],
            ..good
        },
        ermes::LighterDesc {
            horizon: [0.0, 0.0, f32::INFINITY],
            ..good
        },
        ermes::LighterDesc {
            ground: [-0.1, 0.0, 0.0],
            ..good
        },
        ermes::LighterDesc { bounces: 5, ..good },
        ermes::LighterDesc {
            max_edge: f32::NAN,
            ..good
        },
        ermes::LighterDesc {
            max_edge: -1.0,
            ..good
        },
        ermes::LighterDesc {
            max_edge: f32::INFINITY,
            ..good
        },
        ermes::LighterDesc {
            environment_scale: f32::NAN,
            ..good
        },
        ermes::LighterDesc {
            environment_scale: -0.5,
            ..good
        },
    ] {
        let e = rejected(&mut sg, set(3, SgNodeDesc::Lighter(bad)));
        assert!(
            matches!(e, SceneError::InvalidDesc { id: NodeId(3), .. }),
            "{bad:?}: {e}"
        );
    }
    sg.apply(&set(3, SgNodeDesc::Lighter(good))).expect("valid");
}
