//! The lights of imported models: `KHR_lights_punctual` lights light the model and its sun casts
//! the model's shadows; `import --sh` lights the view by spherical harmonics instead of the
//! ambient light.

use super::*;

/// The glTF rotation `[x, y, z, w]` that turns a node's -Z (where its light points) along `to`.
fn pointing(to: [f32; 3]) -> [f32; 4] {
    glam::Quat::from_rotation_arc(glam::Vec3::NEG_Z, glam::Vec3::from(to).normalize()).to_array()
}

/// The View tabula's ambient sky (`tabularium::import::scene::view_source`).
const SKY: [f64; 3] = [0.30, 0.30, 0.33];

/// The sun's direction (glTF, Y-up) and its illuminance (lx, white) in [`sunlit`].
const SUN: [f32; 3] = [0.6, -1.0, 0.3];
const SUN_LUX: f64 = 0.8;

/// An 8 m white ground (glTF y = 0, default material) and a red 1 m box floating 1 m above it at
/// glTF (x, z) = `box_at`; a sun, a point light under the ground and a spot above everything
/// shining up (neither of those reaches the ground's top: only the sun and the sky light it).
fn sunlit(box_at: [f32; 2]) -> Model {
    let mut m = Model::default();
    let ground = ground(&mut m, None);
    let red = m.material(json!({ "pbrMetallicRoughness": {
        "baseColorFactor": [0.8, 0.1, 0.1, 1.0], "metallicFactor": 0.0 } }));
    let [x, z] = box_at;
    let cube = m.cuboid([x - 0.5, 1.0, z - 0.5], [x + 0.5, 2.0, z + 0.5], Some(red));
    let sun = m.light(json!({ "name": "Sun", "type": "directional", "intensity": SUN_LUX }));
    let bulb = m.light(json!({ "name": "Bulb", "type": "point", "intensity": 20.0,
        "color": [1.0, 0.9, 0.7], "range": 30.0 }));
    let spot = m.light(json!({ "name": "Beam", "type": "spot", "intensity": 50.0,
        "spot": { "innerConeAngle": 0.2, "outerConeAngle": 0.4 } }));
    let light = |l: usize| json!({ "KHR_lights_punctual": { "light": l } });
    let nodes = [
        json!({ "name": "Ground", "mesh": ground }),
        json!({ "name": "Box", "mesh": cube }),
        json!({ "name": "SunNode", "rotation": pointing(SUN), "extensions": light(sun) }),
        json!({ "name": "BulbNode", "translation": [0.0, -3.0, 0.0], "extensions": light(bulb) }),
        json!({ "name": "BeamNode", "translation": [0.0, 6.0, 0.0],
            "rotation": pointing([0.0, 1.0, 0.0]), "extensions": light(spot) }),
    ];
    for n in nodes {
        m.node(n);
    }
    m
}

fn is_grey(p: &image::Rgba<u8>) -> bool {
    let (lo, hi) = (p[0].min(p[1]).min(p[2]), p[0].max(p[1]).max(p[2]));
    hi - lo < 24 && p.0[..3] != CLEAR
}

#[test]
fn lights_import_and_the_sun_casts_the_models_shadow() {
    let dir = scratch("import-lights");
    let db = dir.join("store.redb");
    // The same scene twice, the box elsewhere (same height, inside the ground: the same bounds, so
    // the same camera): where one frame has the box's shadow, the other has lit ground.
    let near = dir.join("Lit.glb");
    let mut model = sunlit([0.0, 0.0]);
    let mut j = model.json(&[0, 1, 2, 3, 4]);
    j["extensionsRequired"] = json!(["KHR_lights_punctual"]);
    std::fs::write(&near, glb(&j, &model.bin)).expect("write");
    model = sunlit([-2.5, -2.5]);
    let away = dir.join("LitAway.glb");
    std::fs::write(&away, model.glb(&[0, 1, 2, 3, 4])).expect("write");

    // A model that requires the extension is accepted; the lights show in the listing.
    let out = run_ok(&["import", &s(&near), "--db", &s(&db)]);
    assert!(
        out.contains(
            "note: KHR_lights_punctual: 3 light(s) created by Lit/Scene (1 directional, 1 point, 1 spot)"
        ),
        "{out}"
    );
    run_ok(&["import", &s(&away), "--db", &s(&db)]);
    let show = run_ok(&["tabularium", "show", "--db", &s(&db), "Lit/Scene"]);
    assert!(
        show.contains("lights: int = 3") && show.contains("sun_direction: vec3 = "),
        "{show}"
    );
    // The generated code: the scene tabula creates the lights and the sun's shadower; the view
    // keeps its sky and drops its own sun.
    let import = tabularium::import::import_file(&near, &Default::default()).expect("import");
    let code = |name: &str| {
        import
            .records
            .iter()
            .find(|r| r.name == name)
            .and_then(|r| r.procedural.as_ref())
            .map(|p| p.source.clone())
            .unwrap_or_else(|| panic!("no {name}"))
    };
    let scene = code("Scene");
    for call in [
        "sun = ALI_SgCreateNode(UM_SG_LIGHT);",
        "ALI_SgLightDirectional(sun, ",
        "ALI_SgShadower(shadower, sun, 2048, UM_SG_SHADOW_PCF, 1);",
        "ALI_SgShadowerBias(shadower, 0.0, 1.0, 0.0);",
        "ALI_SgAttach(shadower, UM_SG_CELLULA);",
        "ALI_SgLightPoint(light, ",
        "ALI_SgLightSpot(light, ",
    ] {
        assert!(scene.contains(call), "`{call}` not in:\n{scene}");
    }
    let view = code("View");
    assert!(
        view.contains("ALI_SgLightAmbient(sky, 0.30, 0.30, 0.33)")
            && !view.contains("ALI_SgLightDirectional"),
        "{view}"
    );

    let (w, h) = (320, 240);
    let shadowed = render(&db, "Lit", &dir.join("near"), w, h);
    let lit = render(&db, "LitAway", &dir.join("away"), w, h);
    // Ground pixels (grey in both frames) much darker with the box near: its shadow.
    let mut ratios: Vec<f64> = shadowed
        .pixels()
        .zip(lit.pixels())
        .filter(|(a, b)| is_grey(a) && is_grey(b))
        .map(|(a, b)| linear(a[0]) / linear(b[0]).max(1e-6))
        .filter(|r| *r < 0.6)
        .collect();
    ratios.sort_by(f64::total_cmp);
    let ndl = f64::from(-SUN[1]) / glam::Vec3::from(SUN).length() as f64;
    let expected = SKY[0] / (SKY[0] + SUN_LUX * ndl);
    eprintln!(
        "{} shadow pixel(s), expected ratio {expected:.3}, quartiles {:?}",
        ratios.len(),
        [ratios.len() / 4, ratios.len() / 2, 3 * ratios.len() / 4].map(|i| ratios.get(i))
    );
    assert!(
        ratios.len() > 150,
        "the box's shadow covers only {} ground pixel(s)",
        ratios.len()
    );
    let median = ratios[ratios.len() / 2];
    assert!(
        (median - expected).abs() < 0.03,
        "shadowed ground is {median:.3} of lit ground, expected the ambient-only {expected:.3}"
    );
    // Lit ground is the sky and the sun: (0.30 + 0.8 N.L) in red, as linear light.
    let lit_ground: Vec<f64> = lit
        .pixels()
        .zip(shadowed.pixels())
        .filter(|(a, b)| is_grey(a) && is_grey(b) && a[0].abs_diff(b[0]) < 2)
        .map(|(a, _)| linear(a[0]))
        .collect();
    let mean = lit_ground.iter().sum::<f64>() / lit_ground.len().max(1) as f64;
    assert!(
        (mean - (SKY[0] + SUN_LUX * ndl)).abs() < 0.05,
        "lit ground {mean:.3}"
    );
    verify_clean(&db);
}

#[test]
fn point_and_spot_lights_light_the_whole_model() {
    let dir = scratch("import-point-spot");
    let db = dir.join("store.redb");
    // A grey ground and one light in a node of its own (a sibling of the ground's node): the light
    // must reach the ground, so it lights the whole model, not just its node.
    let make = |name: &str, light: Option<(serde_json::Value, serde_json::Value)>| {
        let mut m = Model::default();
        let grey = m.material(json!({ "pbrMetallicRoughness": {
            "baseColorFactor": [0.3, 0.3, 0.3, 1.0], "metallicFactor": 0.0 } }));
        let ground = ground(&mut m, Some(grey));
        let mut roots = vec![m.node(json!({ "mesh": ground }))];
        if let Some((l, mut node)) = light {
            let i = m.light(l);
            node["extensions"] = json!({ "KHR_lights_punctual": { "light": i } });
            roots.push(m.node(node));
        }
        let file = dir.join(format!("{name}.glb"));
        std::fs::write(&file, m.glb(&roots)).expect("write");
        run_ok(&["import", &s(&file), "--db", &s(&db)]);
        render(&db, name, &dir.join(name), 240, 180)
    };
    let dark = make("Dark", None);
    let point = make(
        "Bulb",
        Some((
            json!({ "type": "point", "intensity": 2.0 }),
            json!({ "translation": [0.0, 1.0, 0.0] }),
        )),
    );
    let spot = make(
        "Beam",
        Some((
            json!({ "type": "spot", "intensity": 8.0,
                "spot": { "innerConeAngle": 0.25, "outerConeAngle": 0.35 } }),
            json!({ "translation": [0.0, 2.0, 0.0], "rotation": pointing([0.0, -1.0, 0.0]) }),
        )),
    );
    let brighter = |img: &image::RgbaImage| {
        img.pixels()
            .zip(dark.pixels())
            .filter(|(a, b)| a[0] > b[0].saturating_add(8))
            .count()
    };
    let (p, s) = (brighter(&point), brighter(&spot));
    eprintln!("the point light brightens {p} pixel(s), the spot {s}");
    assert!(s > 50, "the spot lights the ground: {s} pixel(s)");
    assert!(
        p > 3 * s,
        "the spot's cone is narrower than the point light's reach: {p} vs {s}"
    );
    verify_clean(&db);
}

/// Every Rust and shell source of the tests, the benchmarks and the CI scripts names paths inside
/// the repository only: no `../shared` (the sibling folder of the development machines) and no
/// absolute path into `/work`, so that a fresh clone tests alone.

#[test]
fn an_import_with_sh_lights_its_view_by_spherical_harmonics() {
    let dir = scratch("import-sh");
    let (plain, lit) = (dir.join("plain.redb"), dir.join("sh.redb"));
    let coarse = dir.join("sh-as-given.redb");
    let model = root().join("tests/assets/gltf/CornellBox/CornellBox.glb");
    run_ok(&["import", &s(&model), "--db", &s(&plain)]);
    for (db, divisions) in [(&lit, "64"), (&coarse, "0")] {
        run_ok(&[
            "import",
            &s(&model),
            "--db",
            &s(db),
            "--sh",
            "--sh-samples",
            "64",
            "--sh-subdivide",
            divisions,
        ]);
    }
    let play = |db: &Path, name: &str| {
        let out = dir.join(name);
        let run = ultraport(
            &[
                "play",
                "--db",
                &s(db),
                "--tabula",
                "CornellBox/View",
                "--frames",
                "1",
                "--out",
                &s(&out),
                "--width",
                "160",
                "--height",
                "120",
                "--no-sh-store",
            ],
            &[],
        );
        let err = text(&run.stderr);
        assert!(run.status.success(), "{err}");
        let img = image::open(out.join("frame-0000.png"))
            .expect("frame")
            .to_rgba8();
        (err, img)
    };
    let (plain_err, plain_img) = play(&plain, "plain");
    let (sh_err, sh_img) = play(&lit, "sh");
    assert!(!plain_err.contains("SH lighting"), "{plain_err}");
    // Every vertex of the model is lit by the lighter.
    let vertices = |err: &str| -> u64 {
        err.lines()
            .find_map(|l| {
                l.strip_prefix("SH lighting: ")?
                    .split(' ')
                    .next()?
                    .parse()
                    .ok()
            })
            .unwrap_or_else(|| panic!("no SH line: {err}"))
    };
    let (coarse_err, _) = play(&coarse, "sh-as-given");
    let (fine, given) = (vertices(&sh_err), vertices(&coarse_err));
    assert!(given > 0, "{coarse_err}");
    // The box's walls are a few large triangles: subdivided to 1/64 of the diagonal, the lighter
    // has many more vertices to put their shadows on.
    assert!(
        fine > 20 * given,
        "{fine} vertices subdivided, {given} as given"
    );
    assert!(coverage(&sh_img) > 0.2, "the SH-lit model is not drawn");
    assert!(plain_img != sh_img, "--sh changed nothing");
}
