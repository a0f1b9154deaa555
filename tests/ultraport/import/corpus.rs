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
