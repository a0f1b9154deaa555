//! Whole-system tests of recording and deterministic replay (`play --record`, `replay --check/--dump/--out`).

use crate::support;

#[path = "replay/tabulae.rs"]
mod tabulae;

use std::path::Path;

use ermes::{Envelope, LogReader, LogWriter, Message, SgNodeDesc};
use support::{root, scratch, snapshot, text, ultraport};

fn record(dir: &Path, name: &str, frames: &str) -> std::path::PathBuf {
    // A folder that does not exist yet: recording creates it.
    let log = dir.join("logs").join(name);
    let run = ultraport(
        &[
            "play",
            "channels/001-boxes",
            "--frames",
            frames,
            "--record",
            &log.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    log
}

fn read(log: &Path) -> Vec<Envelope> {
    let bytes = std::fs::read(log).expect("read log");
    LogReader::new(&bytes[..])
        .expect("header")
        .collect::<Result<_, _>>()
        .expect("records")
}

fn write(log: &Path, records: &[Envelope]) {
    let mut w = LogWriter::new(Vec::new()).expect("header");
    for r in records {
        w.write(r).expect("encode");
    }
    std::fs::write(log, w.finish().expect("flush")).expect("write");
}

#[test]
fn recording_twice_gives_byte_identical_logs_and_replay_matches() {
    let dir = scratch("replay-det");
    let a = record(&dir, "a.ermes", "4");
    let b = record(&dir, "b.ermes", "4");
    assert_eq!(
        std::fs::read(&a).expect("a"),
        std::fs::read(&b).expect("b"),
        "two recordings differ"
    );
    let run = ultraport(&["replay", &a.to_string_lossy(), "--check"], &[]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    assert!(
        text(&run.stdout).starts_with("replay matches: 4 frames,"),
        "{}",
        text(&run.stdout)
    );
}

#[test]
fn dump_listing_matches_its_snapshot() {
    let dir = scratch("replay-dump");
    let log = record(&dir, "s.ermes", "3");
    let run = ultraport(&["replay", &log.to_string_lossy(), "--dump"], &[]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    snapshot::check(
        &text(&run.stdout),
        "tests/snapshots/001-boxes-3-frames.dump",
    );
}

#[test]
fn a_changed_message_is_reported_as_the_first_divergence() {
    let dir = scratch("replay-diverge");
    let log = record(&dir, "d.ermes", "3");
    let mut records = read(&log);
    // Move the camera of frame 1 by a millimetre in the recording.
    let mut frame = None;
    let mut index_in_frame = 0;
    let mut target = None;
    for (i, r) in records.iter().enumerate() {
        match &r.body {
            Message::Tick(t) => {
                frame = Some(t.frame);
                index_in_frame = 0;
            }
            Message::Sg(m)
                if frame == Some(1) && matches!(m.set_desc(), Some(SgNodeDesc::Camera(_))) =>
            {
                target = Some((i, index_in_frame));
                break;
            }
            Message::Sg(_) => index_in_frame += 1,
            _ => {}
        }
    }
    let (i, index) = target.expect("a camera update in frame 1");
    if let Message::Sg(m) = &mut records[i].body
        && let Some(SgNodeDesc::Camera(c)) = m.set_desc_mut()
    {
        c.eye[0] += 0.001;
    }
    write(&log, &records);
    let run = ultraport(&["replay", &log.to_string_lossy(), "--check"], &[]);
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(
        err.contains(&format!(
            "replay diverges at frame 1, scene-graph message {index}"
        )),
        "{err}"
    );
    assert!(err.contains("expected: SetSgNode node#5 Camera"), "{err}");
    assert!(err.contains("got:      SetSgNode node#5 Camera"), "{err}");
}

#[test]
fn a_channel_changed_since_the_recording_diverges() {
    let dir = scratch("replay-changed-channel");
    let channel = dir.join("ch");
    support::copy_tree(&root().join("channels/001-boxes"), &channel);
    let log = dir.join("c.ermes");
    let run = ultraport(
        &[
            "play",
            &channel.to_string_lossy(),
            "--frames",
            "2",
            "--record",
            &log.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let boxes = channel.join("zsmpl_library/Boxes.c");
    let src = std::fs::read_to_string(&boxes).expect("read");
    std::fs::write(
        &boxes,
        src.replace("#define TOUR_SPEED 0.35", "#define TOUR_SPEED 0.36"),
    )
    .expect("write");
    let run = ultraport(&["replay", &log.to_string_lossy(), "--check"], &[]);
    assert!(!run.status.success());
    assert!(
        text(&run.stderr).contains("replay diverges at frame 1"),
        "{}",
        text(&run.stderr)
    );
}

#[test]
fn replayed_frames_are_the_played_frames() {
    let dir = scratch("replay-out");
    let played = dir.join("played");
    let log = dir.join("r.ermes");
    let run = ultraport(
        &[
            "play",
            "channels/001-boxes",
            "--frames",
            "2",
            "--width",
            "160",
            "--height",
            "120",
            "--out",
            &played.to_string_lossy(),
            "--record",
            &log.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let replayed = dir.join("replayed");
    let run = ultraport(
        &[
            "replay",
            &log.to_string_lossy(),
            "--out",
            &replayed.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    for i in 0..2 {
        let name = format!("frame-{i:04}.png");
        let a = image::open(played.join(&name)).expect("played").to_rgba8();
        let b = image::open(replayed.join(&name))
            .expect("replayed")
            .to_rgba8();
        assert_eq!(a.dimensions(), (160, 120));
        assert!(
            a == b,
            "{name}: the replayed frame differs from the played one"
        );
    }
}

#[test]
fn bad_logs_are_clear_errors_with_offsets() {
    let dir = scratch("replay-bad");
    let log = record(&dir, "ok.ermes", "1");
    let bytes = std::fs::read(&log).expect("read");
    let check = |name: &str, data: &[u8], expect: &str| {
        let p = dir.join(name);
        std::fs::write(&p, data).expect("write");
        let run = ultraport(&["replay", &p.to_string_lossy(), "--check"], &[]);
        assert!(!run.status.success(), "{name} was accepted");
        let err = text(&run.stderr);
        assert!(err.contains(expect), "{name}: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
    };
    check(
        "truncated.ermes",
        &bytes[..bytes.len() - 5],
        "truncated stream at byte",
    );
    let mut corrupt = bytes.clone();
    let mid = bytes.len() / 2;
    corrupt[mid] ^= 0x55;
    check("corrupt.ermes", &corrupt, "checksum mismatch in record");
    let mut version = bytes.clone();
    version[4] = 99;
    check(
        "version.ermes",
        &version,
        "Ermes stream version 99 is not supported",
    );
    check(
        "magic.ermes",
        b"NOPE\x01\x00\x00\x00",
        "not an Ermes stream",
    );
    // A record whose message kind is unknown to this build: a valid frame around an out-of-range variant.
    let mut unknown = bytes[..8].to_vec();
    let payload = [0u8, 0, 0, 0, 0, 0, 0x7f, 1, 2, 3];
    unknown.extend_from_slice(&(payload.len() as u32).to_le_bytes());
    unknown.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
    unknown.extend_from_slice(&payload);
    check(
        "unknown.ermes",
        &unknown,
        "record 0 at byte 8 does not decode",
    );
    // The last record cut away: a clean stream, but not a complete session.
    let records = read(&log);
    let cut = dir.join("cut.ermes");
    write(&cut, &records[..records.len() - 1]);
    let run = ultraport(&["replay", &cut.to_string_lossy(), "--check"], &[]);
    assert!(
        text(&run.stderr).contains("without a SessionEnd record"),
        "{}",
        text(&run.stderr)
    );
}

/// `replay --check` of `log` fails with a divergence.
fn expect_divergence(log: &Path) {
    let run = ultraport(&["replay", &log.to_string_lossy(), "--check"], &[]);
    assert!(!run.status.success(), "{}", text(&run.stdout));
    assert!(
        text(&run.stderr).contains("replay diverges"),
        "{}",
        text(&run.stderr)
    );
}

/// A channel whose near tower wants 8000 of a 9000-triangle budget: halving the budget changes its
/// level, so the recorded timings of an adaptive session decide what the Nucleus generates.
fn tower_channel(dir: &Path) -> std::path::PathBuf {
    let root = r#"
#include "ali.h"
#include "lib.h"
u32 cam;
void _new_() {
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0, 0, 2, 1, 0, 2, 60.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Tower, true, 40, 0, 0);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Tower, true, 1000, 0, 0);
}
"#;
    let tower = include_str!("../fixtures/Tower.c");
    write_channel(
        dir,
        "towers",
        "number = 90\ntitle = \"towers\"\nroot = \"lib/Root\"\nfps = 10.0\n[budget]\ntriangles = 9000\n",
        &[("Root.c", root), ("Tower.c", tower)],
    )
}

/// Writes channel `name` under `dir`: its `channel.toml` and the files of its legion `lib`.
fn write_channel(dir: &Path, name: &str, toml: &str, files: &[(&str, &str)]) -> std::path::PathBuf {
    let ch = dir.join(name);
    std::fs::create_dir_all(ch.join("lib")).expect("mkdir");
    std::fs::write(ch.join("channel.toml"), toml).expect("write");
    for (file, text) in files {
        std::fs::write(ch.join("lib").join(file), text).expect("write");
    }
    ch
}

#[test]
fn an_adaptive_session_records_its_timings_and_replay_feeds_them_back() {
    let dir = scratch("replay-adaptive");
    let ch = tower_channel(&dir);
    let log = dir.join("adaptive.ermes");
    let run = ultraport(
        &[
            "play",
            &ch.to_string_lossy(),
            "--frames",
            "6",
            "--adaptive",
            "--record",
            &log.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    assert!(
        text(&run.stderr).contains("periods overran"),
        "{}",
        text(&run.stderr)
    );
    let mut records = read(&log);
    let stats: Vec<usize> = records
        .iter()
        .enumerate()
        .filter(|(_, e)| matches!(e.body, Message::Stats(_)))
        .map(|(i, _)| i)
        .collect();
    assert_eq!(stats.len(), 6, "one Stats record per period");
    let run = ultraport(&["replay", &log.to_string_lossy(), "--check"], &[]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    // Claim the first period took ten seconds to render: replaying that, the budget halves and the
    // near tower drops a level, which the recording never did.
    if let Message::Stats(s) = &mut records[stats[0]].body {
        s.render_s = 10.0;
    }
    write(&log, &records);
    expect_divergence(&log);
}

/// A channel with one self-lit red square facing the camera; picking it turns it green.
/// A tabula drawing a 2 m square in its cellula's x-z plane facing -y, emissive red on a black
/// material (`material` is a global, so handlers may recolour it): `in_new` runs at the end of
/// `_new_`, then come `handlers`.
fn square_source(in_new: &str, handlers: &str) -> String {
    format!(
        r#"
#include "ali.h"
u32 material;
void _new_() {{
    u32 prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    u32 mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgAddVertex(prims, -1, 0, -1, 0, -1, 0, 0, 1);
    ALI_SgAddVertex(prims, 1, 0, -1, 0, -1, 0, 1, 1);
    ALI_SgAddVertex(prims, 1, 0, 1, 0, -1, 0, 1, 0);
    ALI_SgAddVertex(prims, -1, 0, 1, 0, -1, 0, 0, 0);
    ALI_SgAddTriangle(prims, 0, 1, 2);
    ALI_SgAddTriangle(prims, 0, 2, 3);
    ALI_SgInitialize(prims);
    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, 0, 0, 0, 1);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, 0, 0, 0, 1);
    ALI_SgMaterialColor(material, UM_SG_EMISSIVE, 1, 0, 0, 1);
    ALI_SgInitialize(material);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
{in_new}
}}
{handlers}"#
    )
}

fn pick_channel(dir: &Path) -> std::path::PathBuf {
    let root = r#"
#include "ali.h"
#include "lib.h"
void _new_() {
    u32 cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0, -6, 0, 0, 0, 0, 60.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Square, true, 0, 0, 0);
}
"#;
    let square = square_source(
        "",
        "void _pick_(u32 node, u32 x, u32 y) {\n    ALI_SgMaterialColor(material, UM_SG_EMISSIVE, 0, 1, 0, 1);\n    ALI_SgInitialize(material);\n}\n",
    );
    write_channel(
        dir,
        "pickable",
        "number = 91\ntitle = \"pick\"\nroot = \"lib/Root\"\nwidth = 64\nheight = 48\nfps = 10.0\n",
        &[("Root.c", root), ("Square.c", &square)],
    )
}

#[test]
fn a_pick_reaches_the_tabula_under_the_pixel_and_replays() {
    let dir = scratch("replay-pick");
    let ch = pick_channel(&dir);
    let log = dir.join("pick.ermes");
    let out = dir.join("frames");
    let run = ultraport(
        &[
            "play",
            &ch.to_string_lossy(),
            "--frames",
            "3",
            "--pick",
            "0:2:2",
            "--pick",
            "1:32:24",
            "--record",
            &log.to_string_lossy(),
            "--out",
            &out.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let records = read(&log);
    let replies: Vec<&Message> = records
        .iter()
        .map(|e| &e.body)
        .filter(|m| matches!(m, Message::PickReply { .. }))
        .collect();
    assert_eq!(replies.len(), 2);
    // The corner is background: nobody is told. The centre is the square: its tabula is.
    assert!(matches!(
        replies[0],
        Message::PickReply {
            node: None,
            tabula: None,
            ..
        }
    ));
    assert!(matches!(
        replies[1],
        Message::PickReply {
            node: Some(_),
            tabula: Some(_),
            ..
        }
    ));
    // Frame 0 is red at the centre; the pick in frame 1 turned the square green before it was drawn.
    let centre = |f: &str| {
        let img = image::open(out.join(f)).expect("frame").to_rgba8();
        img.get_pixel(32, 24).0
    };
    let (a, b) = (centre("frame-0000.png"), centre("frame-0001.png"));
    assert!(a[0] > 200 && a[1] < 30, "frame 0 centre {a:?}");
    assert!(b[1] > 200 && b[0] < 30, "frame 1 centre {b:?}");
    let run = ultraport(&["replay", &log.to_string_lossy(), "--check"], &[]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    let bad = ultraport(
        &[
            "play",
            &ch.to_string_lossy(),
            "--pick",
            "1:2",
            "--record",
            "x",
        ],
        &[],
    );
    assert!(!bad.status.success());
    assert!(
        text(&bad.stderr).contains("FRAME:X:Y"),
        "{}",
        text(&bad.stderr)
    );
}

#[test]
fn replay_distributes_the_recorded_budget() {
    let dir = scratch("replay-budget");
    let ch = tower_channel(&dir);
    let log = dir.join("budget.ermes");
    let run = ultraport(
        &[
            "play",
            &ch.to_string_lossy(),
            "--frames",
            "2",
            "--record",
            &log.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let mut records = read(&log);
    let Message::Session(mark) = &mut records[0].body else {
        panic!("record 0 is not the start mark");
    };
    let ermes::SessionMark::Start { budget, .. } = &mut **mark else {
        panic!("record 0 is not SessionStart");
    };
    // The channel fixes 9000 triangles; the rest is the machine's probe.
    assert_eq!(budget[0], 9000);
    // A recording made where only 4000 triangles were affordable replays as such: the near tower
    // (8000 triangles at its top level) is generated lower, and replay says so.
    budget[0] = 4000;
    write(&log, &records);
    expect_divergence(&log);
}

#[test]
fn a_session_played_compiled_records_what_the_interpreter_records() {
    // The tabulae's Carmina C on the compiled tier: the same messages, byte for byte, and the
    // interpreter's replay of it matches.
    let dir = scratch("replay-tier");
    for channel in [
        "channels/001-boxes",
        "channels/003-orrery",
        "channels/005-city",
    ] {
        let logs: Vec<_> = ["interpreter", "compiled"]
            .iter()
            .map(|tier| {
                let log = dir.join(format!("{}-{tier}.ermes", channel.replace('/', "_")));
                let run = ultraport(
                    &[
                        "play",
                        channel,
                        "--frames",
                        "6",
                        "--tier",
                        tier,
                        "--record",
                        &log.to_string_lossy(),
                    ],
                    &[],
                );
                assert!(
                    run.status.success(),
                    "{channel} {tier}: {}",
                    text(&run.stderr)
                );
                log
            })
            .collect();
        let (a, b) = (read(&logs[0]), read(&logs[1]));
        assert!(a.len() > 10, "{channel}: {} messages", a.len());
        assert_eq!(a, b, "{channel}: the compiled tier's session differs");
        let run = ultraport(&["replay", &logs[1].to_string_lossy(), "--check"], &[]);
        assert!(run.status.success(), "{channel}: {}", text(&run.stderr));
    }
}
