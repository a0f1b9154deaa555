//! Tests of the importer on small models built here: what a good model becomes, and that every kind of
//! bad input is an error naming the file and the JSON path.

use std::path::Path;

use gltf::json::Value;

use super::mesh;
use super::{ImportError, ImportLimits, ImportOptions, NoResources, import_slice};
use crate::record::DataKind;

pub(super) fn b64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut out = String::new();
    for c in bytes.chunks(3) {
        let n = (u32::from(c[0]) << 16)
            | (u32::from(*c.get(1).unwrap_or(&0)) << 8)
            | u32::from(*c.get(2).unwrap_or(&0));
        for k in 0..4 {
            if k <= c.len() {
                out.push(A[((n >> (18 - 6 * k)) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
    out
}

/// The binary of a unit right triangle in the XY plane: positions (36 bytes), u16 indices (6 + 2
/// padding), uvs (24 bytes).
pub(super) fn triangle_bin() -> Vec<u8> {
    let mut bin = Vec::new();
    for p in [[0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]] {
        p.iter()
            .for_each(|x| bin.extend_from_slice(&x.to_le_bytes()));
    }
    for i in [0u16, 1, 2, 0] {
        bin.extend_from_slice(&i.to_le_bytes());
    }
    for uv in [[0f32, 1.0], [1.0, 1.0], [0.0, 0.0]] {
        uv.iter()
            .for_each(|x| bin.extend_from_slice(&x.to_le_bytes()));
    }
    bin
}

pub(super) fn png(rgba: [u8; 4]) -> Vec<u8> {
    let img = image::RgbaImage::from_pixel(2, 2, image::Rgba(rgba));
    let mut out = std::io::Cursor::new(Vec::new());
    img.write_to(&mut out, image::ImageFormat::Png)
        .expect("encode");
    out.into_inner()
}

/// A one-triangle model with its buffer in a data URI; tests edit the JSON.
pub(super) fn triangle() -> Value {
    let bin = triangle_bin();
    let text = format!(
        r#"{{
  "asset": {{ "version": "2.0" }},
  "scene": 0,
  "scenes": [ {{ "nodes": [0] }} ],
  "nodes": [ {{ "name": "Tri", "mesh": 0, "translation": [1, 2, 3] }} ],
  "meshes": [ {{ "name": "TriMesh", "primitives": [ {{
      "attributes": {{ "POSITION": 0, "TEXCOORD_0": 2 }}, "indices": 1, "material": 0 }} ] }} ],
  "materials": [ {{ "name": "Red", "pbrMetallicRoughness": {{ "baseColorFactor": [1, 0, 0, 1] }} }} ],
  "buffers": [ {{ "byteLength": {}, "uri": "data:application/octet-stream;base64,{}" }} ],
  "bufferViews": [
    {{ "buffer": 0, "byteOffset": 0, "byteLength": 36 }},
    {{ "buffer": 0, "byteOffset": 36, "byteLength": 6 }},
    {{ "buffer": 0, "byteOffset": 44, "byteLength": 24 }}
  ],
  "accessors": [
    {{ "bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
       "min": [0, 0, 0], "max": [1, 1, 0] }},
    {{ "bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR" }},
    {{ "bufferView": 2, "componentType": 5126, "count": 3, "type": "VEC2" }}
  ]
}}"#,
        bin.len(),
        b64(&bin)
    );
    gltf::json::deserialize::from_str(&text).expect("template")
}

pub(super) fn bytes(v: &Value) -> Vec<u8> {
    gltf::json::serialize::to_vec(v).expect("json")
}

pub(super) fn import(v: &Value) -> Result<super::Import, ImportError> {
    import_slice(
        &bytes(v),
        Path::new("models/tri.gltf"),
        &NoResources,
        &ImportOptions::default(),
    )
}

pub(super) fn err(v: &Value) -> String {
    let e = import(v).expect_err("must fail").to_string();
    assert!(e.starts_with("models/tri.gltf: "), "names the file: {e}");
    e
}

#[test]
fn a_triangle_becomes_node_mesh_scene_and_view_tabulae() {
    let imp = import(&triangle()).expect("import");
    assert_eq!(imp.legion, "tri");
    let names: Vec<String> = imp.records.iter().map(|r| r.qualified_name()).collect();
    assert_eq!(
        names,
        ["tri/M0_TriMesh", "tri/N0_Tri", "tri/Scene", "tri/View"]
    );
    let mesh_record = &imp.records[0];
    assert_eq!(mesh_record.data.len(), 1);
    assert_eq!(
        (mesh_record.data[0].name.as_str(), mesh_record.data[0].kind),
        ("p000.umesh", DataKind::Mesh)
    );
    let m = mesh::decode(&mesh_record.data[0].bytes).expect("decodes");
    assert_eq!(m.indices, [0, 1, 2]);
    assert_eq!(m.uvs[2], [0.0, 0.0]);
    // No NORMAL in the model: computed, area-weighted; the triangle is counter-clockwise about +Z.
    assert_eq!(m.normals, vec![[0.0, 0.0, 1.0]; 3]);
    let src = &mesh_record.procedural.as_ref().expect("code").source;
    assert!(src.contains("UM_SG_DIFFUSE, 1.0, 0.0, 0.0, 1.0"), "{src}");
    assert!(
        src.contains("ALI_SgPrimitivesFromData(prims, item, flags)"),
        "{src}"
    );
    // References: node -> mesh, scene -> node, view -> scene.
    assert_eq!(imp.records[1].references[0].serial, mesh_record.serial);
    assert_eq!(imp.records[2].references[0].serial, imp.records[1].serial);
    assert_eq!(imp.records[3].references[0].serial, imp.root);
    // The node's translation, turned Z-up by the scene: glTF (1, 2, 3) is (1, -3, 2).
    let scene_src = &imp.records[2].procedural.as_ref().expect("code").source;
    assert!(scene_src.contains("UM_TAB_tri_N0_Tri"), "{scene_src}");
    let (lo, hi) = imp.bounds.expect("bounds");
    let close = |a: [f64; 3], b: [f64; 3]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9);
    assert!(
        close(lo, [1.0, -3.0, 2.0]) && close(hi, [2.0, -3.0, 3.0]),
        "{lo:?} {hi:?}"
    );
    assert!(
        imp.header.contains("#define UM_TAB_tri_Scene "),
        "{}",
        imp.header
    );
    assert_eq!((imp.stats.triangles, imp.stats.vertices), (1, 3));
}

#[test]
fn bad_accessors_name_their_json_path() {
    let mut v = triangle();
    v["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = Value::from(99);
    let e = err(&v);
    assert!(
        e.contains("meshes[0].primitives[0].attributes.POSITION"),
        "{e}"
    );
    assert!(e.contains("out of range"), "{e}");

    let mut v = triangle();
    v["accessors"][0]["componentType"] = Value::from(5121);
    let e = err(&v);
    assert!(e.contains("attributes.POSITION (accessors[0])"), "{e}");
    assert!(e.contains("UNSIGNED_BYTE, expected VEC3 of FLOAT"), "{e}");

    let mut v = triangle();
    v["accessors"][0]["count"] = Value::from(1000);
    let e = err(&v);
    assert!(e.contains("accessors[0]"), "{e}");
    assert!(
        e.contains("count 1000 × stride 12") && e.contains("exceeds bufferViews[0]"),
        "{e}"
    );

    let mut v = triangle();
    v["bufferViews"][0]["byteLength"] = Value::from(400);
    let e = err(&v);
    assert!(
        e.contains("bufferViews[0]: bytes 0..+400 exceed buffers[0]"),
        "{e}"
    );

    let mut v = triangle();
    v["accessors"][1]["componentType"] = Value::from(5126);
    let e = err(&v);
    assert!(
        e.contains("meshes[0].primitives[0].indices (accessors[1])"),
        "{e}"
    );

    let mut v = triangle();
    v["accessors"][2]["count"] = Value::from(2);
    let e = err(&v);
    assert!(
        e.contains("TEXCOORD_0") && e.contains("has 2 elements, POSITION has 3"),
        "{e}"
    );
}

#[test]
fn an_index_out_of_range_is_an_error() {
    let mut bin = triangle_bin();
    bin[36..38].copy_from_slice(&7u16.to_le_bytes());
    let mut v = triangle();
    v["buffers"][0]["uri"] = Value::from(format!(
        "data:application/octet-stream;base64,{}",
        b64(&bin)
    ));
    let e = err(&v);
    assert!(e.contains("meshes[0].primitives[0].indices"), "{e}");
    assert!(
        e.contains("index 7 is out of range: POSITION has 3 vertices"),
        "{e}"
    );
}

#[test]
fn missing_files_malformed_json_cycles_and_shears_are_errors() {
    let dir = tempfile::tempdir().expect("tempdir");
    let mut v = triangle();
    v["buffers"][0]["uri"] = Value::from("missing%20file.bin");
    let e = import_slice(
        &bytes(&v),
        &dir.path().join("tri.gltf"),
        &super::Folder(dir.path().to_path_buf()),
        &ImportOptions::default(),
    )
    .expect_err("missing")
    .to_string();
    assert!(
        e.contains("buffers[0].uri: cannot read") && e.contains("missing file.bin"),
        "{e}"
    );

    let e = err_bytes(b"{ \"asset\": ");
    assert!(e.contains("invalid glTF JSON"), "{e}");

    let mut v = triangle();
    v["nodes"][0]["children"] = Value::from(vec![Value::from(0)]);
    let e = err(&v);
    assert!(
        e.contains("nodes[0].children[0]: the node hierarchy has a cycle"),
        "{e}"
    );

    let mut v = triangle();
    v["nodes"][0] = gltf::json::deserialize::from_str(
        r#"{ "mesh": 0, "matrix": [1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] }"#,
    )
    .expect("node");
    let e = err(&v);
    assert!(
        e.contains("nodes[0].matrix: is not a translation-rotation-scale matrix"),
        "{e}"
    );

    let mut v = triangle();
    v["scenes"][0]["nodes"] = Value::from(vec![Value::from(5)]);
    let e = err(&v);
    assert!(e.contains("scenes[0].nodes[0]"), "{e}");
}

pub(super) fn err_bytes(b: &[u8]) -> String {
    import_slice(
        b,
        Path::new("models/tri.gltf"),
        &NoResources,
        &ImportOptions::default(),
    )
    .expect_err("must fail")
    .to_string()
}

#[test]
fn a_matrix_is_decomposed_in_f64() {
    let mut v = triangle();
    // Rotation +90° about Z, scale 2, translation (5, 0, 0), column-major.
    v["nodes"][0] = gltf::json::deserialize::from_str(
        r#"{ "mesh": 0, "matrix": [0, 2, 0, 0, -2, 0, 0, 0, 0, 0, 2, 0, 5, 0, 0, 1] }"#,
    )
    .expect("node");
    let trs = super::scene::local_trs(
        &super::error::Ctx { file: "m".into() },
        &gltf::json::deserialize::from_slice(&bytes(&v)).expect("root"),
        0,
    )
    .expect("trs");
    assert!((trs.scale - glam::DVec3::splat(2.0)).length() < 1e-12);
    assert!((trs.translation - glam::DVec3::new(5.0, 0.0, 0.0)).length() < 1e-12);
    let z = glam::DQuat::from_rotation_z(std::f64::consts::FRAC_PI_2);
    assert!(trs.rotation.dot(z).abs() > 1.0 - 1e-9, "{:?}", trs.rotation);
    import(&v).expect("imports");
}

#[test]
fn every_truncation_of_a_glb_is_an_error() {
    let v = triangle();
    let bin = triangle_bin();
    let mut json = v.clone();
    json["buffers"][0]
        .as_object_mut()
        .expect("buffer")
        .remove("uri");
    let mut j = bytes(&json);
    while !j.len().is_multiple_of(4) {
        j.push(b' ');
    }
    let mut glb = b"glTF".to_vec();
    glb.extend_from_slice(&2u32.to_le_bytes());
    glb.extend_from_slice(&((12 + 8 + j.len() + 8 + bin.len()) as u32).to_le_bytes());
    glb.extend_from_slice(&(j.len() as u32).to_le_bytes());
    glb.extend_from_slice(b"JSON");
    glb.extend_from_slice(&j);
    glb.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    glb.extend_from_slice(b"BIN\0");
    glb.extend_from_slice(&bin);
    let ok = import_slice(
        &glb,
        Path::new("tri.glb"),
        &NoResources,
        &ImportOptions::default(),
    );
    assert!(ok.is_ok(), "{:?}", ok.err());
    for n in 0..glb.len() {
        let r = import_slice(
            &glb[..n],
            Path::new("tri.glb"),
            &NoResources,
            &ImportOptions::default(),
        );
        assert!(
            r.is_err(),
            "a glb cut at {n} of {} bytes imported",
            glb.len()
        );
    }
}

#[test]
fn identical_images_are_one_catalogue_tabula_and_alpha_modes_reach_the_code() {
    let red = png([255, 0, 0, 128]);
    let mut v = triangle();
    let uri = format!("data:image/png;base64,{}", b64(&red));
    v["images"] = Value::from(vec![
        gltf::json::deserialize::from_str::<Value>(&format!(r#"{{ "uri": "{uri}" }}"#)).expect("i"),
        gltf::json::deserialize::from_str::<Value>(&format!(r#"{{ "uri": "{uri}" }}"#)).expect("i"),
    ]);
    v["textures"] = gltf::json::deserialize::from_str(r#"[ { "source": 0 }, { "source": 1 } ]"#)
        .expect("textures");
    v["materials"] = gltf::json::deserialize::from_str(
        r#"[ { "alphaMode": "MASK", "alphaCutoff": 0.3,
               "pbrMetallicRoughness": { "baseColorTexture": { "index": 0 } } },
             { "alphaMode": "BLEND",
               "pbrMetallicRoughness": { "baseColorTexture": { "index": 1 } } } ]"#,
    )
    .expect("materials");
    let prim = v["meshes"][0]["primitives"][0].clone();
    let mut second = prim.clone();
    second["material"] = Value::from(1);
    v["meshes"][0]["primitives"] = Value::from(vec![prim, second]);
    let imp = import(&v).expect("import");
    let images: Vec<_> = imp
        .records
        .iter()
        .filter(|r| r.legion == "images")
        .collect();
    assert_eq!(images.len(), 1, "one image for two identical ones");
    assert_eq!(imp.stats.images_shared, 1);
    let mesh_record = &imp.records[0];
    assert_eq!(mesh_record.references.len(), 1);
    assert_eq!(mesh_record.references[0].serial, images[0].serial);
    assert_eq!(
        images[0].data[0].bytes, red,
        "PNG stored as the model held it"
    );
    let src = &mesh_record.procedural.as_ref().expect("code").source;
    assert!(
        src.contains("ALI_SgMaterialAlpha(m, UM_SG_ALPHA_MASK, 0.3);"),
        "{src}"
    );
    assert!(
        src.contains("ALI_SgMaterialAlpha(m, UM_SG_ALPHA_BLEND, 0.0);"),
        "{src}"
    );
    assert_eq!(src.matches(&images[0].name).count(), 2, "{src}");
    assert!(imp.images_header.contains(&images[0].name));
    assert_eq!(mesh_record.data.len(), 2);

    // A broken image is an error naming it.
    let mut v2 = v.clone();
    v2["images"][1]["uri"] = Value::from("data:image/png;base64,iVBORw0KGgo=");
    let e = err(&v2);
    assert!(e.contains("images[1]: image:"), "{e}");
}

#[test]
fn strips_sparse_accessors_and_limits() {
    let mut v = triangle();
    v["meshes"][0]["primitives"][0]["mode"] = Value::from(5);
    v["meshes"][0]["primitives"][0]
        .as_object_mut()
        .expect("prim")
        .remove("indices");
    let imp = import(&v).expect("strip");
    let m = mesh::decode(&imp.records[0].data[0].bytes).expect("mesh");
    assert_eq!(m.indices, [0, 1, 2]);

    // Sparse: vertex 2 moved to z = 1 by a substitution read from the index bytes (index 2, u16)
    // and the first 12 bytes of positions (0, 0, 0) -- so vertex 2 becomes the origin.
    let mut v = triangle();
    v["accessors"][0]["sparse"] = gltf::json::deserialize::from_str(
        r#"{ "count": 1, "indices": { "bufferView": 1, "byteOffset": 4, "componentType": 5123 },
             "values": { "bufferView": 0 } }"#,
    )
    .expect("sparse");
    let imp = import(&v).expect("sparse");
    let m = mesh::decode(&imp.records[0].data[0].bytes).expect("mesh");
    assert_eq!(m.positions[2], [0.0, 0.0, 0.0]);

    let mut v = triangle();
    v["accessors"][0]["count"] = Value::from(1u64 << 40);
    v["accessors"][0]["sparse"] = gltf::json::deserialize::from_str(
        r#"{ "count": 0, "indices": { "bufferView": 1, "componentType": 5123 },
             "values": { "bufferView": 0 } }"#,
    )
    .expect("sparse");
    v["accessors"][0]
        .as_object_mut()
        .expect("accessor")
        .remove("bufferView");
    let e = import_slice(
        &bytes(&v),
        Path::new("models/tri.gltf"),
        &NoResources,
        &ImportOptions {
            legion: Some("t".into()),
            limits: ImportLimits::default(),
            sh: None,
            scene: None,
            animation: None,
        },
    )
    .expect_err("limit")
    .to_string();
    assert!(e.contains("exceeds the import limit"), "{e}");

    let e = import_slice(
        &bytes(&triangle()),
        Path::new("x.gltf"),
        &NoResources,
        &ImportOptions {
            legion: Some("not a name".into()),
            limits: ImportLimits::default(),
            sh: None,
            scene: None,
            animation: None,
        },
    )
    .expect_err("legion")
    .to_string();
    assert!(e.contains("not a C identifier"), "{e}");
}

#[test]
fn storing_is_one_transaction_and_refuses_serial_collisions() {
    let dir = tempfile::tempdir().expect("tempdir");
    let store = crate::Store::open(&dir.path().join("s.redb")).expect("open");
    let imp = import(&triangle()).expect("import");
    let out = imp.store(&store).expect("store");
    assert_eq!(out.created.len(), imp.records.len());
    assert!(
        imp.store(&store).expect("again").created.is_empty(),
        "unchanged"
    );
    assert!(store.verify().expect("verify").problems.is_empty());
    let members = store.legions().expect("legions");
    assert_eq!(members.get("tri").map(Vec::len), Some(4));
    assert_eq!(
        store.legion_header("tri").expect("header").as_deref(),
        Some(imp.header.as_str())
    );
    // Another tabula already holds the serial of tri/Scene: nothing of the import is written.
    let dir2 = tempfile::tempdir().expect("tempdir");
    let store2 = crate::Store::open(&dir2.path().join("s.redb")).expect("open");
    store2
        .put(&crate::Record::new(imp.root, "other", "Thing"))
        .expect("put");
    let e = imp.store(&store2).expect_err("collision").to_string();
    assert!(e.contains("tri/Scene and other/Thing"), "{e}");
    assert_eq!(store2.record_count().expect("count"), 1);
    // The closure of the view is everything but nothing else.
    let t = store.tabularium_for(imp.view).expect("closure");
    assert!(t.by_name("tri/M0_TriMesh").is_ok());
    assert!(t.header("tri.h").is_some());
}

pub(super) fn json(text: &str) -> Value {
    gltf::json::deserialize::from_str(text).expect("json")
}

fn source_of<'a>(imp: &'a super::Import, name: &str) -> &'a str {
    let r = imp
        .records
        .iter()
        .find(|r| r.qualified_name() == name)
        .unwrap_or_else(|| panic!("no {name}"));
    &r.procedural.as_ref().expect("code").source
}

/// The numbers passed to the first call in `src` that starts with `call` (its handle argument is
/// not a number, so it is left out), and where the call is.
fn call_args(src: &str, call: &str) -> (usize, Vec<f64>) {
    let at = src
        .find(call)
        .unwrap_or_else(|| panic!("`{call}` not in:\n{src}"));
    let rest = &src[at + call.len()..];
    let args = rest[..rest.find(')').expect("call")]
        .split(',')
        .filter_map(|a| a.trim().parse::<f64>().ok())
        .collect();
    (at, args)
}

fn close_to(got: &[f64], want: &[f64]) -> bool {
    got.len() == want.len() && got.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-6)
}

/// The triangle (node 0) with KHR_lights_punctual: a point light (node 1, a child of node 0, itself
/// at glTF (1, 2, 3)), a sun shining straight down (node 2) and a spot (node 3) shining along glTF
/// -X. The point light comes first depth-first; the sun is still created first.
fn lit_triangle() -> Value {
    let mut v = triangle();
    v["extensionsUsed"] = json(r#"["KHR_lights_punctual"]"#);
    v["extensions"] = json(
        r#"{ "KHR_lights_punctual": { "lights": [
            { "name": "Bulb", "type": "point", "color": [1, 0.5, 0.25], "intensity": 40, "range": 10 },
            { "name": "Sun", "type": "directional", "intensity": 0.8 },
            { "name": "Spot", "type": "spot", "intensity": 15,
              "spot": { "innerConeAngle": 0.2, "outerConeAngle": 0.6 } }
        ] } }"#,
    );
    v["nodes"][0]["children"] = json("[1]");
    v["nodes"][0]["translation"] = json("[1, 2, 3]");
    let half = std::f64::consts::FRAC_1_SQRT_2;
    let nodes = [
        r#"{ "name": "BulbNode", "translation": [0, 1, 0],
             "extensions": { "KHR_lights_punctual": { "light": 0 } } }"#
            .to_string(),
        format!(
            r#"{{ "name": "SunNode", "rotation": [{}, 0, 0, {half}],
                 "extensions": {{ "KHR_lights_punctual": {{ "light": 1 }} }} }}"#,
            -half
        ),
        format!(
            r#"{{ "name": "SpotNode", "translation": [0, 5, 0], "rotation": [0, {half}, 0, {half}],
                 "extensions": {{ "KHR_lights_punctual": {{ "light": 2 }} }} }}"#
        ),
    ];
    for n in nodes {
        if let Some(list) = v["nodes"].as_array_mut() {
            list.push(json(&n));
        }
    }
    v["scenes"][0]["nodes"] = json("[0, 2, 3]");
    v
}

#[test]
fn lights_are_created_by_the_scene_tabula_and_the_sun_casts_shadows() {
    let imp = import(&lit_triangle()).expect("import");
    assert_eq!((imp.stats.lights, imp.stats.sun), (3, true));
    let scene = source_of(&imp, "tri/Scene");
    let at = |s: &str| {
        scene
            .find(s)
            .unwrap_or_else(|| panic!("`{s}` not in:\n{scene}"))
    };
    // glTF -Y (straight down) is Z-up -Z; the sun's colour is white x 0.8 lx / 1 lx.
    let (sun, args) = call_args(scene, "ALI_SgLightDirectional(sun, ");
    assert!(
        close_to(&args, &[0.0, 0.0, -1.0, 0.8, 0.8, 0.8]),
        "{args:?}"
    );
    let shadower = at("ALI_SgShadower(shadower, sun, 2048, UM_SG_SHADOW_PCF, 1);");
    at("ALI_SgShadowerBias(shadower, 0.0, 1.0, 0.0);");
    at("ALI_SgAttach(shadower, UM_SG_CELLULA);");
    at("ALI_SgAttach(sun, UM_SG_CELLULA);");
    // The point light at glTF (1, 3, 3) (its parent's translation plus its own) is Z-up (1, -3, 3);
    // 40 cd with range 10 m: kq = max(1 / 40, 15 / 100).
    let (point, args) = call_args(scene, "ALI_SgLightPoint(light, ");
    let want = [1.0, -3.0, 3.0, 1.0, 0.5, 0.25, 1.0, 0.0, 0.15];
    assert!(close_to(&args, &want), "{args:?}");
    // The spot turned +90 degrees about glTF Y shines along glTF -X, which stays -X Z-up; 15 cd
    // (kq 1 / 15), cutoff 0.6 rad, half as bright at 0.4 rad.
    let (spot, args) = call_args(scene, "ALI_SgLightSpot(light, ");
    let exponent = 0.5f64.ln() / 0.4f64.cos().ln();
    let want = [
        0.0,
        0.0,
        5.0,
        -1.0,
        0.0,
        0.0,
        1.0,
        1.0,
        1.0,
        0.6f64.to_degrees(),
        exponent,
        1.0,
        0.0,
        1.0 / 15.0,
    ];
    assert!(
        args.len() == want.len() && args.iter().zip(want).all(|(a, b)| (a - b).abs() < 1e-4),
        "{args:?} vs {want:?}"
    );
    assert!(
        sun < shadower && shadower < point && point < spot,
        "{scene}"
    );
    assert!(
        scene.contains(
            "glTF light 2 \"Spot\" (spot, 15 cd, cone 0.2..0.6 rad) of nodes[3] \"SpotNode\""
        ),
        "{scene}"
    );
    // The view keeps its ambient sky but not its default sun.
    let view = source_of(&imp, "tri/View");
    assert!(view.contains("ALI_SgLightAmbient(sky"), "{view}");
    assert!(!view.contains("ALI_SgLightDirectional"), "{view}");
    // The light's node tabula says where its light is.
    let bulb = source_of(&imp, "tri/N1_BulbNode");
    assert!(
        bulb.contains("glTF light 0 \"Bulb\" (point, 40 cd, range 10 m)")
            && bulb.contains("is created by tri/Scene"),
        "{bulb}"
    );
    let scene_record = imp
        .records
        .iter()
        .find(|r| r.name == "Scene")
        .expect("scene");
    let lights = scene_record.interface.iter().find(|p| p.name == "lights");
    assert_eq!(
        lights.map(|p| &p.default),
        Some(&crate::record::ParamValue::Int(3))
    );
    assert!(
        imp.stats
            .notes
            .iter()
            .any(|n| n.contains("3 light(s) created by tri/Scene (1 directional, 1 point, 1 spot)")),
        "{:?}",
        imp.stats.notes
    );
}

#[test]
fn without_a_directional_light_the_view_keeps_its_sun_and_there_is_no_shadower() {
    let mut v = lit_triangle();
    v["extensions"]["KHR_lights_punctual"]["lights"][1]["type"] = Value::from("point");
    let imp = import(&v).expect("import");
    assert_eq!((imp.stats.lights, imp.stats.sun), (3, false));
    let scene = source_of(&imp, "tri/Scene");
    assert!(
        !scene.contains("ALI_SgShadower") && !scene.contains("(sun"),
        "{scene}"
    );
    assert_eq!(
        scene.matches("ALI_SgLightPoint(light, ").count(),
        2,
        "{scene}"
    );
    let view = source_of(&imp, "tri/View");
    assert!(view.contains("ALI_SgLightDirectional(sun, "), "{view}");

    // No lights at all: the scene and view are what they always were.
    let plain = import(&triangle()).expect("import");
    assert_eq!((plain.stats.lights, plain.stats.sun), (0, false));
    assert!(!source_of(&plain, "tri/Scene").contains("Light"));
    assert!(source_of(&plain, "tri/View").contains("ALI_SgLightDirectional(sun, "));
}

#[test]
fn a_light_node_under_two_parents_gives_two_lights() {
    let mut v = lit_triangle();
    // Node 3 (the spot) also under node 2 (the sun, turned -90 degrees about glTF X).
    v["nodes"][2]["children"] = json("[3]");
    let imp = import(&v).expect("import");
    assert_eq!(imp.stats.lights, 4);
    let scene = source_of(&imp, "tri/Scene");
    assert_eq!(scene.matches("ALI_SgLightSpot(").count(), 2, "{scene}");
}

#[test]
fn a_model_requiring_the_extension_is_accepted() {
    let mut v = lit_triangle();
    v["extensionsRequired"] = json(r#"["KHR_lights_punctual"]"#);
    import(&v).expect("KHR_lights_punctual is supported");
    // An extension the importer does not know still is refused.
    v["extensionsRequired"] = json(r#"["KHR_lights_punctual", "EXT_unknown"]"#);
    let e = err(&v);
    assert!(e.contains("extensionsRequired[1]"), "{e}");
}

#[test]
fn bad_light_values_name_their_json_path() {
    let light = |i: usize, key: &str, value: &str| {
        let mut v = lit_triangle();
        v["extensions"]["KHR_lights_punctual"]["lights"][i][key] = json(value);
        err(&v)
    };
    let path = "extensions.KHR_lights_punctual.lights";
    // JSON has no NaN: 1e39 overflows f32 to infinity.
    let e = light(1, "intensity", "1e39");
    assert!(
        e.contains(&format!(
            "{path}[1].intensity: must be finite and >= 0, got inf"
        )),
        "{e}"
    );
    let e = light(1, "intensity", "-2");
    assert!(e.contains(&format!("{path}[1].intensity")), "{e}");
    let e = light(0, "range", "-1");
    assert!(
        e.contains(&format!("{path}[0].range: must be finite and > 0, got -1")),
        "{e}"
    );
    let e = light(0, "range", "0");
    assert!(e.contains(&format!("{path}[0].range")), "{e}");
    let e = light(0, "color", "[1, -0.5, 0]");
    assert!(e.contains(&format!("{path}[0].color")), "{e}");
    let e = light(
        2,
        "spot",
        r#"{ "innerConeAngle": 0.7, "outerConeAngle": 0.5 }"#,
    );
    assert!(
        e.contains(&format!(
            "{path}[2].spot.outerConeAngle: 0.5 is less than innerConeAngle 0.7"
        )),
        "{e}"
    );
    let e = light(2, "spot", r#"{ "outerConeAngle": 2.0 }"#);
    assert!(e.contains(&format!("{path}[2].spot.outerConeAngle")), "{e}");
    let e = light(2, "spot", r#"{ "innerConeAngle": -0.1 }"#);
    assert!(e.contains(&format!("{path}[2].spot.innerConeAngle")), "{e}");
    // gltf-json's own checks, with the extension's JSON name in the path.
    let e = light(0, "type", r#""area""#);
    assert!(e.contains(&format!("{path}[0].type")), "{e}");
    let mut v = lit_triangle();
    v["extensions"]["KHR_lights_punctual"]["lights"][2]
        .as_object_mut()
        .map(|o| o.remove("spot"));
    let e = err(&v);
    assert!(e.contains(&format!("{path}[2].spot")), "{e}");
    let mut v = lit_triangle();
    v["nodes"][1]["extensions"]["KHR_lights_punctual"]["light"] = Value::from(9);
    let e = err(&v);
    assert!(
        e.contains("nodes[1].extensions.KHR_lights_punctual.light"),
        "{e}"
    );
}
