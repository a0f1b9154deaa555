//! Tests of what the glTF specification allows beyond the core path: the extension policy
//! (required ones refused by name, optional ones noted), `KHR_mesh_quantization`,
//! `KHR_texture_transform`, `EXT_texture_webp`, and the choice among several scenes.

use std::path::Path;

use gltf::json::Value;

use super::mesh;
use super::tests::{b64, bytes, err, import, json, png, triangle};
use super::{ImportOptions, NoResources, import_slice};

/// The decoded mesh item of the first (mesh) record.
fn first_mesh(v: &Value) -> mesh::MeshData {
    let imp = import(v).expect("import");
    let item = imp
        .records
        .iter()
        .flat_map(|r| &r.data)
        .find(|d| d.kind == crate::record::DataKind::Mesh)
        .expect("a mesh item");
    mesh::decode(&item.bytes).expect("mesh")
}

#[test]
fn required_extensions_are_refused_by_name_and_optional_ones_noted() {
    let mut v = triangle();
    v["extensionsUsed"] = json(r#"["KHR_draco_mesh_compression"]"#);
    v["extensionsRequired"] = json(r#"["KHR_draco_mesh_compression"]"#);
    let e = err(&v);
    assert!(
        e.contains("extensionsRequired[0]")
            && e.contains("requires extension KHR_draco_mesh_compression")
            && e.contains("KHR_mesh_quantization"),
        "{e}"
    );
    // Optional: imported, with a note naming it.
    v.as_object_mut()
        .expect("root")
        .remove("extensionsRequired");
    let imp = import(&v).expect("optional extension");
    assert!(
        imp.stats
            .notes
            .iter()
            .any(|n| n.contains("extensionsUsed[0]: KHR_draco_mesh_compression is not supported")),
        "{:?}",
        imp.stats.notes
    );
    // Supported ones may be required (gltf-json alone would refuse KHR_mesh_quantization).
    v["extensionsUsed"] = json(r#"["KHR_mesh_quantization", "KHR_texture_transform"]"#);
    v["extensionsRequired"] = json(r#"["KHR_mesh_quantization", "KHR_texture_transform"]"#);
    let imp = import(&v).expect("supported extensions");
    assert!(
        imp.stats
            .notes
            .iter()
            .all(|n| !n.contains("extensionsUsed"))
    );
}

/// The triangle with its positions as `component_type` (normalized or not) at `scale`, and
/// `extensionsUsed` as given.
fn quantized_triangle(component_type: u32, normalized: bool, used: &str) -> Value {
    let mut bin = Vec::new();
    // Positions (0,0,0), (100,0,0), (0,100,0) as 16-bit or 8-bit integers, padded to 4 bytes.
    for p in [[0u16, 0, 0], [100, 0, 0], [0, 100, 0]] {
        for x in p {
            match component_type {
                5120 | 5121 => bin.push(x as u8),
                _ => bin.extend_from_slice(&x.to_le_bytes()),
            }
        }
        match component_type {
            5120 | 5121 => bin.push(0),
            _ => bin.extend_from_slice(&[0, 0]),
        }
    }
    let stride = bin.len() / 3;
    let mut v = triangle();
    v["buffers"] = json(&format!(
        r#"[{{ "byteLength": {}, "uri": "data:application/octet-stream;base64,{}" }}]"#,
        bin.len(),
        b64(&bin)
    ));
    v["bufferViews"] = json(&format!(
        r#"[{{ "buffer": 0, "byteLength": {}, "byteStride": {stride} }}]"#,
        bin.len()
    ));
    v["accessors"] = json(&format!(
        r#"[{{ "bufferView": 0, "componentType": {component_type}, "normalized": {normalized},
               "count": 3, "type": "VEC3", "min": [0, 0, 0], "max": [100, 100, 0] }}]"#
    ));
    let prim = &mut v["meshes"][0]["primitives"][0];
    prim["attributes"] = json(r#"{ "POSITION": 0 }"#);
    prim.as_object_mut().expect("prim").remove("indices");
    if !used.is_empty() {
        v["extensionsUsed"] = json(used);
    }
    v
}

#[test]
fn quantized_positions_need_the_extension_and_are_dequantized() {
    // Without KHR_mesh_quantization a SHORT position is invalid, and the error says why.
    let e = err(&quantized_triangle(5123, false, ""));
    assert!(
        e.contains("attributes.POSITION") && e.contains("need KHR_mesh_quantization"),
        "{e}"
    );
    let used = r#"["KHR_mesh_quantization"]"#;
    let m = first_mesh(&quantized_triangle(5123, false, used));
    assert_eq!(m.positions[1], [100.0, 0.0, 0.0]);
    // Normalized unsigned bytes: 100 / 255.
    let m = first_mesh(&quantized_triangle(5121, true, used));
    assert_eq!(m.positions[2], [0.0, 100.0 / 255.0, 0.0]);
    // Normalized signed shorts: 100 / 32767.
    let m = first_mesh(&quantized_triangle(5122, true, used));
    assert_eq!(m.positions[1][0], 100.0 / 32767.0);
    // A normalized UNSIGNED_INT is not among the extension's types either.
    let e = err(&quantized_triangle(5125, false, used));
    assert!(e.contains("attributes.POSITION"), "{e}");
}

/// The triangle textured with a red image whose texture info carries `transform`.
fn transformed_triangle(transform: &str) -> Value {
    let mut v = triangle();
    v["extensionsUsed"] = json(r#"["KHR_texture_transform"]"#);
    v["images"] = json(&format!(
        r#"[{{ "uri": "data:image/png;base64,{}" }}]"#,
        b64(&png([255, 0, 0, 255]))
    ));
    v["textures"] = json(r#"[{ "source": 0 }]"#);
    v["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = json(&format!(
        r#"{{ "index": 0, "extensions": {{ "KHR_texture_transform": {transform} }} }}"#
    ));
    v
}

/// The generated source of the model's mesh tabula (its materials' code).
fn mesh_source(v: &Value) -> String {
    let imp = import(v).expect("import");
    let record = imp
        .records
        .iter()
        .find(|r| {
            r.data
                .iter()
                .any(|d| d.kind == crate::record::DataKind::Mesh)
        })
        .expect("a mesh tabula");
    record.procedural.as_ref().expect("code").source.clone()
}

/// The `ALI_SgTextureUv` calls of `src`, trimmed.
fn uv_calls(src: &str) -> Vec<String> {
    src.lines()
        .filter(|l| l.contains("ALI_SgTextureUv"))
        .map(|l| l.trim().to_string())
        .collect()
}

#[test]
fn texture_transforms_reach_the_texture_node_and_the_uvs_stay_as_stored() {
    // The extension's own example (the lower-left quadrant of the image, turned 90°) is the
    // texture node's: the mesh keeps the file's UVs, Specus transforms them per fragment.
    let v = transformed_triangle(
        r#"{ "offset": [0, 1], "rotation": 1.57079632679, "scale": [0.5, 0.5] }"#,
    );
    assert_eq!(first_mesh(&v).uvs, [[0.0, 1.0], [1.0, 1.0], [0.0, 0.0]]);
    assert_eq!(
        uv_calls(&mesh_source(&v)),
        ["ALI_SgTextureUv(t, 0, 0.0, 1.0, 1.5707964, 0.5, 0.5);"]
    );
    // Offset and scale alone.
    let v = transformed_triangle(r#"{ "offset": [0.25, 0.5], "scale": [2, 3] }"#);
    assert_eq!(
        uv_calls(&mesh_source(&v)),
        ["ALI_SgTextureUv(t, 0, 0.25, 0.5, 0.0, 2.0, 3.0);"]
    );
    // A value that is not finite is refused with its place.
    let e = err(&transformed_triangle(r#"{ "rotation": 1e40 }"#));
    assert!(
        e.contains("baseColorTexture.extensions.KHR_texture_transform"),
        "{e}"
    );
    // The transform's texCoord picks another UV set, which this primitive lacks: noted.
    let imp = import(&transformed_triangle(r#"{ "texCoord": 1 }"#)).expect("import");
    assert!(
        imp.stats
            .notes
            .iter()
            .any(|n| n.contains("samples TEXCOORD_1, which it lacks")),
        "{:?}",
        imp.stats.notes
    );
}

#[test]
fn each_map_samples_its_own_uv_set_through_its_own_transform() {
    let transform = r#"{ "offset": [0.5, 0], "scale": [2, 2] }"#;
    // The base colour on TEXCOORD_0 untransformed; `slot` on TEXCOORD_1 with `transform`.
    let with_map = |slot: &str| {
        let mut v = transformed_triangle("{}");
        v["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = json(r#"{ "index": 0 }"#);
        v["meshes"][0]["primitives"][0]["attributes"]["TEXCOORD_1"] = json("2");
        v["materials"][0][slot] = json(&format!(
            r#"{{ "index": 0, "texCoord": 1, "extensions": {{ "KHR_texture_transform": {transform} }} }}"#
        ));
        v
    };
    // A normal map (its extension kept as raw JSON by the glTF crate) and an emissive map (parsed).
    for slot in ["normalTexture", "emissiveTexture"] {
        let v = with_map(slot);
        let imp = import(&v).expect("import");
        assert!(
            !imp.stats.notes.iter().any(|n| n.contains("TEXCOORD")),
            "{slot}: {:?}",
            imp.stats.notes
        );
        let m = first_mesh(&v);
        assert_eq!(
            (m.uvs.len(), m.uvs1.len()),
            (3, 3),
            "{slot}: both sets kept"
        );
        assert_eq!(
            uv_calls(&mesh_source(&v)),
            ["ALI_SgTextureUv(t, 1, 0.5, 0.0, 0.0, 2.0, 2.0);"],
            "{slot}"
        );
    }
    // The extension's texCoord overrides the reference's.
    let mut v = with_map("occlusionTexture");
    v["materials"][0]["occlusionTexture"]["texCoord"] = json("0");
    v["materials"][0]["occlusionTexture"]["extensions"]["KHR_texture_transform"]["texCoord"] =
        json("1");
    assert_eq!(
        uv_calls(&mesh_source(&v)),
        ["ALI_SgTextureUv(t, 1, 0.5, 0.0, 0.0, 2.0, 2.0);"]
    );
    // A raw extension that is not an object is refused with its place.
    let mut v = with_map("normalTexture");
    v["materials"][0]["normalTexture"]["extensions"]["KHR_texture_transform"] = json("[1, 2]");
    let e = err(&v);
    assert!(
        e.contains("normalTexture.extensions.KHR_texture_transform") && e.contains("not an object"),
        "{e}"
    );
    // Three sets: the third is drawn with the first, noted.
    let mut v = with_map("normalTexture");
    v["materials"][0]["emissiveTexture"] = json(r#"{ "index": 0, "texCoord": 2 }"#);
    let imp = import(&v).expect("import");
    assert!(
        imp.stats.notes.iter().any(|n| n.contains(
            "samples TEXCOORD_0, TEXCOORD_1, TEXCOORD_2; a mesh keeps two UV sets, so TEXCOORD_2 drawn with TEXCOORD_0"
        )),
        "{:?}",
        imp.stats.notes
    );
}

#[test]
fn webp_textures_are_decoded_and_basisu_ones_refused_by_name() {
    let mut webp = Vec::new();
    image::RgbaImage::from_pixel(2, 2, image::Rgba([0, 0, 255, 255]))
        .write_with_encoder(image::codecs::webp::WebPEncoder::new_lossless(&mut webp))
        .expect("webp");
    let mut v = triangle();
    v["extensionsUsed"] = json(r#"["EXT_texture_webp"]"#);
    v["extensionsRequired"] = json(r#"["EXT_texture_webp"]"#);
    v["images"] = json(&format!(
        r#"[{{ "uri": "data:image/webp;base64,{}" }}]"#,
        b64(&webp)
    ));
    v["textures"] = json(r#"[{ "extensions": { "EXT_texture_webp": { "source": 0 } } }]"#);
    v["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = json(r#"{ "index": 0 }"#);
    let imp = import(&v).expect("webp");
    let image = imp
        .records
        .iter()
        .find(|r| r.legion == super::IMAGE_LEGION)
        .expect("catalogue image");
    let stored = &image.data[0].bytes;
    assert!(stored.starts_with(b"\x89PNG"), "stored as PNG");
    let decoded = image::load_from_memory(stored).expect("png").to_rgba8();
    assert_eq!(decoded.get_pixel(1, 1).0, [0, 0, 255, 255]);

    // A texture whose only image is KTX2.
    v["extensionsUsed"] = json(r#"["KHR_texture_basisu"]"#);
    v.as_object_mut()
        .expect("root")
        .remove("extensionsRequired");
    v["textures"] = json(r#"[{ "extensions": { "KHR_texture_basisu": { "source": 0 } } }]"#);
    let e = err(&v);
    assert!(
        e.contains("textures[0].extensions.KHR_texture_basisu")
            && e.contains("requires extension KHR_texture_basisu"),
        "{e}"
    );
    // With a PNG fallback as its core source, the fallback is used.
    v["images"] = json(&format!(
        r#"[{{ "uri": "data:image/png;base64,{}" }}]"#,
        b64(&png([0, 255, 0, 255]))
    ));
    v["textures"] =
        json(r#"[{ "source": 0, "extensions": { "KHR_texture_basisu": { "source": 0 } } }]"#);
    import(&v).expect("the PNG fallback");
}

#[test]
fn a_scene_is_chosen_by_number() {
    let mut v = triangle();
    v["nodes"] = json(
        r#"[ { "name": "A", "mesh": 0 }, { "name": "B", "mesh": 0, "translation": [5, 0, 0] } ]"#,
    );
    v["scenes"] = json(r#"[ { "nodes": [0] }, { "nodes": [1] } ]"#);
    let with = |scene: Option<usize>| {
        import_slice(
            &bytes(&v),
            Path::new("models/tri.gltf"),
            &NoResources,
            &ImportOptions {
                scene,
                ..ImportOptions::default()
            },
        )
    };
    let names = |imp: &super::Import| -> Vec<String> {
        imp.records.iter().map(|r| r.name.clone()).collect()
    };
    let first = with(None).expect("default scene");
    assert!(
        names(&first).iter().any(|n| n == "N0_A"),
        "{:?}",
        names(&first)
    );
    assert!(
        first
            .stats
            .notes
            .iter()
            .any(|n| n.contains("2 scenes; imported scenes[0]"))
    );
    let second = with(Some(1)).expect("scene 1");
    let n = names(&second);
    assert!(
        n.iter().any(|n| n == "N1_B") && !n.iter().any(|n| n == "N0_A"),
        "{n:?}"
    );
    let e = with(Some(2)).expect_err("no scene 2").to_string();
    assert!(e.contains("scenes[2]") && e.contains("--scene"), "{e}");
}

/// The triangle's node animated by one channel: `times` and `values` in the buffer after the
/// triangle's bytes.
fn animated_triangle(
    path: &str,
    interpolation: &str,
    times: &[f32],
    values: &[f32],
    width: usize,
) -> Value {
    let mut bin = super::tests::triangle_bin();
    let t_at = bin.len();
    times
        .iter()
        .for_each(|x| bin.extend_from_slice(&x.to_le_bytes()));
    let v_at = bin.len();
    values
        .iter()
        .for_each(|x| bin.extend_from_slice(&x.to_le_bytes()));
    let mut v = triangle();
    v["buffers"][0] = json(&format!(
        r#"{{ "byteLength": {}, "uri": "data:application/octet-stream;base64,{}" }}"#,
        bin.len(),
        b64(&bin)
    ));
    let views = v["bufferViews"].as_array_mut().expect("views");
    views.push(json(&format!(
        r#"{{ "buffer": 0, "byteOffset": {t_at}, "byteLength": {} }}"#,
        times.len() * 4
    )));
    views.push(json(&format!(
        r#"{{ "buffer": 0, "byteOffset": {v_at}, "byteLength": {} }}"#,
        values.len() * 4
    )));
    let accessors = v["accessors"].as_array_mut().expect("accessors");
    accessors.push(json(&format!(
        r#"{{ "bufferView": 3, "componentType": 5126, "count": {}, "type": "SCALAR" }}"#,
        times.len()
    )));
    accessors.push(json(&format!(
        r#"{{ "bufferView": 4, "componentType": 5126, "count": {}, "type": "{}" }}"#,
        values.len() / width,
        if width == 4 { "VEC4" } else { "VEC3" }
    )));
    v["animations"] = json(&format!(
        r#"[{{ "channels": [{{ "sampler": 0, "target": {{ "node": 0, "path": "{path}" }} }}],
              "samplers": [{{ "input": 3, "output": 4, "interpolation": "{interpolation}" }}] }}]"#
    ));
    v
}

#[test]
fn node_animations_become_motion_items_and_bad_keys_are_named() {
    let v = animated_triangle(
        "translation",
        "LINEAR",
        &[0.0, 2.0],
        &[0.0, 0.0, 0.0, 1.0, 2.0, 3.0],
        3,
    );
    let imp = import(&v).expect("import");
    let node = imp
        .records
        .iter()
        .find(|r| r.name == "N0_Tri")
        .expect("node");
    let src = &node.procedural.as_ref().expect("code").source;
    assert!(src.contains("ALI_CellulaAnimate(0);"), "{src}");
    let item = &node.data[0];
    assert_eq!(item.kind, crate::record::DataKind::Animation);
    let m = super::motion::decode(&item.bytes).expect("motion");
    // The node is a root: its translation keys are turned Z-up (glTF +Y becomes +Z, +Z becomes -Y).
    assert_eq!(m.duration, 2.0);
    let k = &m.channels[0].values;
    assert!(
        (k[3] - 1.0).abs() < 1e-6 && (k[4] + 3.0).abs() < 1e-6 && (k[5] - 2.0).abs() < 1e-6,
        "{k:?}"
    );
    // The bounds (which the view frames) cover the whole sweep: the unit triangle (glTF x-y plane,
    // Z-up x-z) at the origin at t = 0 and moved by glTF (1, 2, 3), Z-up (1, -3, 2), at t = 2 s.
    let (lo, hi) = imp.bounds.expect("bounds");
    let close = |a: [f64; 3], b: [f64; 3]| (0..3).all(|i| (a[i] - b[i]).abs() < 1e-6);
    assert!(
        close(lo, [0.0, -3.0, 0.0]) && close(hi, [2.0, 0.0, 3.0]),
        "{lo:?} .. {hi:?}"
    );

    // Times that do not increase, too few outputs, a zero rotation, a negative time.
    let e = err(&animated_triangle(
        "translation",
        "LINEAR",
        &[1.0, 1.0],
        &[0.0; 6],
        3,
    ));
    assert!(
        e.contains("animations[0].samplers[0].input") && e.contains("do not increase"),
        "{e}"
    );
    let e = err(&animated_triangle(
        "translation",
        "CUBICSPLINE",
        &[0.0, 1.0],
        &[0.0; 6],
        3,
    ));
    assert!(
        e.contains("animations[0].samplers[0].output") && e.contains("need 6"),
        "{e}"
    );
    let e = err(&animated_triangle("rotation", "STEP", &[0.0], &[0.0; 4], 4));
    assert!(e.contains("the rotation is zero"), "{e}");
    let e = err(&animated_triangle("scale", "STEP", &[-1.0], &[1.0; 3], 3));
    assert!(e.contains("negative time"), "{e}");
    // A channel for a node that does not exist.
    let mut v = animated_triangle("scale", "STEP", &[0.0], &[1.0; 3], 3);
    v["animations"][0]["channels"][0]["target"]["node"] = Value::from(9);
    let e = err(&v);
    assert!(e.contains("animations[0].channels[0].target.node"), "{e}");
    // Morph weights are noted, not played.
    let mut v = animated_triangle("scale", "STEP", &[0.0], &[1.0; 3], 3);
    v["animations"][0]["channels"][0]["target"]["path"] = Value::from("weights");
    let imp = import(&v).expect("weights");
    assert!(
        imp.stats
            .notes
            .iter()
            .any(|n| n.contains("morph target weights are not played"))
    );
}

#[test]
fn an_accessor_without_a_buffer_view_is_zeros() {
    // glTF 2.0 §5.1.1 (gltf-json alone refuses this valid file).
    let mut v = triangle();
    v["accessors"][2]
        .as_object_mut()
        .expect("uv accessor")
        .remove("bufferView");
    v["images"] = json(&format!(
        r#"[{{ "uri": "data:image/png;base64,{}" }}]"#,
        b64(&png([255, 0, 0, 255]))
    ));
    v["textures"] = json(r#"[{ "source": 0 }]"#);
    v["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"] = json(r#"{ "index": 0 }"#);
    let m = first_mesh(&v);
    assert_eq!(m.uvs, vec![[0.0, 0.0]; 3]);
}
