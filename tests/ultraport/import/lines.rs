//! Points, lines, line strips and line loops of a glTF model are drawn (one pixel wide) where the
//! camera sees them, and come back out of `ultraport export` with their modes; the validator
//! accepts the export.

use super::*;

/// The head-on camera of the model: 4 m in front of the origin on +Z, `YFOV` vertical field of
/// view, played at `W`x`H`.
const YFOV: f64 = 0.8;
const W: u32 = 320;
const H: u32 = 240;

/// The pixel (column, row) of a point of the z = 0 plane.
fn project(x: f64, y: f64) -> (f64, f64) {
    let t = (YFOV / 2.0).tan();
    let aspect = f64::from(W) / f64::from(H);
    let ndc = (x / 4.0 / (t * aspect), y / 4.0 / t);
    (
        (ndc.0 + 1.0) / 2.0 * f64::from(W),
        (1.0 - ndc.1) / 2.0 * f64::from(H),
    )
}

/// Adds a primitive of `mode` (glTF: 0 points, 1 lines, 2 loop, 3 strip) over `positions`, not
/// indexed, with an unlit material of `color`; the mesh's index.
fn primitive(m: &mut Model, mode: u32, positions: &[[f32; 3]], color: [f32; 3]) -> usize {
    let bytes: Vec<u8> = positions
        .concat()
        .iter()
        .flat_map(|x| x.to_le_bytes())
        .collect();
    let (mut lo, mut hi) = ([f32::MAX; 3], [f32::MIN; 3]);
    for p in positions {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let view = m.view(&bytes);
    m.accessors
        .push(json!({ "bufferView": view, "componentType": 5126,
        "count": positions.len(), "type": "VEC3", "min": lo, "max": hi }));
    let accessor = m.accessors.len() - 1;
    let material = m.material(json!({
        "pbrMetallicRoughness": { "baseColorFactor": [color[0], color[1], color[2], 1.0] },
        "extensions": { "KHR_materials_unlit": {} } }));
    m.meshes.push(json!({ "primitives": [
        { "attributes": { "POSITION": accessor }, "mode": mode, "material": material } ] }));
    m.meshes.len() - 1
}

/// A red segment at y = 0.5, a green closed triangle (a loop), a yellow strip of two segments and
/// five blue points at y = 0, seen head-on by `Camera0`.
fn model() -> Vec<u8> {
    let mut m = Model::default();
    let red = primitive(
        &mut m,
        1,
        &[[-1.0, 0.5, 0.0], [1.0, 0.5, 0.0]],
        [1.0, 0.0, 0.0],
    );
    let triangle = [[-1.0, -0.8, 0.0], [1.0, -0.8, 0.0], [0.0, -0.2, 0.0]];
    let green = primitive(&mut m, 2, &triangle, [0.0, 1.0, 0.0]);
    let strip = [[-1.2, 1.0, 0.0], [-0.2, 0.8, 0.0], [1.2, 1.0, 0.0]];
    let yellow = primitive(&mut m, 3, &strip, [1.0, 1.0, 0.0]);
    let points: Vec<[f32; 3]> = (0..5).map(|i| [-0.8 + 0.4 * i as f32, 0.0, 0.0]).collect();
    let blue = primitive(&mut m, 0, &points, [0.0, 0.0, 1.0]);
    let nodes: Vec<usize> = [red, green, yellow, blue]
        .into_iter()
        .map(|mesh| m.node(json!({ "mesh": mesh })))
        .collect();
    let eye = m.node(json!({ "name": "Eye", "camera": 0, "translation": [0.0, 0.0, 4.0] }));
    let mut roots = nodes;
    roots.push(eye);
    let mut j = m.json(&roots);
    j["cameras"] = json!([{ "type": "perspective",
        "perspective": { "yfov": YFOV, "znear": 0.1, "zfar": 100.0 } }]);
    j["extensionsUsed"] = json!(["KHR_materials_unlit"]);
    glb(&j, &m.bin)
}

/// The pixels of one hue: red, green or blue clearly above the other two (`[r, g, b]` weights of
/// which channels must be high), as (column, row).
fn pixels(img: &image::RgbaImage, want: [bool; 3]) -> Vec<(f64, f64)> {
    img.enumerate_pixels()
        .filter(|(_, _, p)| {
            let c = |k: usize| u16::from(p[k]);
            let hi = (0..3).filter(|&k| want[k]).map(c).min().unwrap_or(0);
            let lo = (0..3).filter(|&k| !want[k]).map(c).max().unwrap_or(0);
            // A one-pixel line under 4x MSAA covers about half of a pixel's samples.
            hi >= 90 && hi >= lo + 60
        })
        .map(|(x, y, _)| (f64::from(x) + 0.5, f64::from(y) + 0.5))
        .collect()
}

/// A point: a pixel (column, row) or a point of the z = 0 plane (x, y).
type P2 = (f64, f64);

/// The distance from pixel `p` to the projected segment `a`–`b` (world x, y of the z = 0 plane).
fn to_segment(p: P2, a: P2, b: P2) -> f64 {
    let (a, b) = (project(a.0, a.1), project(b.0, b.1));
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let t = (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
    ((p.0 - a.0 - t * dx).powi(2) + (p.1 - a.1 - t * dy).powi(2)).sqrt()
}

/// Every pixel of `px` lies within 1.5 px of one of `segments`, and each segment is covered along
/// its whole length (no gap of more than 3 px between covered stretches).
fn check_segments(name: &str, px: &[P2], segments: &[(P2, P2)]) {
    assert!(!px.is_empty(), "{name}: nothing drawn");
    for &p in px {
        let d = segments
            .iter()
            .map(|&(a, b)| to_segment(p, a, b))
            .fold(f64::INFINITY, f64::min);
        assert!(d < 1.5, "{name}: pixel {p:?} is {d:.2} px off its lines");
    }
    for &(a, b) in segments {
        let (pa, pb) = (project(a.0, a.1), project(b.0, b.1));
        let len = ((pb.0 - pa.0).powi(2) + (pb.1 - pa.1).powi(2)).sqrt();
        let steps = (len / 2.0).ceil() as usize;
        for k in 1..steps {
            let t = k as f64 / steps as f64;
            let q = (pa.0 + t * (pb.0 - pa.0), pa.1 + t * (pb.1 - pa.1));
            let near = px
                .iter()
                .any(|p| (p.0 - q.0).abs() <= 3.0 && (p.1 - q.1).abs() <= 3.0);
            assert!(near, "{name}: the segment {a:?}-{b:?} has a gap at {q:?}");
        }
    }
}

#[test]
fn points_and_lines_are_drawn_where_the_camera_sees_them() {
    let dir = scratch("import-lines");
    let db = dir.join("store.redb");
    let path = dir.join("Lines.glb");
    std::fs::write(&path, model()).expect("write");
    let out = run_ok(&["import", &s(&path), "--db", &s(&db)]);
    assert!(!out.contains("skipped"), "nothing is skipped: {out}");
    let img = play_last(&db, "Lines/Camera0", &dir.join("frames"), (W, H), 1, 2.0);
    check_segments(
        "the red segment",
        &pixels(&img, [true, false, false]),
        &[((-1.0, 0.5), (1.0, 0.5))],
    );
    // The loop's third segment closes it.
    let (a, b, c) = ((-1.0, -0.8), (1.0, -0.8), (0.0, -0.2));
    check_segments(
        "the green loop",
        &pixels(&img, [false, true, false]),
        &[(a, b), (b, c), (c, a)],
    );
    let (d, e, f) = ((-1.2, 1.0), (-0.2, 0.8), (1.2, 1.0));
    check_segments(
        "the yellow strip",
        &pixels(&img, [true, true, false]),
        &[(d, e), (e, f)],
    );
    // Five points, each one pixel (or its neighbours under MSAA) where it projects.
    let blue = pixels(&img, [false, false, true]);
    for i in 0..5 {
        let q = project(-0.8 + 0.4 * f64::from(i), 0.0);
        let near = blue
            .iter()
            .filter(|p| (p.0 - q.0).abs() <= 1.5 && (p.1 - q.1).abs() <= 1.5)
            .count();
        assert!(near >= 1, "point {i} at {q:?} is not drawn ({blue:?})");
    }
    assert!(blue.len() <= 5 * 4, "points are a pixel each: {blue:?}");
    // Written back, the modes survive (strips and loops as segment lists) and the validator is
    // clean.
    let glb_out = dir.join("export.glb");
    run_ok(&["export", "Lines/View", &s(&glb_out), "--db", &s(&db)]);
    let (errors, warnings, messages) = export::validate(&glb_out);
    assert_eq!((errors, warnings), (0, 0), "{messages}");
    let json = gltf_json(&std::fs::read(&glb_out).expect("read"));
    let modes: Vec<u64> = json["meshes"]
        .as_array()
        .expect("meshes")
        .iter()
        .map(|m| m["primitives"][0]["mode"].as_u64().unwrap_or(4))
        .collect();
    assert_eq!(modes, [1, 1, 1, 0], "the exported modes");
    verify_clean(&db);
}

/// The JSON chunk of a `.glb`.
fn gltf_json(glb: &[u8]) -> serde_json::Value {
    let len = u32::from_le_bytes(glb[12..16].try_into().expect("length")) as usize;
    serde_json::from_slice(&glb[20..20 + len]).expect("json chunk")
}
