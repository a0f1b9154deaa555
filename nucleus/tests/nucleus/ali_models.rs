//! The ALI calls stored models use: cellulae with full transforms, primitives from a Data item in the
//! Tabularium mesh format, material alpha modes and camera clip ranges — their messages and their
//! errors.

use ermes::{AlphaMode, SgMessage, SgNodeDesc};
use nucleus::{Channel, NucleusError};
use tabularium::import::mesh::{MeshData, MeshTopology};

/// A channel with legion `lib` holding `files` (name, bytes), loaded (the crate's helper, in a
/// folder of this module's own).
fn channel(name: &str, files: &[(&str, Vec<u8>)]) -> Channel {
    crate::channel(&format!("ali-models-{name}"), files)
}

/// The scene-graph messages of starting `ch`'s root.
fn start(ch: Channel) -> Result<Vec<SgMessage>, NucleusError> {
    crate::start(ch).map(|mut n| crate::sg(&mut n))
}

fn quad() -> Vec<u8> {
    MeshData {
        positions: vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ],
        normals: vec![[0.0, 0.0, 1.0]; 4],
        uvs: vec![[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]],
        colors: vec![[1.0, 0.0, 0.0, 1.0]; 4],
        indices: vec![0, 1, 2, 0, 2, 3],
        topology: MeshTopology::Triangles,
        tangents: Vec::new(),
        uvs1: Vec::new(),
    }
    .encode()
}

const ROOT: &str = r#"
#include "ali.h"
#include "lib.h"
void _new_() {
    /* Rotated +90 degrees about Z, scaled 2, at (10, 0, 0). */
    ALI_InstanceCellula(UM_TAB_lib_Quad, true, 10, 0, 0, 0, 0, 0.70710678118654752, 0.70710678118654752, 2, 2, 2);
}
"#;

const QUAD: &str = r#"
#include "ali.h"
void _new_() {
    u32 prims, mat, mesh, cam, n;
    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    n = ALI_SgPrimitivesFromData(prims, 0, UM_SG_DATA_COLORS);
    if (n != 2)
        ALI_SgCreateNode(99);
    ALI_SgInitialize(prims);
    mat = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialAlpha(mat, UM_SG_ALPHA_MASK, 0.5);
    ALI_SgInitialize(mat);
    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mat, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
    /* A camera 5 m along this cellula's +X axis, looking at its origin. */
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 5, 0, 1, 0, 0, 0, 45);
    ALI_SgCameraClip(cam, 0.5, 50);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
}
"#;

/// A mesh item of three line segments (a closed triangle) without normals.
fn segments() -> Vec<u8> {
    MeshData {
        positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        indices: vec![0, 1, 1, 2, 2, 0],
        topology: MeshTopology::Lines,
        ..MeshData::default()
    }
    .encode()
}

/// Checks that `ALI_SgPrimitivesFromData` counts three primitives (segments), else stops.
const SEGMENTS: &str = r#"
#include "ali.h"
void _new_() {
    u32 prims, mesh;
    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    if (ALI_SgPrimitivesFromData(prims, 0, 0) != 3)
        ALI_SgCreateNode(99);
    ALI_SgInitialize(prims);
    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
}
"#;

#[test]
fn a_line_mesh_item_sends_line_primitives_and_counts_segments() {
    let root = ROOT.replace("UM_TAB_lib_Quad", "UM_TAB_lib_Wire");
    let msgs = start(channel(
        "wire",
        &[
            ("Root.c", root.into_bytes()),
            ("Wire.c", SEGMENTS.into()),
            ("Wire.umesh", segments()),
        ],
    ))
    .expect("start");
    let p = msgs
        .iter()
        .filter_map(SgMessage::set_desc)
        .find_map(|d| match d {
            SgNodeDesc::Primitives(p) => Some(p),
            _ => None,
        })
        .expect("primitives");
    assert_eq!(p.topology, ermes::Topology::Lines);
    assert_eq!(p.indices, [0, 1, 1, 2, 2, 0]);
    assert!(p.normals.is_empty(), "no normals: lit facing the viewer");
}

#[test]
fn full_transforms_data_primitives_alpha_and_clip_reach_the_scene_graph() {
    let msgs = start(channel(
        "good",
        &[
            ("Root.c", ROOT.into()),
            ("Quad.c", QUAD.into()),
            ("Quad.umesh", quad()),
        ],
    ))
    .expect("start");
    let descs: Vec<&SgNodeDesc> = msgs.iter().filter_map(SgMessage::set_desc).collect();
    // The quad's cellula: translation, rotation and scale as given.
    let groups: Vec<_> = descs
        .iter()
        .filter_map(|d| match d {
            SgNodeDesc::Group { transform } => Some(*transform),
            _ => None,
        })
        .collect();
    assert_eq!(groups.len(), 2);
    assert_eq!(groups[1].translation, [10.0, 0.0, 0.0]);
    assert_eq!(groups[1].scale, [2.0; 3]);
    assert!((groups[1].rotation[2] - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-6);
    let p = descs
        .iter()
        .find_map(|d| match d {
            SgNodeDesc::Primitives(p) => Some(p),
            _ => None,
        })
        .expect("primitives");
    assert_eq!((p.positions.len(), p.indices.len()), (4, 6));
    assert_eq!(p.colors, vec![[1.0, 0.0, 0.0, 1.0]; 4], "UM_SG_DATA_COLORS");
    let m = descs
        .iter()
        .find_map(|d| match d {
            SgNodeDesc::Material(m) => Some(m),
            _ => None,
        })
        .expect("material");
    assert_eq!(m.alpha, AlphaMode::Mask { cutoff: 0.5 });
    // The camera is sent first in its cellula's frame (made, not yet attached), then, attached to
    // the root, again in the root's: the last description counts.
    let cameras: Vec<_> = descs
        .iter()
        .filter_map(|d| match d {
            SgNodeDesc::Camera(c) => Some(c),
            _ => None,
        })
        .collect();
    assert_eq!(cameras[0].eye, [5.0, 0.0, 1.0]);
    let c = cameras.last().expect("camera");
    assert_eq!((c.near, c.far), (0.5, 50.0));
    // The camera is placed in the quad's frame: 5 m along its +X (root +Y, scaled 2) from (10, 0, 0).
    let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9);
    assert!(close(c.eye, [10.0, 10.0, 2.0]), "{:?}", c.eye);
    assert!(close(c.target, [10.0, 0.0, 0.0]), "{:?}", c.target);
    assert!(c.up[2] > 0.99, "{:?}", c.up);
}

#[test]
fn bad_data_items_flags_modes_and_clip_ranges_are_clear_errors() {
    let cases = [
        (
            "ALI_SgPrimitivesFromData(ALI_SgCreateNode(UM_SG_PRIMITIVES), 3, 0);",
            "has no Data item 3 (it has 2)",
        ),
        (
            "ALI_SgPrimitivesFromData(ALI_SgCreateNode(UM_SG_PRIMITIVES), 0, 6);",
            "unknown flags 0x6",
        ),
        (
            "ALI_SgPrimitivesFromData(ALI_SgCreateNode(UM_SG_PRIMITIVES), 1, 0);",
            "lib/Root: Root.umesh: mesh data byte 0: bad magic",
        ),
        (
            "ALI_SgPrimitivesFromData(ALI_SgCreateNode(UM_SG_MATERIAL), 0, 0);",
            "expected a primitives node",
        ),
        (
            "ALI_SgMaterialAlpha(ALI_SgCreateNode(UM_SG_MATERIAL), 7, 0.5);",
            "alpha mode 7",
        ),
        (
            "ALI_SgMaterialAlpha(ALI_SgCreateNode(UM_SG_MATERIAL), UM_SG_ALPHA_MASK, 1.5);",
            "cutoff 1.5 is not within 0..1",
        ),
        (
            "ALI_SgCameraClip(ALI_SgCreateNode(UM_SG_CAMERA), 10, 1);",
            "need 0 < near < far",
        ),
        (
            "ALI_InstanceCellula(UM_TAB_lib_Root, true, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1);",
            "quaternion [0.0, 0.0, 0.0, 0.0] has no direction",
        ),
        (
            "ALI_InstanceCellula(UM_TAB_lib_Root, true, 0, 0, 0, 0, 0, 0, 1, 1.0 / 0.0, 1, 1);",
            "must be finite",
        ),
    ];
    for (i, (body, expect)) in cases.iter().enumerate() {
        let src =
            format!("#include \"ali.h\"\n#include \"lib.h\"\nvoid _new_() {{\n    {body}\n}}\n");
        let err = start(channel(
            &format!("bad{i}"),
            &[
                ("Root.c", src.into_bytes()),
                ("Root.amesh", quad()),
                ("Root.umesh", b"not a mesh, not at all".to_vec()),
            ],
        ))
        .expect_err(body);
        let msg = err.to_string();
        assert!(msg.contains(expect), "{body}: {msg}");
    }
}
