//! Surface maps of imported materials: a normal map turns the shading normal in the frame of the
//! model's own tangents, or of the MikkTSpace tangents Specus generates when it has none, an occlusion map darkens the ambient term, an emissive map
//! multiplies the emissive colour, a metallic-roughness map gives each fragment the specular
//! colour and shininess its factors alone would — each checked against the Phong value it must give.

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
    // `"pbr"`: factors of pbrMetallicRoughness to override.
    if let Some(o) = extra.get("pbr").and_then(|o| o.as_object()) {
        for (k, v) in o {
            mat["pbrMetallicRoughness"][k] = v.clone();
        }
    }
    for (slot, png) in maps {
        let t = m.texture(png, "image/png");
        // The metallic-roughness map sits in pbrMetallicRoughness, the others in the material.
        let at = if *slot == "metallicRoughnessTexture" {
            &mut mat["pbrMetallicRoughness"][*slot]
        } else {
            &mut mat[*slot]
        };
        *at = json!({ "index": t });
        if let Some(o) = extra.get(*slot) {
            for (k, v) in o.as_object().expect("object") {
                at[k] = v.clone();
            }
        }
    }
    let grey = m.material(mat);
    let quad_at = m.meshes.len();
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
    // `"uv1"`: a second UV set, U mirrored (its tangent is -X).
    if extra.get("uv1").is_some() {
        let mirrored = [1.0, 1.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0];
        m.attribute(quad_at, "TEXCOORD_1", "VEC2", &mirrored, 4);
    }
    // `"tangent"`: the model's own tangent for every vertex (with +Z normals).
    if let Some(t) = extra.get("tangent").and_then(|t| t.as_array()) {
        let t: Vec<f32> = t.iter().map(|x| x.as_f64().unwrap_or(0.0) as f32).collect();
        m.attribute(quad_at, "NORMAL", "VEC3", &[0.0, 0.0, 1.0].repeat(4), 4);
        m.attribute(quad_at, "TANGENT", "VEC4", &t.repeat(4), 4);
    }
    let sun = m.light(json!({ "type": "directional", "intensity": SUN }));
    // `"head_on"`: the sun shines along the quad's normal, from a camera on that normal.
    let toward = if extra.get("head_on").is_some() {
        glam::Vec3::NEG_Z
    } else {
        glam::Vec3::new(-1.0, 0.0, -1.0).normalize()
    };
    let rotation = glam::Quat::from_rotation_arc(glam::Vec3::NEG_Z, toward).to_array();
    let q = m.node(json!({ "name": "Quad", "mesh": quad }));
    let s = m.node(json!({ "name": "Sun", "rotation": rotation,
        "extensions": { "KHR_lights_punctual": { "light": sun } } }));
    let transformed = maps.iter().any(|(slot, _)| {
        extra
            .get(*slot)
            .is_some_and(|o| o.get("extensions").is_some())
    });
    let uses_transform = |mut j: serde_json::Value| {
        if transformed {
            let mut used = j["extensionsUsed"].as_array().cloned().unwrap_or_default();
            used.push(json!("KHR_texture_transform"));
            j["extensionsUsed"] = json!(used);
        }
        j
    };
    if extra.get("head_on").is_none() {
        return glb(&uses_transform(m.json(&[q, s])), &m.bin);
    }
    // And a camera 4 m in front of the quad looking at its centre (view `Camera0`).
    let c = m.node(json!({ "name": "Eye", "camera": 0, "translation": [0.0, 0.0, 4.0] }));
    let mut j = uses_transform(m.json(&[q, s, c]));
    j["cameras"] = json!([{ "type": "perspective",
        "perspective": { "yfov": 0.8, "znear": 0.1, "zfar": 100.0 } }]);
    glb(&j, &m.bin)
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
        // The same map as TowardsSun, but the model's own tangents point along -X: its normals
        // tilt away from the sun.
        (
            "OwnTangents",
            quad_model(
                json!({ "tangent": [-1.0, 0.0, 0.0, 1.0] }),
                &[("normalTexture", towards(1.0))],
            ),
        ),
        // The AwayFromSun map turned half a turn by its texture transform: the tangent frame turns
        // with it (T' = -T), so it tilts towards the sun.
        (
            "TurnedHalf",
            quad_model(
                json!({ "normalTexture": { "extensions": { "KHR_texture_transform": {
                    "rotation": std::f64::consts::PI } } } }),
                &[("normalTexture", towards(-1.0))],
            ),
        ),
        // A quarter turn: T' = ±B, the normal tilts across the sun's plane.
        (
            "TurnedQuarter",
            quad_model(
                json!({ "normalTexture": { "extensions": { "KHR_texture_transform": {
                    "rotation": std::f64::consts::FRAC_PI_2, "offset": [0.3, 0.1] } } } }),
                &[("normalTexture", towards(-1.0))],
            ),
        ),
        // The TowardsSun map on a second UV set whose U runs along -X: the MikkTSpace tangents of
        // that set point along -X, and the normals tilt away from the sun.
        (
            "SecondSet",
            quad_model(
                json!({ "uv1": true, "normalTexture": { "texCoord": 1 } }),
                &[("normalTexture", towards(1.0))],
            ),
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
        ("OwnTangents", lit(75f64.to_radians().cos())),
        ("TurnedHalf", lit(15f64.to_radians().cos())),
        (
            "TurnedQuarter",
            lit(30f64.to_radians().cos() * 45f64.to_radians().cos()),
        ),
        ("SecondSet", lit(75f64.to_radians().cos())),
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

/// A 4x4 metallic-roughness map: roughness `r` in green, metalness `m` in blue (linear bytes).
fn metal_rough_map(r: u8, m: u8) -> Vec<u8> {
    let img = image::RgbaImage::from_pixel(4, 4, image::Rgba([0, r, m, 255]));
    encode(&img, image::ImageFormat::Png)
}

#[test]
fn a_metallic_roughness_map_shades_as_its_factors_would() {
    let dir = scratch("import-metal-rough");
    let db = dir.join("store.redb");
    let head_on = |pbr: serde_json::Value| json!({ "head_on": true, "pbr": pbr });
    // 0.4 and 1.0 are exact in bytes (102 / 255, 255 / 255).
    let models = [
        // Factors only: metal at roughness 0.4 (a highlight), and fully rough (none).
        (
            "Glossy",
            quad_model(
                head_on(json!({ "metallicFactor": 1.0, "roughnessFactor": 0.4 })),
                &[],
            ),
        ),
        (
            "Matte",
            quad_model(
                head_on(json!({ "metallicFactor": 1.0, "roughnessFactor": 1.0 })),
                &[],
            ),
        ),
        // Factors 1 and the same values in the map.
        (
            "GlossyMap",
            quad_model(
                head_on(json!({ "metallicFactor": 1.0, "roughnessFactor": 1.0 })),
                &[("metallicRoughnessTexture", metal_rough_map(102, 255))],
            ),
        ),
        (
            "MatteMap",
            quad_model(
                head_on(json!({ "metallicFactor": 1.0, "roughnessFactor": 1.0 })),
                &[("metallicRoughnessTexture", metal_rough_map(255, 255))],
            ),
        ),
        // The factors scale the map: roughness 0.4 x 1.0 from a white map.
        (
            "ScaledMap",
            quad_model(
                head_on(json!({ "metallicFactor": 1.0, "roughnessFactor": 0.4 })),
                &[("metallicRoughnessTexture", metal_rough_map(255, 255))],
            ),
        ),
    ];
    let mut frames = BTreeMap::new();
    for (name, bytes) in models {
        let path = dir.join(format!("{name}.glb"));
        std::fs::write(&path, bytes).expect("write");
        let out = run_ok(&["import", &s(&path), "--db", &s(&db)]);
        assert!(
            !out.contains("metallicRoughnessTexture"),
            "{name}: the map is not dropped: {out}"
        );
        let view = format!("{name}/Camera0");
        frames.insert(
            name,
            play_last(&db, &view, &dir.join(name), (320, 240), 1, 2.0),
        );
    }
    // Per pixel: (mean, max) of |a - b| in 8-bit steps over the red channel.
    let diff = |a: &str, b: &str| {
        let (fa, fb) = (&frames[a], &frames[b]);
        let d: Vec<u32> = fa
            .pixels()
            .zip(fb.pixels())
            .map(|(p, q)| u32::from(p[0].abs_diff(q[0])))
            .collect();
        (
            f64::from(d.iter().sum::<u32>()) / d.len() as f64,
            d.iter().copied().max().unwrap_or(0),
        )
    };
    for (a, b) in [
        ("Glossy", "GlossyMap"),
        ("Matte", "MatteMap"),
        ("Glossy", "ScaledMap"),
    ] {
        let (mean, max) = diff(a, b);
        assert!(
            mean < 0.05 && max <= 2,
            "{b} differs from {a}: mean {mean:.3}, max {max} steps"
        );
    }
    // The highlight is there (and so the comparison above can fail): at the quad's centre the
    // glossy metal adds its specular colour (1 - 0.4)^2 (0.04 + 0.46) = 0.18 times the sun.
    let (_, max) = diff("Glossy", "Matte");
    assert!(
        max > 20,
        "no highlight: {max} steps between glossy and matte"
    );
    let centre = |name: &str| linear(frames[name].get_pixel(160, 120)[0]);
    let base = f64::from(BASE);
    let matte = base * (SKY + SUN);
    let glossy = matte + 0.18 * SUN;
    for (name, want) in [("MatteMap", matte), ("GlossyMap", glossy)] {
        let got = centre(name);
        assert!(
            (got - want).abs() < 0.015,
            "{name}: centre linear red {got:.4}, expected {want:.4}"
        );
    }
    verify_clean(&db);
}
