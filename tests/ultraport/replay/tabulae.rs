//! Tabulae at run time, through `play --record` and `replay`: messages between them, scripted input
//! walking the ultranaut, and deleted instances.

use std::path::Path;

use ermes::{Envelope, Message};

use super::support::{scratch, text, ultraport};
use super::{read, square_source, write, write_channel};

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
    let square = square_source(
        "",
        r#"void _message_(u32 from, u32 kind, f64 value) {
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
"#,
    );
    write_channel(
        dir,
        name,
        "number = 92\ntitle = \"mail\"\nroot = \"lib/Root\"\nwidth = 64\nheight = 48\nfps = 10.0\n",
        &[("Root.c", &root), ("Square.c", &square)],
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
    // The square, and a light of its own attached to the root (deleted with it).
    let square = square_source(
        "    u32 sky = ALI_SgCreateNode(UM_SG_LIGHT);\n    ALI_SgLightAmbient(sky, 0.1, 0.1, 0.1);\n    ALI_SgInitialize(sky);\n    ALI_SgAttach(sky, UM_SG_ROOT);",
        "void _message_(u32 from, u32 kind, f64 value) {\n}\n",
    );
    write_channel(
        dir,
        name,
        "number = 94\ntitle = \"delete\"\nroot = \"lib/Root\"\nwidth = 64\nheight = 48\nfps = 10.0\n",
        &[("Root.c", &root), ("Square.c", &square)],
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
    assert!(a[0] > 200 && a[1] < 30, "frame 0: the square {a:?}");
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
