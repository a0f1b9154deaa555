//! Surface maps of imported materials: a normal map turns the shading normal in the frame of the
//! MikkTSpace tangents Specus generates, an occlusion map darkens the ambient term, an emissive map
//! multiplies the emissive colour — each
//! checked against the Phong value it must give.

use super::*;

/// The View tabula's ambient sky, red channel (`tabularium::import::scene::view_source`).
const SKY: f64 = 0.30;
/// The model's sun (lx; white).
const SUN: f64 = 0.8;
/// The grey base colour.
const BASE: f32 = 0.5;

/// A 4x4 PNG of one linear RGB texel (the data of a normal or occlusion map).
fn flat_map(rgb: [f64; 3]) -> Vec<u8> {
    let px = rgb.map(|c| (c.clamp(0.0, 1.0) * 255.0).round() as u8);
    let img = image::RgbaImage::from_pixel(4, 4, image::Rgba([px[0], px[1], px[2], 255]));
    encode(&img, image::ImageFormat::Png)
}

/// The emissive map's red texel (sRGB).
const EMISSIVE_TEXEL: u8 = 188;

/// A 4x4 sRGB emissive map of [`EMISSIVE_TEXEL`] red.
fn emissive_map() -> Vec<u8> {
    let img = image::RgbaImage::from_pixel(4, 4, image::Rgba([EMISSIVE_TEXEL, 0, 0, 255]));
    encode(&img, image::ImageFormat::Png)
}

/// A 2 m grey quad facing glTF +Z, its U along +X (so its tangent is +X), lit by a sun whose light
/// comes from 45° towards +X; `material` extends the grey material (maps).
fn quad_model(extra: serde_json::Value, maps: &[(&str, Vec<u8>)]) -> Vec<u8> {
    let mut m = Model::default();
    let mut mat = json!({ "pbrMetallicRoughness": {
        "baseColorFactor": [BASE, BASE, BASE, 1.0], "metallicFactor": 0.0, "roughnessFactor": 1.0 } });
    if let Some(e) = extra.get("emissiveFactor") {
        mat["emissiveFactor"] = e.clone();
    }
    for (slot, png) in maps {
        let t = m.texture(png, "image/png");
        mat[*slot] = json!({ "index": t });
        if let Some(o) = extra.get(*slot) {
            for (k, v) in o.as_object().expect("object") {
                mat[*slot][k] = v.clone();
            }
        }
    }
    let grey = m.material(mat);
    let quad = m.mesh(
        &[
            [-1.0, -1.0, 0.0],
            [1.0, -1.0, 0.0],
            [1.0, 1.0, 0.0],
            [-1.0, 1.0, 0.0],
        ],
        &[[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]],
        &[0, 1, 2, 0, 2, 3],
        Some(grey),
    );
    let sun = m.light(json!({ "type": "directional", "intensity": SUN }));
    let toward = glam::Vec3::new(-1.0, 0.0, -1.0).normalize();
    let rotation = glam::Quat::from_rotation_arc(glam::Vec3::NEG_Z, toward).to_array();
    let q = m.node(json!({ "name": "Quad", "mesh": quad }));
    let s = m.node(json!({ "name": "Sun", "rotation": rotation,
        "extensions": { "KHR_lights_punctual": { "light": sun } } }));
    m.glb(&[q, s])
}

/// The median linear red of the drawn (not background) pixels.
fn median_red(img: &image::RgbaImage) -> f64 {
    let mut v: Vec<f64> = img
        .pixels()
        .filter(|p| (0..3).any(|k| p[k].abs_diff(CLEAR[k]) > 6))
        .map(|p| linear(p[0]))
        .collect();
    assert!(v.len() > 2000, "the quad covers only {} pixels", v.len());
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[test]
fn normal_occlusion_and_emissive_maps_shade_as_phong_says() {
    let dir = scratch("import-maps");
    let db = dir.join("store.redb");
    let tilt = 30f64.to_radians();
    // Tangent-space normals tilted 30° towards +T (= +X) and towards -T.
    let towards = |s: f64| flat_map([0.5 + 0.5 * s * tilt.sin(), 0.5, 0.5 + 0.5 * tilt.cos()]);
    let models = [
        ("Plain", quad_model(json!({}), &[])),
        (
            "TowardsSun",
            quad_model(json!({}), &[("normalTexture", towards(1.0))]),
        ),
        (
            "AwayFromSun",
            quad_model(json!({}), &[("normalTexture", towards(-1.0))]),
        ),
        (
            "Glowing",
            quad_model(
                json!({ "emissiveFactor": [0.2, 0.0, 0.0] }),
                &[("emissiveTexture", emissive_map())],
            ),
        ),
        (
            "Occluded",
            quad_model(
                json!({ "occlusionTexture": { "strength": 1.0 } }),
                &[("occlusionTexture", flat_map([0.25, 0.25, 0.25]))],
            ),
        ),
    ];
    let mut red = BTreeMap::new();
    for (name, bytes) in models {
        let path = dir.join(format!("{name}.glb"));
        std::fs::write(&path, bytes).expect("write");
        run_ok(&["import", &s(&path), "--db", &s(&db)]);
        red.insert(
            name,
            median_red(&render(&db, name, &dir.join(name), 320, 240)),
        );
    }
    // The light comes from 45° off the quad's normal: the tilted normals see it at 15° and 75°.
    let base = f64::from(BASE);
    let lit = |ndl: f64| base * (SKY + SUN * ndl);
    let want = [
        ("Plain", lit(45f64.to_radians().cos())),
        ("TowardsSun", lit(15f64.to_radians().cos())),
        ("AwayFromSun", lit(75f64.to_radians().cos())),
        // The emissive factor times the emissive map's (sRGB) texel.
        (
            "Glowing",
            lit(45f64.to_radians().cos()) + 0.2 * linear(EMISSIVE_TEXEL),
        ),
        // Occlusion 0.25 at strength 1: a quarter of the ambient term.
        (
            "Occluded",
            base * (0.25 * SKY + SUN * 45f64.to_radians().cos()),
        ),
    ];
    eprintln!("measured {red:?}, expected {want:?}");
    for (name, w) in want {
        let got = red[name];
        // The 8-bit frame's quantisation and the normal map's own (8-bit texels) allow about 1%.
        assert!(
            (got - w).abs() < 0.012,
            "{name}: linear red {got:.4}, expected {w:.4} ({red:?})"
        );
    }
    verify_clean(&db);
}
