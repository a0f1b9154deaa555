//! What an imported model plays besides its geometry: a glTF node animation becomes the node's
//! cellula motion, sampled by the Nucleus each tick at simulation time, so `play` shows the node
//! where the file's keys put it; the model's perspective cameras become views of their own.

use super::*;

/// The last of `frames` frames of `legion/View` at `fps`, 320x240.
fn last_frame(db: &Path, legion: &str, out: &Path, frames: u32, fps: f64) -> image::RgbaImage {
    play_last(db, &format!("{legion}/View"), out, (320, 240), frames, fps)
}

/// An 8 m ground and a red 1 m box at glTF x = `rest_x`; with `keys`, the box moves along x
/// through them (linear) and turns a quarter turn about y at t = 1 s (step).
fn boxed(rest_x: f32, keys: Option<(&[f32], &[f32])>) -> Vec<u8> {
    let mut m = Model::default();
    let ground = ground(&mut m, None);
    let red = m.material(json!({ "pbrMetallicRoughness": {
        "baseColorFactor": [0.8, 0.1, 0.1, 1.0], "metallicFactor": 0.0 } }));
    let cube = m.cuboid([-0.5, 1.0, -0.5], [0.5, 2.0, 0.5], Some(red));
    let g = m.node(json!({ "name": "Ground", "mesh": ground }));
    let b = m.node(json!({ "name": "Box", "mesh": cube, "translation": [rest_x, 0.0, 0.0] }));
    if let Some((times, xs)) = keys {
        let values: Vec<f32> = xs.iter().flat_map(|&x| [x, 0.0, 0.0]).collect();
        m.channel(0, b, "translation", "LINEAR", times, &values);
    }
    m.glb(&[g, b])
}

#[test]
fn a_node_animation_moves_its_cellula_in_play() {
    let dir = scratch("import-animation");
    let db = dir.join("store.redb");
    let write = |name: &str, bytes: Vec<u8>| {
        let path = dir.join(format!("{name}.glb"));
        std::fs::write(&path, bytes).expect("write");
        run_ok(&["import", &s(&path), "--db", &s(&db)])
    };
    // The box slides from x = -2 (t = 0) to x = +2 (t = 2 s): at t = 1 s it is at x = 0. The ground
    // fixes the bounds, so every model here gets the same camera.
    let out = write("Sliding", boxed(-2.0, Some((&[0.0, 2.0], &[-2.0, 2.0]))));
    assert!(!out.contains("not imported"), "{out}");
    write("AtZero", boxed(0.0, None));
    write("AtStart", boxed(-2.0, None));
    // Frame 2 at 2 frames/s is t = 1 s.
    let sliding = last_frame(&db, "Sliding", &dir.join("sliding"), 3, 2.0);
    let at_zero = last_frame(&db, "AtZero", &dir.join("zero"), 3, 2.0);
    let at_start = last_frame(&db, "AtStart", &dir.join("start"), 3, 2.0);
    let (stats, _) = support::image_compare::flip_stats(&at_zero, &sliding);
    assert!(
        stats.within(&THRESHOLDS),
        "the sliding box at t = 1 s is not where the box at rest at x = 0 is: {}",
        support::image_compare::describe(&stats, &THRESHOLDS)
    );
    // It did move: the box at its rest place looks different.
    let differing = sliding
        .pixels()
        .zip(at_start.pixels())
        .filter(|(a, b)| (0..3).any(|k| a[k].abs_diff(b[k]) > 40))
        .count();
    assert!(differing > 300, "only {differing} pixels moved");
    verify_clean(&db);
}

#[test]
fn the_models_cameras_become_views_one_can_play() {
    let dir = scratch("import-camera");
    let db = dir.join("store.redb");
    let mut m = Model::default();
    let red = m.material(json!({ "pbrMetallicRoughness": {
        "baseColorFactor": [0.8, 0.1, 0.1, 1.0], "metallicFactor": 0.0 } }));
    let cube = m.cuboid([-0.5, -0.5, -0.5], [0.5, 0.5, 0.5], Some(red));
    let b = m.node(json!({ "name": "Box", "mesh": cube, "translation": [3.0, 0.0, 0.0] }));
    // Two cameras 6 m from the box: one on +Z looking at it (down its -Z), one on the box's -X side
    // looking along +X, at the box; a third, orthographic, is noted.
    let c0 = m.node(json!({ "name": "Front", "camera": 0, "translation": [3.0, 0.0, 6.0] }));
    let side = glam::Quat::from_rotation_y(-std::f32::consts::FRAC_PI_2).to_array();
    let c1 = m.node(
        json!({ "name": "Side", "camera": 1, "translation": [-3.0, 0.0, 0.0],
        "rotation": side }),
    );
    let c2 = m.node(json!({ "name": "Flat", "camera": 2 }));
    let mut j = m.json(&[b, c0, c1, c2]);
    let persp = json!({ "type": "perspective",
        "perspective": { "yfov": 0.5, "znear": 0.1, "zfar": 100.0 } });
    j["cameras"] = json!([persp, persp, { "type": "orthographic",
        "orthographic": { "xmag": 1.0, "ymag": 1.0, "znear": 0.1, "zfar": 10.0 } }]);
    let path = dir.join("Cams.glb");
    std::fs::write(&path, glb(&j, &m.bin)).expect("write");
    let out = run_ok(&["import", &s(&path), "--db", &s(&db)]);
    assert!(
        out.contains("--tabula Cams/Camera0") && out.contains("--tabula Cams/Camera1"),
        "{out}"
    );
    assert!(out.contains("cameras[2]: an orthographic camera"), "{out}");
    for view in ["Camera0", "Camera1"] {
        let img = play_last(
            &db,
            &format!("Cams/{view}"),
            &dir.join(view),
            (160, 120),
            1,
            2.0,
        );
        // The box fills the middle of the frame: the centre is red, the corners are not.
        let red = |x: u32, y: u32| {
            let p = img.get_pixel(x, y);
            p[0] > 2 * p[1].max(p[2]) && p[0] > 60
        };
        assert!(
            red(80, 60),
            "{view}: the centre is {:?}",
            img.get_pixel(80, 60)
        );
        assert!(!red(2, 2) && !red(157, 117), "{view}: a corner is red");
        let reds = img
            .enumerate_pixels()
            .filter(|(x, y, _)| red(*x, *y))
            .count();
        // A 1 m box 6 m away in a 0.5 rad field of view: about 1/3 of the height, a tenth of the frame.
        assert!((600..4000).contains(&reds), "{view}: {reds} red pixels");
    }
}

#[test]
fn an_animated_model_replays_to_the_same_messages_and_frames() {
    let dir = scratch("import-animation-replay");
    let db = dir.join("store.redb");
    let path = dir.join("Sliding.glb");
    std::fs::write(&path, boxed(-2.0, Some((&[0.0, 2.0], &[-2.0, 2.0])))).expect("write");
    run_ok(&["import", &s(&path), "--db", &s(&db)]);
    let log = dir.join("sliding.ermes");
    let played = dir.join("played");
    run_ok(&[
        "play",
        "--db",
        &s(&db),
        "--tabula",
        "Sliding/View",
        "--frames",
        "4",
        "--fps",
        "2",
        "--record",
        &s(&log),
        "--out",
        &s(&played),
        "--width",
        "160",
        "--height",
        "120",
    ]);
    let out = run_ok(&["replay", &s(&log), "--check"]);
    assert!(out.contains("replay matches: 4 frames"), "{out}");
    let replayed = dir.join("replayed");
    run_ok(&["replay", &s(&log), "--out", &s(&replayed)]);
    for f in 0..4 {
        let name = format!("frame-{f:04}.png");
        let a = image::open(played.join(&name)).expect("played").to_rgba8();
        let b = image::open(replayed.join(&name))
            .expect("replayed")
            .to_rgba8();
        assert!(
            a == b,
            "{name}: the replayed frame differs from the played one"
        );
    }
    // The same log against a store whose animation moved elsewhere diverges.
    std::fs::write(&path, boxed(-2.0, Some((&[0.0, 2.0], &[-2.0, 3.0])))).expect("write");
    run_ok(&["import", &s(&path), "--db", &s(&db)]);
    let e = run_err(&["replay", &s(&log), "--check"]);
    assert!(e.contains("diverge") || e.contains("differ"), "{e}");
}
