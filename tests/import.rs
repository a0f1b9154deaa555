//! Whole-system tests of `ultraport import` and `ultraport play --tabula`, through the built binary on
//! real store files: every model in the vendored glTF models imports and renders its reference image;
//! a re-import writes nothing and images are stored once; bad models fail with errors naming the file
//! and the JSON path and leave the store as it was; SIGKILL during an import never leaves half of it;
//! `KHR_lights_punctual` lights light the model and its sun casts the model's shadows.
//!
//! The models are the vendored copies in `tests/assets/gltf` (their sources and licences in its
//! README), or those of `ULTRAPORT_GLTF_ASSETS`; no test reads a file outside the repository (checked
//! below).

mod support;

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use serde_json::json;
use support::gltf::{Model, encode, glb};
use support::image_compare::{Thresholds, check_image};
use support::{root, scratch, text, ultraport};

/// As for channel playback: lavapipe renders the same bytes run to run.
const THRESHOLDS: Thresholds = Thresholds {
    mean: 0.01,
    p99: 0.25,
    window_mean: 0.1,
    strong_pixels: 64,
};

const CLEAR: [u8; 3] = [0x1e, 0x23, 0x2b];

fn assets() -> PathBuf {
    let dir = std::env::var_os("ULTRAPORT_GLTF_ASSETS")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("tests/assets/gltf"));
    assert!(
        dir.join("FlightHelmet/FlightHelmet.gltf").is_file(),
        "the glTF test models are not at {} (set ULTRAPORT_GLTF_ASSETS)",
        dir.display()
    );
    dir
}

fn s(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

fn run_ok(args: &[&str]) -> String {
    let out = ultraport(args, &[]);
    assert!(
        out.status.success(),
        "ultraport {args:?} failed:\n{}\n{}",
        text(&out.stdout),
        text(&out.stderr)
    );
    text(&out.stdout)
}

fn run_err(args: &[&str]) -> String {
    let out = ultraport(args, &[]);
    let err = text(&out.stderr);
    assert!(!out.status.success(), "ultraport {args:?} succeeded");
    assert!(!err.contains("panicked"), "{err}");
    err
}

/// Plays `legion/View` for one frame of `w`x`h`; the frame.
fn render(db: &Path, legion: &str, out: &Path, w: u32, h: u32) -> image::RgbaImage {
    let (ws, hs) = (w.to_string(), h.to_string());
    run_ok(&[
        "play",
        "--db",
        &s(db),
        "--tabula",
        &format!("{legion}/View"),
        "--frames",
        "1",
        "--out",
        &s(out),
        "--width",
        &ws,
        "--height",
        &hs,
    ]);
    let path = out.join("frame-0000.png");
    image::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .to_rgba8()
}

/// The fraction of pixels that are not the background.
fn coverage(img: &image::RgbaImage) -> f64 {
    let drawn = img
        .pixels()
        .filter(|p| (0..3).any(|k| p[k].abs_diff(CLEAR[k]) > 6))
        .count();
    drawn as f64 / f64::from(img.width() * img.height())
}

fn verify_clean(db: &Path) -> String {
    let out = run_ok(&["tabularium", "verify", "--db", &s(db)]);
    assert!(out.contains(": 0 problem(s)"), "{out}");
    out
}

#[test]
fn every_shared_model_imports_and_renders_its_reference() {
    let dir = scratch("import-models");
    let db = dir.join("store.redb");
    let models = [
        ("CornellBox", "CornellBox/CornellBox.glb", 10, "0 image(s)"),
        (
            "FlightHelmet",
            "FlightHelmet/FlightHelmet.gltf",
            19,
            "5 image(s), 1 shared use(s)",
        ),
        (
            "PalmTree",
            "PalmTree/PalmTree.gltf",
            37,
            "1 image(s), 1 shared use(s)",
        ),
        ("terrain", "terrain/terrain.glb", 5, "1 image(s)"),
    ];
    let mut failures = Vec::new();
    for (legion, file, tabulae, images) in models {
        let out = run_ok(&["import", &s(&assets().join(file)), "--db", &s(&db)]);
        eprintln!("{out}");
        assert!(out.contains(&format!("into legion {legion} ")), "{out}");
        assert!(out.contains(&format!(": {tabulae} tabulae (")), "{out}");
        assert!(out.contains(images), "{out}");
        let img = render(&db, legion, &dir.join(legion), 320, 240);
        let c = coverage(&img);
        assert!(
            c > 0.03,
            "{legion}: only {:.1}% of the frame is drawn",
            c * 100.0
        );
        let reference = root().join(format!("tests/reference/import/{legion}.png"));
        match check_image(&img, &reference, THRESHOLDS) {
            Ok(st) => eprintln!("{legion}: FLIP mean {:.5}, p99 {:.5}", st.mean, st.p99),
            Err(e) => failures.push(e),
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    let verify = verify_clean(&db);
    assert!(verify.contains("verified 71 record(s)"), "{verify}");
}

#[test]
fn a_reimport_writes_nothing_and_images_are_stored_once() {
    let dir = scratch("import-reimport");
    let db = dir.join("store.redb");
    let helmet = assets().join("FlightHelmet/FlightHelmet.gltf");
    let out = run_ok(&["import", &s(&helmet), "--db", &s(&db)]);
    assert!(out.contains("19 new version(s), 0 unchanged"), "{out}");
    let before = std::fs::read(&db).expect("store");
    let out = run_ok(&["import", &s(&helmet), "--db", &s(&db)]);
    assert!(
        out.contains("0 new version(s), 19 unchanged, nothing written"),
        "{out}"
    );
    assert!(
        std::fs::read(&db).expect("store") == before,
        "the store file changed"
    );
    let images = |ls: &str| ls.lines().filter(|l| l.contains(" images/img_")).count();
    let ls = run_ok(&["tabularium", "ls", "--db", &s(&db)]);
    assert_eq!(images(&ls), 5, "{ls}");

    // Another model using one of the helmet's images (and the same image twice): no new image.
    let png = std::fs::read(
        assets().join("FlightHelmet/FlightHelmet_Materials_LeatherPartsMat_BaseColor.png"),
    )
    .expect("png");
    let mut m = Model::default();
    let t0 = m.texture(&png, "image/png");
    let t1 = m.texture(&png, "image/png");
    let a = m.material(json!({ "pbrMetallicRoughness": { "baseColorTexture": { "index": t0 } } }));
    let b = m.material(json!({ "pbrMetallicRoughness": { "baseColorTexture": { "index": t1 } } }));
    let q0 = m.quad(0.0, Some(a));
    let q1 = m.quad(1.5, Some(b));
    let n0 = m.node(json!({ "mesh": q0 }));
    let n1 = m.node(json!({ "mesh": q1 }));
    let file = dir.join("Leather.glb");
    std::fs::write(&file, m.glb(&[n0, n1])).expect("write");
    let out = run_ok(&["import", &s(&file), "--db", &s(&db)]);
    assert!(out.contains("1 image(s), 1 shared use(s)"), "{out}");
    let ls = run_ok(&["tabularium", "ls", "--db", &s(&db)]);
    assert_eq!(images(&ls), 5, "the leather image is the helmet's: {ls}");
    let leather = ls
        .lines()
        .filter(|l| l.contains(" images/img_"))
        .all(|l| l.split_whitespace().nth(1) == Some("1"));
    assert!(leather, "no image got a second version: {ls}");
    verify_clean(&db);
}

/// A small valid model, then variants of its JSON that are each wrong in one way.
fn broken_models(dir: &Path) -> Vec<(PathBuf, Vec<&'static str>)> {
    let mut m = Model::default();
    let q = m.quad(0.0, None);
    let n = m.node(json!({ "mesh": q }));
    let good = m.json(&[n]);
    let mut cases = Vec::new();
    let mut case =
        |name: &str, edit: &dyn Fn(&mut serde_json::Value), expect: Vec<&'static str>| {
            let mut j = good.clone();
            edit(&mut j);
            let path = dir.join(format!("{name}.glb"));
            std::fs::write(&path, glb(&j, &m.bin)).expect("write");
            cases.push((path, expect));
        };
    case(
        "accessor-index",
        &|j| j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = json!(42),
        vec![
            "meshes[0].primitives[0].attributes.POSITION",
            "out of range",
        ],
    );
    case(
        "component-type",
        &|j| j["accessors"][0]["componentType"] = json!(5121),
        vec!["(accessors[0])", "expected VEC3 of FLOAT"],
    );
    case(
        "count",
        &|j| j["accessors"][0]["count"] = json!(4000),
        vec!["(accessors[0])", "count 4000", "exceeds bufferViews[0]"],
    );
    case(
        "cycle",
        &|j| j["nodes"][0]["children"] = json!([0]),
        vec!["nodes[0].children[0]", "cycle"],
    );
    // One bad KHR_lights_punctual light on the node. JSON has no NaN: 1e39 overflows f32.
    let lit = |j: &mut serde_json::Value, light: serde_json::Value| {
        j["extensionsUsed"] = json!(["KHR_lights_punctual"]);
        j["extensions"] = json!({ "KHR_lights_punctual": { "lights": [light] } });
        j["nodes"][0]["extensions"] = json!({ "KHR_lights_punctual": { "light": 0 } });
    };
    case(
        "light-intensity",
        &|j| lit(j, json!({ "type": "point", "intensity": 1e39 })),
        vec![
            "extensions.KHR_lights_punctual.lights[0].intensity",
            "must be finite and >= 0, got inf",
        ],
    );
    case(
        "light-range",
        &|j| lit(j, json!({ "type": "spot", "range": -2.0, "spot": {} })),
        vec![
            "extensions.KHR_lights_punctual.lights[0].range",
            "must be finite and > 0, got -2",
        ],
    );
    case(
        "light-cone",
        &|j| {
            lit(
                j,
                json!({ "type": "spot",
                    "spot": { "innerConeAngle": 0.5, "outerConeAngle": 0.25 } }),
            )
        },
        vec![
            "extensions.KHR_lights_punctual.lights[0].spot.outerConeAngle",
            "0.25 is less than innerConeAngle 0.5",
        ],
    );
    let mut write = |name: &str, bytes: Vec<u8>, expect: Vec<&'static str>| {
        let path = dir.join(name);
        std::fs::write(&path, bytes).expect("write");
        cases.push((path, expect));
    };
    let full = m.glb(&[n]);
    write(
        "truncated.glb",
        full[..full.len() / 2].to_vec(),
        vec!["truncated.glb"],
    );
    write(
        "garbage.gltf",
        b"{ \"asset\": { \"version\": ".to_vec(),
        vec!["invalid glTF JSON"],
    );
    // Indices pointing past the vertices.
    let mut bin = m.bin.clone();
    let at = m.views[1]["byteOffset"].as_u64().expect("offset") as usize;
    bin[at..at + 4].copy_from_slice(&9u32.to_le_bytes());
    write(
        "index-range.glb",
        glb(&good, &bin),
        vec!["meshes[0].primitives[0].indices", "index 9 is out of range"],
    );
    // A broken PNG.
    let mut t = Model::default();
    let tex = t.texture(b"\x89PNG\r\n\x1a\nnot really", "image/png");
    let mat =
        t.material(json!({ "pbrMetallicRoughness": { "baseColorTexture": { "index": tex } } }));
    let q = t.quad(0.0, Some(mat));
    let n = t.node(json!({ "mesh": q }));
    write("bad-image.glb", t.glb(&[n]), vec!["images[0]: image:"]);
    cases
}

#[test]
fn bad_models_are_clear_errors_and_leave_the_store_unchanged() {
    let dir = scratch("import-bad");
    let db = dir.join("store.redb");
    run_ok(&[
        "import",
        &s(&assets().join("CornellBox/CornellBox.glb")),
        "--db",
        &s(&db),
    ]);
    let before = std::fs::read(&db).expect("store");
    let mut cases = broken_models(&dir);
    // FlightHelmet without its .bin: a missing buffer file.
    let lone = dir.join("helmet");
    std::fs::create_dir_all(&lone).expect("mkdir");
    std::fs::copy(
        assets().join("FlightHelmet/FlightHelmet.gltf"),
        lone.join("FlightHelmet.gltf"),
    )
    .expect("copy");
    cases.push((
        lone.join("FlightHelmet.gltf"),
        vec!["buffers[0].uri: cannot read", "FlightHelmet.bin"],
    ));
    for (file, expect) in &cases {
        let err = run_err(&["import", &s(file), "--db", &s(&db)]);
        assert!(err.contains(&s(file)), "names the file: {err}");
        for e in expect {
            assert!(
                err.contains(e),
                "{}: expected `{e}` in: {err}",
                file.display()
            );
        }
        assert!(
            std::fs::read(&db).expect("store") == before,
            "{}: the store file changed",
            file.display()
        );
    }
    verify_clean(&db);
}

#[test]
fn play_tabula_needs_a_store_and_a_known_tabula() {
    let dir = scratch("import-play-errors");
    let db = dir.join("store.redb");
    let out = dir.join("frames");
    let err = run_err(&[
        "play",
        "--db",
        &s(&db),
        "--tabula",
        "x/View",
        "--out",
        &s(&out),
    ]);
    assert!(err.contains("no tabularium store"), "{err}");
    run_ok(&[
        "import",
        &s(&assets().join("CornellBox/CornellBox.glb")),
        "--db",
        &s(&db),
    ]);
    let err = run_err(&[
        "play",
        "--db",
        &s(&db),
        "--tabula",
        "Cornell/View",
        "--out",
        &s(&out),
    ]);
    assert!(err.contains("no tabula `Cornell/View`"), "{err}");
    let err = run_err(&[
        "play",
        "--db",
        &s(&db),
        "--tabula",
        "View",
        "--out",
        &s(&out),
    ]);
    assert!(err.contains("legion/name"), "{err}");
    // The root tabula has no camera of its own: the view tabula is what plays.
    let err = run_err(&[
        "play",
        "--db",
        &s(&db),
        "--tabula",
        "CornellBox/Scene",
        "--out",
        &s(&out),
    ]);
    assert!(err.contains("camera"), "{err}");
}

/// The pixels that are mostly `channel` (0 red, 1 green, 2 blue).
fn count_hue(img: &image::RgbaImage, channel: usize) -> usize {
    img.pixels()
        .filter(|p| {
            let c = u32::from(p[channel]);
            c > 70 && (0..3).all(|k| k == channel || 2 * u32::from(p[k]) < c)
        })
        .count()
}

#[test]
fn masked_blended_and_jpeg_textures_render() {
    let dir = scratch("import-alpha");
    let db = dir.join("store.redb");
    // Left half transparent green, right half opaque red.
    let half = image::RgbaImage::from_fn(16, 16, |x, _| {
        if x < 8 {
            image::Rgba([0, 255, 0, 0])
        } else {
            image::Rgba([255, 0, 0, 255])
        }
    });
    let blue = image::RgbaImage::from_pixel(16, 16, image::Rgba([0, 0, 255, 255]));
    let make = |mode: &str, name: &str| {
        let mut m = Model::default();
        let t = m.texture(&encode(&half, image::ImageFormat::Png), "image/png");
        let j = m.texture(&encode(&blue, image::ImageFormat::Jpeg), "image/jpeg");
        let a = m.material(json!({ "alphaMode": mode, "alphaCutoff": 0.5,
            "pbrMetallicRoughness": { "baseColorTexture": { "index": t } } }));
        let b =
            m.material(json!({ "pbrMetallicRoughness": { "baseColorTexture": { "index": j } } }));
        let q0 = m.quad(0.0, Some(a));
        let q1 = m.quad(1.2, Some(b));
        let n0 = m.node(json!({ "mesh": q0 }));
        let n1 = m.node(json!({ "mesh": q1 }));
        let file = dir.join(format!("{name}.glb"));
        std::fs::write(&file, m.glb(&[n0, n1])).expect("write");
        run_ok(&["import", &s(&file), "--db", &s(&db)]);
        render(&db, name, &dir.join(name), 160, 120)
    };
    let mask = make("MASK", "Masked");
    let opaque = make("OPAQUE", "Opaque");
    let blend = make("BLEND", "Blended");
    for (name, img) in [("mask", &mask), ("opaque", &opaque), ("blend", &blend)] {
        assert!(count_hue(img, 0) > 200, "{name}: the red half is drawn");
        assert!(
            count_hue(img, 2) > 200,
            "{name}: the JPEG quad is drawn blue"
        );
    }
    assert_eq!(count_hue(&mask, 1), 0, "MASK cuts the transparent half out");
    assert!(count_hue(&opaque, 1) > 200, "OPAQUE ignores alpha");
    // BLEND composes over what is behind: the fully transparent half leaves no green (but for a
    // few filtered texels on the seam between the halves).
    let seam = count_hue(&blend, 1);
    assert!(
        seam < 20,
        "BLEND shows through the transparent half ({seam} green pixels)"
    );
    verify_clean(&db);
}

/// A model big enough that an import takes a while: `meshes` grids of `n`x`n` vertices.
fn big_model(path: &Path, meshes: usize, n: usize) {
    let mut m = Model::default();
    let roots: Vec<usize> = (0..meshes)
        .map(|i| {
            let g = m.grid(n, i as f32 * 1.1);
            m.node(json!({ "mesh": g, "name": format!("sheet{i}") }))
        })
        .collect();
    std::fs::write(path, m.glb(&roots)).expect("write");
}

/// The serials `tabularium ls` lists for a legion.
fn listed(db: &Path, legion: &str) -> Vec<String> {
    run_ok(&["tabularium", "ls", "--db", &s(db)])
        .lines()
        .filter(|l| l.contains(&format!(" {legion}/")))
        .map(str::to_string)
        .collect()
}

/// Starts an import whose stdout is read until it says it is storing; the child and when it said so.
fn import_until_writing(model: &Path, db: &Path) -> (std::process::Child, Instant) {
    use std::io::BufRead;
    let mut child = Command::new(env!("CARGO_BIN_EXE_ultraport"))
        .args(["import", &s(model), "--db", &s(db)])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("spawn");
    let stdout = child.stdout.take().expect("stdout");
    let mut line = String::new();
    let mut reader = std::io::BufReader::new(stdout);
    reader.read_line(&mut line).expect("read");
    assert!(line.starts_with("storing "), "{line}");
    let at = Instant::now();
    // Keep draining the pipe so the child never blocks on a full one.
    std::thread::spawn(move || std::io::copy(&mut reader, &mut std::io::sink()));
    (child, at)
}

#[test]
fn sigkill_during_an_import_leaves_all_of_it_or_none() {
    let dir = scratch("import-kill");
    let model = dir.join("Big.glb");
    big_model(&model, 12, 160);
    // The base store: another model, which must survive every kill.
    let base = dir.join("base.redb");
    run_ok(&[
        "import",
        &s(&assets().join("CornellBox/CornellBox.glb")),
        "--db",
        &s(&base),
    ]);
    let cornell = listed(&base, "CornellBox");
    // A complete import: what it lists, and how long its write phase takes.
    let full = dir.join("full.redb");
    std::fs::copy(&base, &full).expect("copy");
    let (mut child, writing) = import_until_writing(&model, &full);
    assert!(child.wait().expect("wait").success());
    let write = writing.elapsed();
    let all = listed(&full, "Big");
    assert_eq!(all.len(), 12 * 2 + 2, "{all:?}");
    eprintln!("the write phase takes {write:?}");

    let (mut interrupted, mut none, mut whole) = (0, 0, 0);
    for i in 0..10u32 {
        let db = dir.join(format!("kill-{i}.redb"));
        std::fs::copy(&base, &db).expect("copy");
        // From the start of the write transaction to well past its commit.
        let delay = write.mul_f64(0.15 * f64::from(i))
            + std::time::Duration::from_millis(u64::from(i / 9) * 300);
        let (mut child, at) = import_until_writing(&model, &db);
        std::thread::sleep(delay.saturating_sub(at.elapsed()));
        if child.try_wait().expect("wait").is_none() {
            interrupted += 1;
        }
        // Child::kill sends SIGKILL on Unix.
        let _ = child.kill();
        let _ = child.wait();
        verify_clean(&db);
        assert_eq!(
            listed(&db, "CornellBox"),
            cornell,
            "kill {i}: the other model"
        );
        let seen = listed(&db, "Big");
        if seen.is_empty() {
            none += 1;
        } else {
            assert_eq!(
                seen, all,
                "kill {i} after {delay:?}: part of the import is visible"
            );
            whole += 1;
        }
    }
    eprintln!(
        "{interrupted} of 10 kills interrupted the import; {none} left none of it, {whole} all"
    );
    assert!(
        interrupted >= 3,
        "the kills came too late: {interrupted} interrupted"
    );
    assert!(
        none >= 1 && whole >= 1,
        "the kills did not straddle the commit"
    );
}

/// An sRGB channel as linear light.
fn linear(c: u8) -> f64 {
    let c = f64::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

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
    let ground = m.mesh(
        &[
            [-4.0, 0.0, 4.0],
            [4.0, 0.0, 4.0],
            [4.0, 0.0, -4.0],
            [-4.0, 0.0, -4.0],
        ],
        &[],
        &[0, 1, 2, 0, 2, 3],
        None,
    );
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
        let ground = m.mesh(
            &[
                [-4.0, 0.0, 4.0],
                [4.0, 0.0, 4.0],
                [4.0, 0.0, -4.0],
                [-4.0, 0.0, -4.0],
            ],
            &[],
            &[0, 1, 2, 0, 2, 3],
            Some(grey),
        );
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
fn no_test_reads_a_file_outside_the_repository() {
    // The needles are built so that this file does not name them itself.
    let (sibling, absolute) = (["..", "shared"].join("/"), format!("\"/{}/", "work"));
    let mut offenders = Vec::new();
    let mut stack: Vec<PathBuf> = [
        "tests",
        "src",
        "scripts",
        ".ci",
        "ermes",
        "nucleus",
        "psaltria",
        "specus",
        "tabularium",
    ]
    .iter()
    .map(|d| root().join(d))
    .collect();
    while let Some(dir) = stack.pop() {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for e in entries.flatten() {
            let path = e.path();
            if path.is_dir() {
                if !path.ends_with("assets") && !path.ends_with("target") {
                    stack.push(path);
                }
                continue;
            }
            let code = path.extension().is_some_and(|x| x == "rs" || x == "sh")
                || path.file_name().is_some_and(|n| n == "run");
            let Ok(body) = std::fs::read_to_string(&path)
                .map_err(|_| ())
                .and_then(|b| if code { Ok(b) } else { Err(()) })
            else {
                continue;
            };
            for (i, line) in body.lines().enumerate() {
                let doc = line.trim_start().starts_with("//");
                if !doc && (line.contains(&sibling) || line.contains(&absolute)) {
                    offenders.push(format!("{}:{}: {}", path.display(), i + 1, line.trim()));
                }
            }
        }
    }
    assert!(
        offenders.is_empty(),
        "paths outside the repository:\n{}",
        offenders.join("\n")
    );
}

#[test]
fn an_import_with_sh_lights_its_view_by_spherical_harmonics() {
    let dir = scratch("import-sh");
    let (plain, lit) = (dir.join("plain.redb"), dir.join("sh.redb"));
    let model = root().join("tests/assets/gltf/CornellBox/CornellBox.glb");
    run_ok(&["import", &s(&model), "--db", &s(&plain)]);
    run_ok(&[
        "import",
        &s(&model),
        "--db",
        &s(&lit),
        "--sh",
        "--sh-samples",
        "64",
    ]);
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
    let vertices: u64 = sh_err
        .lines()
        .find_map(|l| {
            l.strip_prefix("SH lighting: ")?
                .split(' ')
                .next()?
                .parse()
                .ok()
        })
        .unwrap_or_else(|| panic!("no SH line: {sh_err}"));
    assert!(vertices > 0, "{sh_err}");
    assert!(coverage(&sh_img) > 0.2, "the SH-lit model is not drawn");
    assert!(plain_img != sh_img, "--sh changed nothing");
}
