//! Whole-system tests of scripted channel playback: Carmina C tabulae → Psaltria → Nucleus → Ermes →
//! Specus → wgpu (Mesa's software Vulkan driver when there is no GPU) → PNG, compared with references.

use crate::support;

use support::image_compare::{Thresholds, check_image, flip_stats};
use support::{root, scratch, text, ultraport};

/// lavapipe renders the same bytes run to run; the thresholds leave room for other drivers and
/// versions, and are far below what a moved box or a wrong texture mode costs (FLIP mean > 0.05).
/// The local limits fail one wrong object of the frame, which the global ones let through (see
/// [`Thresholds`] for the measurements: renderer differences ≤ 0.011 in a 16x16 window and no pixel
/// over 0.5; one wrong gallery box 0.31 to 0.74 in its window).
pub(crate) const FRAME_THRESHOLDS: Thresholds = Thresholds {
    mean: 0.01,
    p99: 0.25,
    window_mean: 0.1,
    strong_pixels: 64,
};

#[test]
fn channel_001_boxes_renders_its_reference_frames() {
    let out = scratch("play-001");
    let out_s = out.to_string_lossy().into_owned();
    let run = ultraport(
        &[
            "play",
            "channels/001-boxes",
            "--frames",
            "3",
            "--out",
            &out_s,
        ],
        &[],
    );
    assert!(run.status.success(), "play failed:\n{}", text(&run.stderr));

    let mut frames = Vec::new();
    let mut failures = Vec::new();
    for i in 0..3 {
        let path = out.join(format!("frame-{i:04}.png"));
        let img = image::open(&path)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
            .to_rgba8();
        assert_eq!(img.dimensions(), (640, 480));
        let reference = root().join(format!("tests/reference/001-boxes/frame-{i:04}.png"));
        match check_image(&img, &reference, FRAME_THRESHOLDS) {
            Ok(stats) => eprintln!(
                "frame {i}: FLIP mean {:.5}, p99 {:.5}",
                stats.mean, stats.p99
            ),
            Err(e) => failures.push(e),
        }
        frames.push(img);
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));

    // The camera moves along its path: consecutive frames differ clearly.
    for pair in frames.windows(2) {
        let (stats, _) = flip_stats(&pair[0], &pair[1]);
        assert!(
            stats.mean > 0.05,
            "consecutive frames are nearly identical: {stats:?}"
        );
    }
}

/// Channel 2, the gallery: procedural texture tabulae under every apply mode, lit and
/// vertex-coloured, multitexture, cut-outs and semi-transparent materials over a wall.
#[test]
fn channel_002_gallery_renders_its_reference_frames() {
    let out = scratch("play-002");
    let out_s = out.to_string_lossy().into_owned();
    let run = ultraport(
        &[
            "play",
            "channels/002-gallery",
            "--frames",
            "2",
            "--width",
            "480",
            "--height",
            "270",
            "--out",
            &out_s,
        ],
        &[],
    );
    assert!(run.status.success(), "play failed:\n{}", text(&run.stderr));
    let mut failures = Vec::new();
    for i in 0..2 {
        let path = out.join(format!("frame-{i:04}.png"));
        let img = image::open(&path)
            .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
            .to_rgba8();
        assert_eq!(img.dimensions(), (480, 270));
        let reference = root().join(format!("tests/reference/002-gallery/frame-{i:04}.png"));
        if let Err(e) = check_image(&img, &reference, FRAME_THRESHOLDS) {
            failures.push(e);
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Plays `frames` frames of `channel` at 160x120 twice, into scratch folders `{name}-a` and
/// `{name}-b`.
fn play_twice(channel: &str, frames: &str, name: &str) -> [std::path::PathBuf; 2] {
    let dirs = [scratch(&format!("{name}-a")), scratch(&format!("{name}-b"))];
    for dir in &dirs {
        let d = dir.to_string_lossy().into_owned();
        // Computed each time (the SH store would serve the second run its first's result).
        let args = [
            "play",
            channel,
            "--frames",
            frames,
            "--out",
            &d,
            "--width",
            "160",
            "--height",
            "120",
            "--no-sh-store",
        ];
        let run = ultraport(&args, &[]);
        assert!(run.status.success(), "{}", text(&run.stderr));
    }
    dirs
}

#[test]
fn playback_is_deterministic() {
    let [a, b] = play_twice("channels/001-boxes", "2", "play-det");
    for i in 0..2 {
        let name = format!("frame-{i:04}.png");
        let x = image::open(a.join(&name)).expect("a").to_rgba8();
        let y = image::open(b.join(&name)).expect("b").to_rgba8();
        assert!(x == y, "{name} differs between two identical runs");
    }
}

#[test]
fn a_missing_channel_is_a_clear_error() {
    let run = ultraport(&["play", "channels/999-nowhere", "--out", "/tmp/x"], &[]);
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(
        err.contains("no such channel folder: channels/999-nowhere"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn a_carmina_syntax_error_names_file_line_and_column() {
    let dir = scratch("broken-channel");
    support::copy_tree(&root().join("channels/001-boxes"), &dir);
    let boxes = dir.join("zsmpl_library/Box.c");
    let src = std::fs::read_to_string(&boxes).expect("read");
    // Line 1 becomes a declaration with a missing semicolon; like gcc and clang, the error points just
    // past the last good token (line 1, column 15).
    std::fs::write(&boxes, format!("int broken = 1\nint next;\n{src}")).expect("write");
    let out = scratch("broken-out");
    let run = ultraport(
        &[
            "play",
            &dir.to_string_lossy(),
            "--frames",
            "1",
            "--out",
            &out.to_string_lossy(),
        ],
        &[],
    );
    assert!(!run.status.success());
    assert_eq!(run.status.code(), Some(1));
    let err = text(&run.stderr);
    assert!(
        err.contains("zsmpl_library/Box.c:1:15: error: expected `;`"),
        "no file:line:col in:\n{err}"
    );
    assert!(err.contains('^'), "no caret excerpt in:\n{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(
        !out.join("frame-0000.png").exists(),
        "a frame was written despite the error"
    );
}

#[test]
fn no_gpu_adapter_is_a_clear_error() {
    let out = scratch("no-adapter");
    let run = ultraport(
        &[
            "play",
            "channels/001-boxes",
            "--frames",
            "1",
            "--out",
            &out.to_string_lossy(),
        ],
        &[
            ("WGPU_BACKEND", "vulkan"),
            ("VK_DRIVER_FILES", "/nonexistent/icd.json"),
            ("VK_ICD_FILENAMES", "/nonexistent/icd.json"),
        ],
    );
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(err.contains("no GPU adapter"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// The gallery frame with one box changed: its front (21x17 pixels) swapped red for blue, moved
/// 3 pixels right, or painted flat grey. Each one passes the global limits (mean, p99) and must fail
/// the frame check on the local ones; the unchanged reference passes against itself.
#[test]
fn one_wrong_object_fails_the_frame_check() {
    use support::image_compare::compare_or_update;

    // The box with red, blue and yellow squares on its front, right of the middle, fourth row.
    const BOX: (u32, u32, u32, u32) = (222, 98, 243, 115);
    let (x0, y0, x1, y1) = BOX;
    let source = root().join("tests/reference/002-gallery/frame-0000.png");
    let reference = image::open(&source).expect("gallery reference").to_rgba8();
    assert_eq!(reference.dimensions(), (480, 270));

    let mut swapped = reference.clone();
    let mut moved = reference.clone();
    let mut flat = reference.clone();
    let wall = *reference.get_pixel(x0 - 2, (y0 + y1) / 2);
    for y in y0..y1 {
        for x in x0..x1 {
            let p = *reference.get_pixel(x, y);
            swapped.put_pixel(x, y, image::Rgba([p[2], p[1], p[0], p[3]]));
            moved.put_pixel(x + 3, y, p);
            flat.put_pixel(x, y, image::Rgba([128, 128, 128, 255]));
        }
        for x in x0..x0 + 3 {
            moved.put_pixel(x, y, wall);
        }
    }

    // A scratch copy of the reference, so that the -actual and -diff images land beside it.
    let dir = scratch("one-wrong-object");
    let copy = dir.join("frame-0000.png");
    std::fs::copy(&source, &copy).expect("copy the reference");
    let same = compare_or_update(&reference, &copy, FRAME_THRESHOLDS, false)
        .unwrap_or_else(|e| panic!("the reference against itself: {e}"));
    assert_eq!(
        (same.mean, same.window_mean, same.strong_pixels),
        (0.0, 0.0, 0)
    );

    for (name, broken) in [("swapped", &swapped), ("moved", &moved), ("flat", &flat)] {
        assert!(broken != &reference, "{name}: nothing changed");
        let (stats, _) = flip_stats(&reference, broken);
        assert!(
            stats.mean <= FRAME_THRESHOLDS.mean && stats.p99 <= FRAME_THRESHOLDS.p99,
            "{name}: the global limits alone should miss one box: {stats:?}"
        );
        let (wx, wy) = stats.window_at;
        assert!(
            wx + 16 > x0 && wx < x1 + 3 && wy + 16 > y0 && wy < y1,
            "{name}: the worst window {:?} is not on the box",
            stats.window_at
        );
        let _ = std::fs::remove_file(dir.join("frame-0000-actual.png"));
        let _ = std::fs::remove_file(dir.join("frame-0000-diff.png"));
        match compare_or_update(broken, &copy, FRAME_THRESHOLDS, false) {
            Ok(stats) => panic!("{name}: one wrong box passed the frame check: {stats:?}"),
            Err(e) => {
                eprintln!("{name}: {e}");
                assert!(
                    e.contains("window mean") && e.contains("pixels over"),
                    "{e}"
                );
            }
        }
        assert!(
            dir.join("frame-0000-actual.png").is_file()
                && dir.join("frame-0000-diff.png").is_file(),
            "{name}: no -actual and -diff images in {}",
            dir.display()
        );
    }
}

/// Channel 3's camera and brick, in the site cellula's frame (`channels/003-orrery/orrery/Site.c`).
const ORRERY_EYE: [f64; 3] = [0.8, -0.6, 0.12];
const ORRERY_TARGET: [f64; 3] = [0.0, 0.0, 0.005];
const ORRERY_FOV: f64 = 12.0;
const BRICK: f64 = 0.01;

/// The centroid (pixels, centres at +0.5) of the brick's pixels: those clearly red.
fn brick_centroid(img: &image::RgbaImage) -> Option<(f64, f64, usize)> {
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0usize);
    for (x, y, p) in img.enumerate_pixels() {
        let (r, g, b) = (i32::from(p[0]), i32::from(p[1]), i32::from(p[2]));
        if r > g + 40 && r > b + 40 {
            sx += f64::from(x) + 0.5;
            sy += f64::from(y) + 0.5;
            n += 1;
        }
    }
    (n > 0).then(|| (sx / n as f64, sy / n as f64, n))
}

/// The f64 truth: the centroid of the pixel centres whose ray from the eye meets the brick (a
/// slab test against the 1 cm box standing on the site's origin).
fn brick_truth(w: u32, h: u32) -> (f64, f64, usize) {
    use glam::DVec3;
    let eye = DVec3::from(ORRERY_EYE);
    let f = (DVec3::from(ORRERY_TARGET) - eye).normalize();
    let s = f.cross(DVec3::Z).normalize();
    let u = s.cross(f);
    let t = (0.5 * ORRERY_FOV).to_radians().tan();
    let aspect = f64::from(w) / f64::from(h);
    let (lo, hi) = (
        DVec3::new(-BRICK / 2.0, -BRICK / 2.0, 0.0),
        DVec3::new(BRICK / 2.0, BRICK / 2.0, BRICK),
    );
    let (mut sx, mut sy, mut n) = (0.0, 0.0, 0usize);
    for y in 0..h {
        for x in 0..w {
            let px = (2.0 * (f64::from(x) + 0.5) / f64::from(w) - 1.0) * t * aspect;
            let py = (1.0 - 2.0 * (f64::from(y) + 0.5) / f64::from(h)) * t;
            let d = (f + s * px + u * py).normalize();
            let (mut t0, mut t1) = (0.0f64, f64::INFINITY);
            for k in 0..3 {
                let (a, b) = ((lo[k] - eye[k]) / d[k], (hi[k] - eye[k]) / d[k]);
                t0 = t0.max(a.min(b));
                t1 = t1.min(a.max(b));
            }
            if t0 <= t1 {
                sx += f64::from(x) + 0.5;
                sy += f64::from(y) + 0.5;
                n += 1;
            }
        }
    }
    (sx / n as f64, sy / n as f64, n)
}

/// Seed C5 on the path users run: channel 3 plays a day of a planet's orbit (25 frames, an hour
/// each) with a 1 cm brick seen from 1 m on it, 2.47e20 m from the galaxy's centre. The brick's
/// on-screen centroid in every played frame is within 0.25 px of the f64 truth (the pixels whose
/// ray meets the box; the margin is the anti-aliased rim's classification), and moves by less than
/// 0.1 px over the day. Composed through the root (`--compose root`), the brick is gone.
#[test]
fn channel_003_holds_a_centimetre_brick_steady_through_a_day_of_orbit() {
    let (w, h) = (480, 360);
    let truth = brick_truth(w, h);
    assert!(truth.2 > 100, "the brick covers {} px", truth.2);
    let mut centroids = Vec::new();
    for (compose, dir) in [("camera", "orrery-camera"), ("root", "orrery-root")] {
        let out = scratch(dir);
        let d = out.to_string_lossy().into_owned();
        let run = ultraport(
            &[
                "play",
                "channels/003-orrery",
                "--frames",
                "25",
                "--out",
                &d,
                "--compose",
                compose,
            ],
            &[],
        );
        assert!(run.status.success(), "{}", text(&run.stderr));
        for i in 0..25 {
            let img = image::open(out.join(format!("frame-{i:04}.png")))
                .expect("frame")
                .to_rgba8();
            assert_eq!((img.width(), img.height()), (w, h));
            let c = brick_centroid(&img);
            if compose == "root" {
                assert!(
                    c.is_none_or(|c| (c.0 - truth.0).hypot(c.1 - truth.1) > 5.0),
                    "frame {i}: composed through the root the brick should be lost, found {c:?}"
                );
                continue;
            }
            let c = c.unwrap_or_else(|| panic!("frame {i}: no brick"));
            let off = (c.0 - truth.0).hypot(c.1 - truth.1);
            assert!(
                off < 0.25,
                "frame {i}: brick at {c:?}, truth {truth:?} ({off:.4} px)"
            );
            centroids.push(c);
        }
    }
    let spread = |k: usize| {
        let v: Vec<f64> = centroids
            .iter()
            .map(|c| if k == 0 { c.0 } else { c.1 })
            .collect();
        v.iter().copied().fold(f64::NEG_INFINITY, f64::max)
            - v.iter().copied().fold(f64::INFINITY, f64::min)
    };
    let jitter = spread(0).hypot(spread(1));
    eprintln!("brick centroid jitter over the day: {jitter:.5} px (truth {truth:?})");
    assert!(jitter < 0.1, "jitter {jitter} px");
}

/// A channel copied with its `[budget]` cut to `triangles` and `texture_bytes`; its first frame.
fn under_budget(channel: &str, name: &str, triangles: u64, texture_bytes: u64) -> image::RgbaImage {
    let dir = scratch(name);
    support::copy_tree(&root().join(channel), &dir);
    let toml = std::fs::read_to_string(dir.join("channel.toml")).expect("toml");
    let toml = toml
        .replace("triangles = 300000", &format!("triangles = {triangles}"))
        .replace(
            "texture_bytes = 268435456",
            &format!("texture_bytes = {texture_bytes}"),
        );
    std::fs::write(dir.join("channel.toml"), toml).expect("toml");
    let out = dir.join("frames");
    let run = ultraport(
        &[
            "play",
            &dir.to_string_lossy(),
            "--frames",
            "1",
            "--out",
            &out.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    image::open(out.join("frame-0000.png"))
        .expect("frame")
        .to_rgba8()
}

/// Seed 4.1.7 in the shipped channels: channel 1's boxes declare their content and two detail levels
/// (plain, textured). Under the channel's budget every box is textured (the reference frame); with
/// room for only a few textures the others are drawn plain, and with room for a few boxes' triangles
/// the rest are not drawn at all. Over the tour at the full budget no level changes, so `_detail_`
/// never runs again: no visibility message after the start-up. Channel 2's boxes, one level each,
/// are dropped under a small triangle budget.
#[test]
fn a_smaller_budget_removes_detail_from_the_shipped_channels() {
    let boxes = "channels/001-boxes";
    let full = under_budget(boxes, "budget-full", 300_000, 268_435_456);
    let few_textures = under_budget(boxes, "budget-textures", 300_000, 600_000);
    let few_triangles = under_budget(boxes, "budget-triangles", 60, 268_435_456);
    let changed = |a: &image::RgbaImage, b: &image::RgbaImage| {
        a.pixels()
            .zip(b.pixels())
            .filter(|(p, q)| (0..3).any(|k| p[k].abs_diff(q[k]) > 24))
            .count()
    };
    let (t, g) = (
        changed(&full, &few_textures),
        changed(&full, &few_triangles),
    );
    eprintln!("pixels changed: fewer textures {t}, fewer triangles {g}");
    assert!(t > 2000, "textures dropped should change the boxes: {t} px");
    assert!(g > t, "boxes dropped should change more: {g} px vs {t}");
    // The full budget's frame is the reference one.
    let reference = image::open(root().join("tests/reference/001-boxes/frame-0000.png"))
        .expect("reference")
        .to_rgba8();
    assert!(
        changed(&full, &reference) < 50,
        "the full budget draws the reference frame"
    );
    // _detail_ runs only when a level changes: none after the start-up at the full budget.
    let dir = scratch("budget-detail");
    let log = dir.join("tour.ermes");
    let run = ultraport(
        &[
            "play",
            "channels/001-boxes",
            "--frames",
            "6",
            "--record",
            &log.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let dump = ultraport(&["replay", &log.to_string_lossy(), "--dump"], &[]);
    let listing = text(&dump.stdout);
    let first_tick = listing.find("Tick frame 0").expect("a tick");
    let shown = listing[..first_tick].matches("SetSgNodeVisible").count();
    let later = listing[first_tick..].matches("SetSgNodeVisible").count();
    assert!(shown > 20, "the start-up shows each box's level: {shown}");
    assert_eq!(
        later, 0,
        "no level changed during the tour, so no _detail_ ran"
    );
}

#[test]
fn channel_004_cornell_is_lit_by_sh_and_plays_the_same_every_time() {
    let [a, b] = play_twice("channels/004-cornell", "2", "play-sh");
    let x = image::open(a.join("frame-0001.png")).expect("a").to_rgba8();
    let y = image::open(b.join("frame-0001.png")).expect("b").to_rgba8();
    // Playback waits for the SH precompute, so the frames do not depend on the machine's speed.
    assert!(x == y, "frame 1 differs between two identical runs");
    let reference = root().join("tests/reference/004-cornell/frame-0001.png");
    if let Err(e) = check_image(&x, &reference, FRAME_THRESHOLDS) {
        panic!("{e}");
    }
    // The channel has no ambient light and its sun cannot reach the ceiling (facing down, the sun
    // travels downwards): only the lighter's sky and the light bounced off the floor and walls
    // light it, no darker towards the opening.
    let p = |px: u32, py: u32| x.get_pixel(px, py).0;
    let (ceiling_front, ceiling_back, floor, bg) = (p(80, 11), p(80, 26), p(80, 100), p(3, 3));
    let lum = |c: [u8; 4]| u32::from(c[0]) + u32::from(c[1]) + u32::from(c[2]);
    let msg = format!(
        "ceiling front {ceiling_front:?} back {ceiling_back:?}, floor {floor:?}, background {bg:?}"
    );
    assert!(lum(ceiling_back) > lum(bg) + 6, "{msg}");
    assert!(lum(ceiling_front) >= lum(ceiling_back), "{msg}");
    assert!(lum(floor) > lum(ceiling_front), "{msg}");
}

#[test]
fn a_second_run_reads_the_sh_precompute_from_the_store_and_a_damaged_store_is_recomputed() {
    let store = scratch("sh-store");
    let store_s = store.to_string_lossy().into_owned();
    let play = |name: &str| {
        let out = scratch(name);
        let out_s = out.to_string_lossy().into_owned();
        let args = [
            "play",
            "channels/004-cornell",
            "--frames",
            "2",
            "--out",
            &out_s,
            "--width",
            "160",
            "--height",
            "120",
            "--sh-store",
            &store_s,
        ];
        let run = ultraport(&args, &[]);
        let err = text(&run.stderr);
        assert!(run.status.success(), "{err}");
        let frame = image::open(out.join("frame-0001.png"))
            .expect("frame")
            .to_rgba8();
        (err, frame)
    };
    let files = || -> Vec<std::path::PathBuf> {
        std::fs::read_dir(&store)
            .expect("store")
            .map(|e| e.expect("entry").path())
            .collect()
    };
    let (first, computed) = play("sh-store-1");
    assert!(first.contains("read from the store"), "{first}");
    assert!(first.contains(", 0 read from the store"), "{first}");
    let stored = files();
    assert_eq!(stored.len(), 1, "{stored:?}");
    let (second, from_store) = play("sh-store-2");
    assert!(!second.contains(", 0 read from the store"), "{second}");
    assert!(
        computed == from_store,
        "the stored result renders differently"
    );
    // A damaged file: a clear warning naming it, the job computed again, the file rewritten.
    let mut bytes = std::fs::read(&stored[0]).expect("read");
    let middle = bytes.len() / 2;
    bytes[middle] ^= 0x10;
    std::fs::write(&stored[0], &bytes).expect("write");
    let (third, recomputed) = play("sh-store-3");
    assert!(third.contains("checksum mismatch"), "{third}");
    assert!(third.contains(&*stored[0].to_string_lossy()), "{third}");
    assert!(third.contains(", 0 read from the store"), "{third}");
    assert!(computed == recomputed);
    let (fourth, _) = play("sh-store-4");
    assert!(!fourth.contains(", 0 read from the store"), "{fourth}");
    assert!(!fourth.contains("warning"), "{fourth}");
}

/// A root tabula whose cellula is lit only by a lighter's environment map: the procedural texture
/// tabula `Sky` (its `_texture_` paints the top half `{top}` and the bottom half black, i.e. a sky
/// over a black ground, as an equirectangular map), scaled by `{scale}`, over a grey ground quad
/// seen from above.
const ENV_ROOT: &str = r#"
#include "ali.h"
#include "lib.h"

void _new_()
{
    u32 l, t, cam, prims, mat, mesh;
    l = ALI_SgCreateNode(UM_SG_LIGHTER);
    ALI_SgLighter(l, 3, 256, UM_SG_SH_HAMMERSLEY, UM_SG_SH_UNSHADOWED);
    ALI_SgLighterEnvironmentMap(l, {scale});
    ALI_SgInitialize(l);
    t = ALI_SgCreateNode(UM_SG_TEXTURE);
    ALI_SgTextureFromTabula(t, UM_TAB_lib_Sky);
    ALI_SgInitialize(t);
    ALI_SgAttach(t, l);
    ALI_SgAttach(l, UM_SG_CELLULA);
    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    ALI_SgAddVertex(prims, -5, -5, 0, 0, 0, 1, 0, 0);
    ALI_SgAddVertex(prims, 5, -5, 0, 0, 0, 1, 1, 0);
    ALI_SgAddVertex(prims, 5, 5, 0, 0, 0, 1, 1, 1);
    ALI_SgAddVertex(prims, -5, 5, 0, 0, 0, 1, 0, 1);
    ALI_SgAddTriangle(prims, 0, 1, 2);
    ALI_SgAddTriangle(prims, 0, 2, 3);
    ALI_SgInitialize(prims);
    mat = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialColor(mat, UM_SG_DIFFUSE, 0.5, 0.5, 0.5, 1.0);
    ALI_SgInitialize(mat);
    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(mat, mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0.0, -0.1, 8.0, 0.0, 0.0, 0.0, 40.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
}
"#;

const ENV_SKY: &str = r#"
#include "ali.h"
u32 _texture_()
{
    u32 c = ALI_CanvasCreate(64, 32);
    ALI_CanvasFill(c, 0.0, 0.0, 0.0, 1.0);
    ALI_CanvasRect(c, 0, 0, 64, 16, {top}, {top}, {top}, 1.0);
    return c;
}
"#;

/// Plays the environment-lit channel for one frame; the ground's linear value at the centre.
fn env_lit_ground(name: &str, top: &str, scale: &str) -> f64 {
    let dir = scratch(name);
    std::fs::create_dir_all(dir.join("lib")).expect("mkdir");
    std::fs::write(
        dir.join("channel.toml"),
        "number = 9\ntitle = \"environment map\"\nroot = \"lib/Root\"\nwidth = 64\nheight = 48\nfps = 1.0\n",
    )
    .expect("write");
    std::fs::write(dir.join("lib/Root.c"), ENV_ROOT.replace("{scale}", scale)).expect("write");
    std::fs::write(dir.join("lib/Sky.c"), ENV_SKY.replace("{top}", top)).expect("write");
    let out = dir.join("out");
    let run = ultraport(
        &[
            "play",
            &dir.to_string_lossy(),
            "--frames",
            "1",
            "--no-sh-store",
            "--out",
            &out.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let img = image::open(out.join("frame-0000.png"))
        .expect("png")
        .to_rgba8();
    f64::from(specus::render::srgb_to_linear(img.get_pixel(32, 24).0[1]))
}

#[test]
fn an_environment_map_attached_to_a_lighter_lights_the_played_world() {
    // A white sky over a black ground, scale 1: an open upward face gets 1 (the sky's value), so
    // the grey ground (diffuse 0.5) shows 0.5; order 3 clamps the cosine lobe closely (within 5%).
    let white = env_lit_ground("env-white", "1.0", "1.0");
    assert!((white - 0.5).abs() < 0.05, "white sky: {white}");
    // Half the scale halves it; a black map, or scale 0, lights nothing.
    let half = env_lit_ground("env-half", "1.0", "0.5");
    assert!((half - white / 2.0).abs() < 0.02, "{half} vs {white}");
    let black = env_lit_ground("env-black", "0.0", "1.0");
    assert!(black < 0.01, "black sky: {black}");
}
