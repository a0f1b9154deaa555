//! Whole-system tests of recording and deterministic replay (`play --record`, `replay --check/--dump/--out`).

mod support;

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
    let tower = include_str!("fixtures/Tower.c");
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
    let square = r#"
#include "ali.h"
u32 material;
void _new_() {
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
}
void _pick_(u32 node, u32 x, u32 y) {
    ALI_SgMaterialColor(material, UM_SG_EMISSIVE, 0, 1, 0, 1);
    ALI_SgInitialize(material);
}
"#;
    write_channel(
        dir,
        "pickable",
        "number = 91\ntitle = \"pick\"\nroot = \"lib/Root\"\nwidth = 64\nheight = 48\nfps = 10.0\n",
        &[("Root.c", root), ("Square.c", square)],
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

fn mail_channel(dir: &Path, name: &str, target: &str) -> std::path::PathBuf {
    let root = format!(
        r#"
#include "ali.h"
#include "lib.h"
u32 square;
u32 replies;
void _new_() {{
    u32 cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0, -6, 0, 0, 0, 0, 60.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
    square = ALI_InstanceTranslatedCellula(UM_TAB_lib_Square, true, 0, 0, 0);
}}
void _tick_(f64 t) {{
    u32 i;
    u32 accepted = 0;
    if (t == 0.0) {{
        /* More than the receiver's queue holds: the rest are refused. */
        for (i = 0; i < 70; i++) {{
            accepted += ALI_SendMessage({target}, 1, (f64)i);
        }}
        if (accepted != 64) {{
            ALI_SendMessage(square, 99, (f64)accepted);
        }}
    }} else {{
        ALI_SendMessage({target}, 7, t);
    }}
}}
void _message_(u32 from, u32 kind, f64 value) {{
    replies += 1;
}}
"#
    );
    let square = r#"
#include "ali.h"
u32 material;
void _new_() {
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
}
void _message_(u32 from, u32 kind, f64 value) {
    if (kind == 7) {
        ALI_SgMaterialColor(material, UM_SG_EMISSIVE, 0, 1, 0, 1);
        ALI_SgInitialize(material);
        ALI_SendMessage(from, 8, value);
    }
    if (kind == 99) {
        ALI_SgMaterialColor(material, UM_SG_EMISSIVE, 0, 0, 1, 1);
        ALI_SgInitialize(material);
    }
}
"#;
    write_channel(
        dir,
        name,
        "number = 92\ntitle = \"mail\"\nroot = \"lib/Root\"\nwidth = 64\nheight = 48\nfps = 10.0\n",
        &[("Root.c", &root), ("Square.c", square)],
    )
}

/// Seed E2 on the path users run: the root tabula sends to the square's instance; the square's
/// `_message_` runs (it turns green in the frame of the tick that sent) and answers; a queue holds
/// 64 undelivered messages and refuses the rest; every delivered message is in the recording, from
/// and to its tabulae, and replay checks them; a changed one diverges; a message to an instance that
/// does not exist stops the sender with a trap naming it.
#[test]
fn tabulae_message_each_other_through_ermes_and_replay_checks_it() {
    let dir = scratch("replay-mail");
    let ch = mail_channel(&dir, "mail", "square");
    let log = dir.join("mail.ermes");
    let out = dir.join("frames");
    let run = ultraport(
        &[
            "play",
            &ch.to_string_lossy(),
            "--frames",
            "3",
            "--record",
            &log.to_string_lossy(),
            "--out",
            &out.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let centre = |f: &str| {
        let img = image::open(out.join(f)).expect("frame").to_rgba8();
        img.get_pixel(32, 24).0
    };
    let (a, b) = (centre("frame-0000.png"), centre("frame-0001.png"));
    assert!(a[0] > 200 && a[1] < 30 && a[2] < 30, "frame 0 centre {a:?}");
    assert!(b[1] > 200 && b[0] < 30, "frame 1 centre {b:?}");
    let records = read(&log);
    let mail: Vec<&Envelope> = records
        .iter()
        .filter(|e| matches!(e.body, Message::User { .. }))
        .collect();
    let kind = |e: &Envelope| match e.body {
        Message::User { kind, .. } => kind,
        _ => u32::MAX,
    };
    let ones: Vec<_> = mail.iter().filter(|e| kind(e) == 1).collect();
    assert_eq!(
        ones.len(),
        64,
        "the queue holds 64; the other 6 were refused"
    );
    assert!(
        mail.iter().all(|e| kind(e) != 99),
        "the sender saw 64 accepted"
    );
    let (to_square, to_root) = (ones[0].to, ones[0].from);
    assert_ne!(to_square, to_root);
    let answers: Vec<_> = mail.iter().filter(|e| kind(e) == 8).collect();
    assert_eq!(answers.len(), 2, "ticks 1 and 2 were answered");
    assert!(
        answers
            .iter()
            .all(|e| e.from == to_square && e.to == to_root)
    );
    let run = ultraport(&["replay", &log.to_string_lossy(), "--check"], &[]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    // A recorded message changed: replay reports the divergence.
    let mut changed = records.clone();
    let k = changed
        .iter()
        .position(|e| matches!(e.body, Message::User { kind: 8, .. }))
        .expect("an answer");
    changed[k].body = Message::User {
        kind: 8,
        payload: 1234.5f64.to_le_bytes().to_vec(),
    };
    let bad = dir.join("changed.ermes");
    write(&bad, &changed);
    let run = ultraport(&["replay", &bad.to_string_lossy(), "--check"], &[]);
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(err.contains("tabula message"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // To an instance that does not exist: a trap of the sender, with its place.
    let ch = mail_channel(&dir, "lost", "41");
    let run = ultraport(
        &[
            "play",
            &ch.to_string_lossy(),
            "--frames",
            "1",
            "--record",
            &dir.join("lost.ermes").to_string_lossy(),
        ],
        &[],
    );
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(err.contains("no tabula instance 41"), "{err}");
    assert!(err.contains("Root.c:"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

/// The red pixels of a frame (channel 3's brick).
fn red_pixels(path: &Path) -> usize {
    let img = image::open(path).expect("frame").to_rgba8();
    img.pixels()
        .filter(|p| {
            i32::from(p[0]) > i32::from(p[1]) + 40 && i32::from(p[0]) > i32::from(p[2]) + 40
        })
        .count()
}

/// The Avatar (seed N-1, E2) driven by `play --input`: channel 3's ultranaut is a tabula with its
/// own cellula holding the camera; scripted W presses move that cellula 5 cm towards the brick each
/// (the camera follows: the brick grows from the next frame), the script's events are recorded as
/// inputs, `replay --check` repeats them, and `replay --out` draws the same frames. A bad line of a
/// script is an error naming the file and the line, and nothing is played.
#[test]
fn scripted_input_walks_the_ultranaut_and_replays() {
    let dir = scratch("replay-input");
    let script = dir.join("walk.input");
    std::fs::write(
        &script,
        "# walk towards the brick\n2 key 87 down\n2 key 87 up\n4 key 87 down\n5 pointer 240 180 1\n",
    )
    .expect("script");
    let (log, out) = (dir.join("walk.ermes"), dir.join("played"));
    let run = ultraport(
        &[
            "play",
            "channels/003-orrery",
            "--frames",
            "7",
            "--input",
            &script.to_string_lossy(),
            "--record",
            &log.to_string_lossy(),
            "--out",
            &out.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let n: Vec<usize> = (0..7)
        .map(|i| red_pixels(&out.join(format!("frame-{i:04}.png"))))
        .collect();
    eprintln!("brick pixels per frame: {n:?}");
    assert!(
        n[0] > 100 && n[0] == n[1] && n[1] == n[2],
        "standing still: {n:?}"
    );
    assert!(
        n[3] > n[2] + 5,
        "the first step brings the brick closer: {n:?}"
    );
    assert!(n[4] == n[3], "the key-up moves nothing: {n:?}");
    assert!(n[5] > n[4] + 5, "the second step: {n:?}");
    let inputs = read(&log)
        .iter()
        .filter(|e| matches!(e.body, Message::Input(_)))
        .count();
    assert_eq!(inputs, 4, "every scripted event is recorded");
    let replayed = dir.join("replayed");
    let run = ultraport(
        &[
            "replay",
            &log.to_string_lossy(),
            "--check",
            "--out",
            &replayed.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    for i in 0..7 {
        let name = format!("frame-{i:04}.png");
        let a = image::open(out.join(&name)).expect("played").to_rgba8();
        let b = image::open(replayed.join(&name))
            .expect("replayed")
            .to_rgba8();
        assert!(a == b, "{name}: replayed differs from played");
    }
    // A bad line: the file and the line named, nothing played.
    std::fs::write(&script, "0 key 87 down\n3 key 87 sideways\n").expect("script");
    let bad_out = dir.join("bad");
    let run = ultraport(
        &[
            "play",
            "channels/003-orrery",
            "--input",
            &script.to_string_lossy(),
            "--out",
            &bad_out.to_string_lossy(),
        ],
        &[],
    );
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(
        err.contains("walk.input:2: a key is `down` or `up`, not `sideways`"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    assert!(!bad_out.join("frame-0000.png").exists());
}

fn deleting_channel(dir: &Path, name: &str, tick_body: &str) -> std::path::PathBuf {
    let root = format!(
        r#"
#include "ali.h"
#include "lib.h"
u32 square;
void _new_() {{
    u32 cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0, -6, 0, 0, 0, 0, 60.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
    square = ALI_InstanceTranslatedCellula(UM_TAB_lib_Square, true, 0, 0, 0);
}}
void _tick_(f64 t) {{
{tick_body}
}}
"#
    );
    // The square: red, and a light of its own attached to the root (deleted with it).
    let square = r#"
#include "ali.h"
void _new_() {
    u32 prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    u32 mesh = ALI_SgCreateNode(UM_SG_MESH);
    u32 material = ALI_SgCreateNode(UM_SG_MATERIAL);
    u32 sky = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightAmbient(sky, 0.1, 0.1, 0.1);
    ALI_SgInitialize(sky);
    ALI_SgAttach(sky, UM_SG_ROOT);
    ALI_SgAddVertex(prims, -1, 0, -1, 0, -1, 0, 0, 1);
    ALI_SgAddVertex(prims, 1, 0, -1, 0, -1, 0, 1, 1);
    ALI_SgAddVertex(prims, 1, 0, 1, 0, -1, 0, 1, 0);
    ALI_SgAddVertex(prims, -1, 0, 1, 0, -1, 0, 0, 0);
    ALI_SgAddTriangle(prims, 0, 1, 2);
    ALI_SgAddTriangle(prims, 0, 2, 3);
    ALI_SgInitialize(prims);
    ALI_SgMaterialColor(material, UM_SG_EMISSIVE, 1, 0, 0, 1);
    ALI_SgInitialize(material);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
}
void _message_(u32 from, u32 kind, f64 value) {
}
"#;
    write_channel(
        dir,
        name,
        "number = 94\ntitle = \"delete\"\nroot = \"lib/Root\"\nwidth = 64\nheight = 48\nfps = 10.0\n",
        &[("Root.c", &root), ("Square.c", square)],
    )
}

/// Deleting an instance (`ALI_DeleteCellula`): at tick 1 the root deletes the square's instance —
/// its mesh and the light it attached to the root leave the scene before frame 1 is drawn, and
/// replay repeats it; a message to the deleted instance is a trap of the sender naming it; and a
/// tabula may delete only what it instanced.
#[test]
fn a_deleted_instance_leaves_the_scene_and_cannot_be_sent_to() {
    let dir = scratch("replay-delete");
    let ch = deleting_channel(
        &dir,
        "delete",
        "    if (t > 0.05 && t < 0.15) ALI_DeleteCellula(square);",
    );
    let (log, out) = (dir.join("delete.ermes"), dir.join("frames"));
    let run = ultraport(
        &[
            "play",
            &ch.to_string_lossy(),
            "--frames",
            "3",
            "--record",
            &log.to_string_lossy(),
            "--out",
            &out.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let centre = |f: &str| {
        image::open(out.join(f))
            .expect("frame")
            .to_rgba8()
            .get_pixel(32, 24)
            .0
    };
    let (a, b) = (centre("frame-0000.png"), centre("frame-0001.png"));
    assert!(a[0] > 200 && a[1] < 80, "frame 0: the square {a:?}");
    assert!(b[0] < 60, "frame 1: the square is gone {b:?}");
    let deletes = read(&log)
        .iter()
        .filter(|e| matches!(&e.body, Message::Sg(ermes::SgMessage::DeleteSgNode { .. })))
        .count();
    assert_eq!(
        deletes, 2,
        "the cellula group and the light attached to the root"
    );
    let run = ultraport(&["replay", &log.to_string_lossy(), "--check"], &[]);
    assert!(run.status.success(), "{}", text(&run.stderr));
    // A message to it afterwards: a trap naming the instance, at the sender's line.
    let ch = deleting_channel(
        &dir,
        "send-after",
        "    if (t > 0.05 && t < 0.15) ALI_DeleteCellula(square);\n    if (t > 0.15) ALI_SendMessage(square, 1, 0.0);",
    );
    let run = ultraport(
        &[
            "play",
            &ch.to_string_lossy(),
            "--frames",
            "3",
            "--record",
            &dir.join("x.ermes").to_string_lossy(),
        ],
        &[],
    );
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(err.contains("tabula instance 1 was deleted"), "{err}");
    assert!(err.contains("Root.c:"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // Only what it instanced: not itself (the root has no instancing parent).
    let ch = deleting_channel(&dir, "self", "    ALI_DeleteCellula(0);");
    let run = ultraport(
        &[
            "play",
            &ch.to_string_lossy(),
            "--frames",
            "1",
            "--record",
            &dir.join("y.ermes").to_string_lossy(),
        ],
        &[],
    );
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(err.contains("is not below the caller"), "{err}");
}
