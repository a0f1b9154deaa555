//! The vendored Khronos sample models (`tests/assets/gltf/khronos-samples`, their sources and
//! licences in its README): each passes the Khronos glTF Validator, imports, and plays showing what
//! makes it that sample — its geometry, its texture or vertex colours, its cameras, its other
//! scene, its animation — and what is not played is said in a note.

use super::*;

fn samples() -> PathBuf {
    root().join("tests/assets/gltf/khronos-samples")
}

/// Whether a pixel is saturated colour (not grey, not the background).
fn colourful(p: &image::Rgba<u8>) -> bool {
    let (lo, hi) = (p[0].min(p[1]).min(p[2]), p[0].max(p[1]).max(p[2]));
    hi - lo > 60
}

#[test]
fn every_vendored_khronos_sample_validates_imports_and_plays() {
    let dir = scratch("import-khronos-samples");
    let db = dir.join("store.redb");
    // (model, a note its import must print, what its first frame must show)
    let expect: [(&str, &str); 11] = [
        ("AnimatedTriangle", ""),
        ("BoxTextured", ""),
        ("BoxVertexColors", ""),
        ("Cameras", "cameras[1]: an orthographic camera"),
        ("MultipleScenes", "the model has 2 scenes"),
        ("SimpleMeshes", ""),
        ("SimpleMorph", "morph target weights are not played"),
        ("SimpleSparseAccessor", ""),
        ("SimpleTexture", ""),
        ("Triangle", ""),
        ("TriangleWithoutIndices", ""),
    ];
    let mut frames = BTreeMap::new();
    for (name, note) in expect {
        let file = samples().join(format!("{name}.gltf"));
        let (errors, _, messages) = super::export::validate(&file);
        assert_eq!(errors, 0, "{name}: the validator's findings:\n{messages}");
        let out = run_ok(&["import", &s(&file), "--db", &s(&db)]);
        assert!(out.contains(note), "{name}: no `{note}` in:\n{out}");
        let img = render(&db, name, &dir.join(name), 240, 180);
        let drawn = coverage(&img);
        assert!(
            drawn > 0.01,
            "{name}: only {:.2}% of the frame is drawn",
            drawn * 100.0
        );
        frames.insert(name, img);
    }
    // The texture and the vertex colours show.
    for name in ["BoxTextured", "BoxVertexColors", "SimpleTexture"] {
        let n = frames[name].pixels().filter(|p| colourful(p)).count();
        assert!(n > 1000, "{name}: only {n} colourful pixels");
    }
    // The perspective camera is a view of its own.
    let seen = play_last(&db, "Cameras/Camera0", &dir.join("cam"), (240, 180), 1, 2.0);
    assert!(
        coverage(&seen) > 0.05,
        "Camera0 sees {:.2}%",
        coverage(&seen) * 100.0
    );
    // The animated triangle turns: its frames a quarter second apart differ.
    let turning = dir.join("turning");
    let b = play_last(&db, "AnimatedTriangle/View", &turning, (240, 180), 2, 4.0);
    let a = image::open(turning.join("frame-0000.png"))
        .expect("a")
        .to_rgba8();
    let moved = a
        .pixels()
        .zip(b.pixels())
        .filter(|(p, q)| (0..3).any(|k| p[k].abs_diff(q[k]) > 40))
        .count();
    assert!(moved > 200, "AnimatedTriangle: only {moved} pixels changed");
    verify_clean(&db);
}

/// A copy of sample `name` with a perspective camera on +Z looking down −Z at the centre of its
/// root meshes' bounds (accessor bounds moved by the nodes' translations), far enough that they
/// fill about 40 % of the frame's height: the head-on view of the samples' own screenshots. The
/// copy's path.
fn head_on_copy(name: &str, dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(samples().join(format!("{name}.gltf"))).expect("read");
    let mut j: serde_json::Value = serde_json::from_str(&text).expect("json");
    let scene = j["scene"].as_u64().unwrap_or(0) as usize;
    let roots: Vec<u64> = j["scenes"][scene]["nodes"]
        .as_array()
        .expect("scene nodes")
        .iter()
        .filter_map(|n| n.as_u64())
        .collect();
    let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
    for &n in &roots {
        let node = &j["nodes"][n as usize];
        let Some(mesh) = node["mesh"].as_u64() else {
            continue;
        };
        let t: Vec<f64> = (0..3)
            .map(|k| node["translation"][k].as_f64().unwrap_or(0.0))
            .collect();
        for p in j["meshes"][mesh as usize]["primitives"]
            .as_array()
            .expect("primitives")
        {
            let a =
                &j["accessors"][p["attributes"]["POSITION"].as_u64().expect("POSITION") as usize];
            for k in 0..3 {
                lo[k] = lo[k].min(a["min"][k].as_f64().expect("min") + t[k]);
                hi[k] = hi[k].max(a["max"][k].as_f64().expect("max") + t[k]);
            }
        }
    }
    let centre: Vec<f64> = (0..3).map(|k| (lo[k] + hi[k]) / 2.0).collect();
    let extent = (hi[0] - lo[0]).max(hi[1] - lo[1]);
    let yfov = 0.5f64;
    let distance = 2.5 * extent / (2.0 * (yfov / 2.0).tan());
    let cameras = j["cameras"].as_array().map_or(0, Vec::len);
    let mut list = j["cameras"].as_array().cloned().unwrap_or_default();
    list.push(json!({ "type": "perspective",
        "perspective": { "yfov": yfov, "znear": distance / 100.0, "zfar": distance * 10.0 } }));
    j["cameras"] = json!(list);
    let nodes = j["nodes"].as_array_mut().expect("nodes");
    nodes.push(json!({ "name": "HeadOn", "camera": cameras,
        "translation": [centre[0], centre[1], hi[2] + distance] }));
    let eye = nodes.len() - 1;
    j["scenes"][scene]["nodes"]
        .as_array_mut()
        .expect("scene nodes")
        .push(json!(eye));
    let path = dir.join(format!("{name}HeadOn.gltf"));
    std::fs::write(&path, serde_json::to_vec(&j).expect("json")).expect("write");
    path
}

/// The crop of `img` to the bounding box of the pixels `drawn` says are the model's.
fn crop_drawn(
    img: &image::RgbaImage,
    drawn: impl Fn(&image::Rgba<u8>) -> bool,
) -> image::RgbaImage {
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
    for (x, y, p) in img.enumerate_pixels() {
        if drawn(p) {
            (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
        }
    }
    assert!(x0 <= x1 && y0 <= y1, "nothing drawn");
    image::imageops::crop_imm(img, x0, y0, x1 - x0 + 1, y1 - y0 + 1).to_image()
}

/// The median of the brightest channel over the pixels `drawn` says are the model's.
fn median_level(img: &image::RgbaImage, drawn: impl Fn(&image::Rgba<u8>) -> bool) -> f64 {
    let mut v: Vec<u8> = img
        .pixels()
        .filter(|p| drawn(p))
        .map(|p| p[0].max(p[1]).max(p[2]))
        .collect();
    v.sort_unstable();
    v.get(v.len() / 2).map_or(0.0, |&m| f64::from(m))
}

/// FLIP of a render against a screenshot: both cropped to what they draw, the render resized to
/// the screenshot's crop (their framings and frame sizes differ) and its levels mapped so that its
/// background is the screenshot's black and its model's median level the screenshot's (their
/// lights and tone curves differ): what is compared is the shape and the shading across it.
fn flip_against(screenshot: &image::RgbaImage, render: &image::RgbaImage) -> f32 {
    let theirs_drawn = |p: &image::Rgba<u8>| p[0].max(p[1]).max(p[2]) > 12;
    let ours_drawn = |p: &image::Rgba<u8>| (0..3).any(|k| p[k].abs_diff(CLEAR[k]) > 12);
    let theirs = crop_drawn(screenshot, theirs_drawn);
    let mut ours = crop_drawn(render, ours_drawn);
    let (want, have) = (
        median_level(&theirs, theirs_drawn),
        median_level(&ours, ours_drawn),
    );
    for p in ours.pixels_mut() {
        for k in 0..3 {
            let b = f64::from(CLEAR[k]);
            let x = (f64::from(p[k]) - b) / (have - b).max(1.0) * want;
            p[k] = x.round().clamp(0.0, 255.0) as u8;
        }
    }
    let ours = image::imageops::resize(
        &ours,
        theirs.width(),
        theirs.height(),
        image::imageops::FilterType::Triangle,
    );
    support::image_compare::flip_stats(&theirs, &ours).0.mean
}

/// A loose limit: the samples' screenshots come from another renderer (its own lights and material
/// model: SimpleSparseAccessor's is lit across, ours evenly), so a right render measures 0.04–0.19
/// (2026-12-21: Triangle 0.040, SimpleMeshes 0.045, SimpleSparseAccessor 0.187), while one sample's
/// render against another's screenshot measures 0.28–0.45 and SimpleSparseAccessor without its
/// sparse substitution 0.657 (tried); the limit sits between.
const SCREENSHOT_FLIP_MEAN: f32 = 0.23;

#[test]
fn head_on_samples_look_like_their_own_screenshots() {
    let dir = scratch("import-khronos-screenshots");
    let db = dir.join("store.redb");
    let shots = samples().join("screenshots");
    let names = ["Triangle", "SimpleMeshes", "SimpleSparseAccessor"];
    let mut renders = BTreeMap::new();
    let mut report = Vec::new();
    for name in names {
        let file = head_on_copy(name, &dir);
        run_ok(&["import", &s(&file), "--db", &s(&db)]);
        let view = format!("{name}HeadOn/Camera0");
        let img = play_last(&db, &view, &dir.join(name), (480, 480), 1, 2.0);
        let shot = image::open(shots.join(format!("{name}.png")))
            .expect("screenshot")
            .to_rgba8();
        let e = flip_against(&shot, &img);
        report.push(format!("{name} {e:.3}"));
        renders.insert(name, (img, shot, e));
    }
    eprintln!(
        "FLIP against the samples' screenshots: {}",
        report.join(", ")
    );
    for (name, (_, _, e)) in &renders {
        assert!(
            *e <= SCREENSHOT_FLIP_MEAN,
            "{name}: FLIP mean {e:.3} against its screenshot (limit {SCREENSHOT_FLIP_MEAN})"
        );
    }
    // The limit tells the samples apart: each render against another sample's screenshot fails.
    for (a, (img, ..)) in &renders {
        for (b, (_, shot, _)) in &renders {
            if a != b {
                let e = flip_against(shot, img);
                assert!(
                    e > SCREENSHOT_FLIP_MEAN,
                    "{a} passes as {b} ({e:.3}): the limit is too loose"
                );
            }
        }
    }
}
