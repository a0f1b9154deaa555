//! `ultraport export`: what a tabula draws, written back as glTF, passes the Khronos glTF Validator
//! (vendored in `tests/assets/tools`, run with Node.js) and imports again to the same picture.

use super::*;

/// The Khronos validator's report of `file`: (errors, warnings, the first messages).
pub(super) fn validate(file: &Path) -> (u64, u64, String) {
    let script = root().join("tests/assets/tools/validate-gltf.js");
    let out = Command::new("node")
        .arg(&script)
        .arg(file)
        .output()
        .unwrap_or_else(|e| panic!("node (Node.js, installed by scripts/setup.sh): {e}"));
    assert!(
        out.status.success(),
        "the validator failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).expect("report");
    let issues = &report["issues"];
    let messages = issues["messages"]
        .as_array()
        .map(|m| {
            m.iter()
                .take(8)
                .map(|x| format!("{} {} at {}", x["code"], x["message"], x["pointer"]))
                .collect::<Vec<_>>()
                .join("\n")
        })
        .unwrap_or_default();
    (
        issues["numErrors"].as_u64().expect("numErrors"),
        issues["numWarnings"].as_u64().expect("numWarnings"),
        messages,
    )
}

/// A checker texture of red and white texels.
fn checker() -> Vec<u8> {
    let img = image::RgbaImage::from_fn(8, 8, |x, y| {
        if (x + y) % 2 == 0 {
            image::Rgba([220, 30, 30, 255])
        } else {
            image::Rgba([240, 240, 240, 255])
        }
    });
    encode(&img, image::ImageFormat::Png)
}

#[test]
fn an_export_passes_the_validator_and_imports_to_the_same_picture() {
    let dir = scratch("export-round-trip");
    let db = dir.join("store.redb");
    let mut m = Model::default();
    let tex = m.texture(&checker(), "image/png");
    let glow = m.texture(&checker(), "image/png");
    // The base colour tiled and turned by its texture transform; an emissive map on a second UV
    // set: both must come back as they were.
    let textured = m.material(json!({ "pbrMetallicRoughness": {
        "baseColorTexture": { "index": tex, "extensions": { "KHR_texture_transform": {
            "scale": [2.0, 3.0], "rotation": 0.4, "offset": [0.1, 0.0] } } },
        "metallicFactor": 0.0, "roughnessFactor": 0.6 },
        "emissiveFactor": [0.3, 0.3, 0.3],
        "emissiveTexture": { "index": glow, "texCoord": 1 } }));
    let red = m.material(json!({ "pbrMetallicRoughness": {
        "baseColorFactor": [0.8, 0.2, 0.1, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.5 },
        "emissiveFactor": [0.1, 0.0, 0.0] }));
    let wall = m.mesh(
        &[
            [-2.0, 0.0, -1.0],
            [2.0, 0.0, -1.0],
            [2.0, 2.0, -1.0],
            [-2.0, 2.0, -1.0],
        ],
        &[[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]],
        &[0, 1, 2, 0, 2, 3],
        Some(textured),
    );
    let diagonal = [0.0, 0.0, 0.5, 0.0, 1.0, 0.5, 0.5, 1.0];
    m.attribute(wall, "TEXCOORD_1", "VEC2", &diagonal, 4);
    let cube = m.cuboid([-0.5, 0.0, -0.5], [0.5, 1.0, 0.5], Some(red));
    let w = m.node(json!({ "name": "Wall", "mesh": wall }));
    // A rotated, scaled child, so the export must bake a composed transform.
    let c = m.node(
        json!({ "name": "Box", "mesh": cube, "translation": [1.0, 0.0, 0.5],
        "rotation": glam::Quat::from_rotation_y(0.6).to_array(), "scale": [0.8, 1.2, 0.8] }),
    );
    let parent =
        m.node(json!({ "name": "Group", "children": [c], "translation": [-0.5, 0.0, 0.0] }));
    let src = dir.join("Source.glb");
    let mut j = m.json(&[w, parent]);
    j["extensionsUsed"] = json!(["KHR_texture_transform"]);
    std::fs::write(&src, glb(&j, &m.bin)).expect("write");
    run_ok(&["import", &s(&src), "--db", &s(&db)]);

    let out = dir.join("Back.glb");
    let said = run_ok(&["export", "Source/View", &s(&out), "--db", &s(&db)]);
    assert!(
        said.contains("2 mesh(es)") && said.contains("2 texture(s)"),
        "{said}"
    );
    // The GLB's JSON chunk (length at byte 12, the JSON from byte 20).
    let bytes = std::fs::read(&out).expect("read");
    let len = u32::from_le_bytes(bytes[12..16].try_into().expect("4 bytes")) as usize;
    let doc: serde_json::Value = serde_json::from_slice(&bytes[20..20 + len]).expect("json");
    let materials = doc["materials"].as_array().expect("materials");
    let wall_material = materials
        .iter()
        .find(|m| m.get("emissiveTexture").is_some())
        .expect("the wall's material");
    assert_eq!(wall_material["emissiveTexture"]["texCoord"], json!(1));
    let transform = &wall_material["pbrMetallicRoughness"]["baseColorTexture"]["extensions"]["KHR_texture_transform"];
    assert_eq!(transform["scale"], json!([2.0, 3.0]), "{transform}");
    assert!((transform["rotation"].as_f64().expect("rotation") - 0.4).abs() < 1e-6);
    assert_eq!(doc["extensionsUsed"], json!(["KHR_texture_transform"]));
    let (errors, warnings, messages) = validate(&out);
    assert_eq!(
        (errors, warnings),
        (0, 0),
        "the validator's findings:\n{messages}"
    );

    run_ok(&["import", &s(&out), "--db", &s(&db)]);
    let before = render(&db, "Source", &dir.join("source"), 320, 240);
    let after = render(&db, "Back", &dir.join("back"), 320, 240);
    let (stats, _) = support::image_compare::flip_stats(&before, &after);
    assert!(
        stats.within(&THRESHOLDS),
        "the re-imported export looks different: {}",
        support::image_compare::describe(&stats, &THRESHOLDS)
    );
    verify_clean(&db);

    // A tabula that does not exist, and one that draws nothing, are clear errors.
    let e = run_err(&[
        "export",
        "Source/Nothing",
        &s(&dir.join("x.glb")),
        "--db",
        &s(&db),
    ]);
    assert!(e.contains("no tabula `Source/Nothing`"), "{e}");
}
