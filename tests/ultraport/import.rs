//! Whole-system tests of `ultraport import` and `ultraport play --tabula`, through the built binary on
//! real store files: every model in the vendored glTF models imports and renders its reference image;
//! a re-import writes nothing and images are stored once; bad models fail with errors naming the file
//! and the JSON path and leave the store as it was; SIGKILL during an import never leaves half of it;
//! `KHR_lights_punctual` lights light the model and its sun casts the model's shadows, and
//! `import --sh` lights it by spherical harmonics (those two in `import/lights.rs`).
//!
//! The models are the vendored copies in `tests/assets/gltf` (their sources and licences in its
//! README), or those of `ULTRAPORT_GLTF_ASSETS`; no test reads a file outside the repository (checked
//! below).

#[path = "import/animation.rs"]
mod animation;
#[path = "import/corpus.rs"]
mod corpus;
#[path = "import/export.rs"]
mod export;
#[path = "import/lights.rs"]
mod lights;
#[path = "import/lines.rs"]
mod lines;
#[path = "import/maps.rs"]
mod maps;
use crate::support;

use std::collections::BTreeMap;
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

/// An sRGB channel as linear light.
fn linear(c: u8) -> f64 {
    let c = f64::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// An 8 m square ground at glTF y = 0 (facing up), with `material` (`None`: the default).
fn ground(m: &mut Model, material: Option<usize>) -> usize {
    m.mesh(
        &[
            [-4.0, 0.0, 4.0],
            [4.0, 0.0, 4.0],
            [4.0, 0.0, -4.0],
            [-4.0, 0.0, -4.0],
        ],
        &[],
        &[0, 1, 2, 0, 2, 3],
        material,
    )
}

/// Plays `legion/View` for one frame of `w`x`h`; the frame.
fn render(db: &Path, legion: &str, out: &Path, w: u32, h: u32) -> image::RgbaImage {
    play_last(db, &format!("{legion}/View"), out, (w, h), 1, 2.0)
}

/// Plays tabula `tabula` (`legion/name`) for `frames` frames at `fps` and `size`; the last frame.
fn play_last(
    db: &Path,
    tabula: &str,
    out: &Path,
    size: (u32, u32),
    frames: u32,
    fps: f64,
) -> image::RgbaImage {
    run_ok(&[
        "play",
        "--db",
        &s(db),
        "--tabula",
        tabula,
        "--frames",
        &frames.to_string(),
        "--fps",
        &fps.to_string(),
        "--out",
        &s(out),
        "--width",
        &size.0.to_string(),
        "--height",
        &size.1.to_string(),
    ]);
    let path = out.join(format!("frame-{:04}.png", frames - 1));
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
            29,
            "15 image(s), 9 shared use(s)",
        ),
        (
            "PalmTree",
            "PalmTree/PalmTree.gltf",
            37,
            "1 image(s), 1 shared use(s)",
        ),
        ("terrain", "terrain/terrain.glb", 7, "3 image(s)"),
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
    assert!(verify.contains("verified 83 record(s)"), "{verify}");
}

#[test]
fn a_reimport_writes_nothing_and_images_are_stored_once() {
    let dir = scratch("import-reimport");
    let db = dir.join("store.redb");
    let helmet = assets().join("FlightHelmet/FlightHelmet.gltf");
    let out = run_ok(&["import", &s(&helmet), "--db", &s(&db)]);
    assert!(out.contains("29 new version(s), 0 unchanged"), "{out}");
    let before = std::fs::read(&db).expect("store");
    let out = run_ok(&["import", &s(&helmet), "--db", &s(&db)]);
    assert!(
        out.contains("0 new version(s), 29 unchanged, nothing written"),
        "{out}"
    );
    assert!(
        std::fs::read(&db).expect("store") == before,
        "the store file changed"
    );
    let images = |ls: &str| ls.lines().filter(|l| l.contains(" images/img_")).count();
    let ls = run_ok(&["tabularium", "ls", "--db", &s(&db)]);
    assert_eq!(images(&ls), 15, "{ls}");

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
    assert_eq!(images(&ls), 15, "the leather image is the helmet's: {ls}");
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
