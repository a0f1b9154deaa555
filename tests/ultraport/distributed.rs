//! A world shared and spread over processes, through a real `nats-server` (started here as in
//! `bus`): ultranauts with avatars of their own who see each other, and a Nucleus whose cellula
//! subtrees run in other processes — drawing what one process draws, and going on when one of
//! them is killed.

use std::path::Path;
use std::time::{Duration, Instant};

use crate::support::{scratch, text, ultraport};

use super::bus::{server, server_with, spawn, spawn_with, watch_as, watch_with};

/// The frames a watcher wrote, by frame number.
fn frames_by_number(dir: &Path) -> std::collections::BTreeMap<u64, Vec<u8>> {
    std::fs::read_dir(dir)
        .expect("frames")
        .map(|e| e.expect("entry").path())
        .filter_map(|p| {
            let n = p
                .file_stem()?
                .to_str()?
                .strip_prefix("frame-")?
                .parse()
                .ok()?;
            Some((n, std::fs::read(&p).expect("frame")))
        })
        .collect()
}

/// The world frames at which the records of `dump` (`replay --dump`) that contain `what` happened.
fn frames_of(dump: &str, what: &str) -> Vec<u64> {
    dump.lines()
        .filter(|l| l.contains(what))
        .filter_map(|l| l.split_whitespace().nth(1)?.parse().ok())
        .collect()
}

#[test]
fn two_ultranauts_with_avatars_see_each_other_arrive_move_and_leave() {
    let dir = scratch("play-visitors");
    let s = server(&dir);
    let url = format!("nats://127.0.0.1:{}", s.port);
    let s_ = |p: &Path| p.to_string_lossy().into_owned();
    let log = dir.join("world.ermes");
    let log_s = s_(&log);
    // 1000 frames per simulated second: the orrery stands still, so whatever changes in a
    // visitor's picture is the other visitor.
    let world = spawn(&[
        "play",
        "channels/003-orrery",
        "--frames",
        "300",
        "--fps",
        "1000",
        "--size",
        "160x120",
        "--bus",
        &url,
        "--serve",
        "--rate",
        "25",
        "--record",
        &log_s,
    ])
    .expect("start the world");
    // Bea comes first and stays; once she draws, Al comes, steps twice to his right and leaves
    // after 80 frames.
    let bea_out = dir.join("bea");
    let bea = watch_with(&url, &bea_out, &["--join", "--avatar", "--name", "bea"]);
    let t = Instant::now();
    while frames_by_number(&bea_out).is_empty() {
        assert!(t.elapsed().as_secs() < 60, "Bea drew nothing");
        std::thread::sleep(Duration::from_millis(20));
    }
    let script = dir.join("al.input");
    std::fs::write(
        &script,
        "3 key 68 down\n3 key 68 up\n4 key 68 down\n4 key 68 up\n",
    )
    .expect("script");
    let al_out = dir.join("al");
    let script_s = s_(&script);
    let al = watch_with(
        &url,
        &al_out,
        &[
            "--join", "--avatar", "--name", "al", "--input", &script_s, "--frames", "80",
        ],
    );
    let o = world.wait_with_output().expect("the world");
    let said = text(&o.stderr);
    assert!(o.status.success(), "{said}");
    assert!(
        said.contains("2 late joins answered, 2 visitors with avatars"),
        "{said}"
    );
    let o = al.wait_with_output().expect("Al");
    let al_said = format!("{}{}", text(&o.stdout), text(&o.stderr));
    assert!(o.status.success(), "{al_said}");
    assert!(
        al_said.contains("visitor 2 with avatar") && al_said.contains("left"),
        "{al_said}"
    );
    let o = bea.wait_with_output().expect("Bea");
    let bea_said = format!("{}{}", text(&o.stdout), text(&o.stderr));
    assert!(o.status.success(), "{bea_said}");
    assert!(
        bea_said.contains("visitor 1 with avatar") && bea_said.contains("matches the world's"),
        "{bea_said}"
    );
    // The world's recording replays to the same scene, visitors and all.
    let o = ultraport(&["replay", &log_s, "--check"], &[]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let o = ultraport(&["replay", &log_s, "--dump"], &[]);
    let dump = text(&o.stdout);
    let came = frames_of(&dump, "SessionVisit of visitor 2");
    let moved = frames_of(&dump, "Input key 68 pressed true");
    let left = frames_of(&dump, "SessionLeave of visitor 2");
    let ([came], [first_step, last_step], [left]) = (&came[..], &moved[..], &left[..]) else {
        panic!("one visit, two steps and one leaving of Al in the log:\n{dump}");
    };
    assert!(
        came < first_step && last_step < left,
        "{came} {first_step} {last_step} {left}"
    );
    // What Bea saw: the site alone; Al arriving; Al two steps on; the site alone again.
    let bea_frames = frames_by_number(&bea_out);
    let (&bea_first, _) = bea_frames.first_key_value().expect("Bea's frames");
    assert!(bea_first < *came, "Bea came first");
    let seen = |from: u64, to: u64| -> &Vec<u8> {
        let all: Vec<&Vec<u8>> = (from..to)
            .map(|f| {
                bea_frames
                    .get(&f)
                    .unwrap_or_else(|| panic!("Bea's frame {f}"))
            })
            .collect();
        assert!(
            all.windows(2).all(|w| w[0] == w[1]),
            "Bea's frames {from}..{to} should all be alike"
        );
        all[0]
    };
    let alone = seen(bea_first, *came);
    // A step moves the avatar's cellula at the next tick.
    let arrived = seen(*came, first_step + 1);
    let stepped = seen(last_step + 1, *left);
    let gone = seen(*left, 300);
    assert!(arrived != alone, "Bea did not see Al arrive");
    assert!(stepped != arrived, "Bea did not see Al move");
    assert!(gone == alone, "Al's avatar stayed after he left");
    // Al saw through his own camera, and his view moved with him.
    let al_frames = frames_by_number(&al_out);
    assert_eq!(al_frames.len(), 80);
    let al_at = |f: u64| {
        al_frames
            .get(&f)
            .unwrap_or_else(|| panic!("Al's frame {f}"))
    };
    assert!(al_at(*came) != arrived, "Al saw through Bea's camera");
    assert!(
        al_at(*came) != al_at(last_step + 1),
        "Al's view did not move"
    );
}

/// Plays channel 001 in process to `dir/local` (the reference), 40 frames at 160x120.
fn boxes_in_process(dir: &Path, frames: &str) -> std::collections::BTreeMap<u64, Vec<u8>> {
    let local = dir.join("local");
    let local_s = local.to_string_lossy().into_owned();
    let o = ultraport(
        &[
            "play",
            "channels/001-boxes",
            "--frames",
            frames,
            "--size",
            "160x120",
            "--out",
            &local_s,
        ],
        &[],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    frames_by_number(&local)
}

/// `ultraport nucleus --part K` at `url`, recording to `log` if given.
fn part(url: &str, k: u16, log: Option<&str>) -> std::process::Child {
    let k = k.to_string();
    let mut args = vec!["nucleus", "--bus", url, "--part", &k, "--timeout", "60"];
    if let Some(log) = log {
        args.extend(["--record", log]);
    }
    spawn(&args).expect("start a part")
}

#[test]
fn a_nucleus_spread_over_three_processes_draws_what_one_process_draws() {
    let dir = scratch("parts-boxes");
    let s = server(&dir);
    let url = format!("nats://127.0.0.1:{}", s.port);
    let want = boxes_in_process(&dir, "10");
    let out = dir.join("watched");
    let watcher = watch_with(&url, &out, &[]);
    let log = dir.join("world.ermes");
    let log_s = log.to_string_lossy().into_owned();
    // The 21 boxes of channel 1 run in two part processes, the rest (the tour's camera) here.
    let world = spawn(&[
        "play",
        "channels/001-boxes",
        "--frames",
        "10",
        "--size",
        "160x120",
        "--bus",
        &url,
        "--serve",
        "--rate",
        "0",
        "--delegate",
        "zsmpl_library/Box",
        "--parts",
        "2",
        "--record",
        &log_s,
    ])
    .expect("start the world");
    let part_logs = [dir.join("part1.ermes"), dir.join("part2.ermes")];
    let part_logs_s: Vec<String> = part_logs
        .iter()
        .map(|p| p.to_string_lossy().into_owned())
        .collect();
    let mut first = part(&url, 1, Some(&part_logs_s[0]));
    {
        use std::io::{BufRead, BufReader};
        let mut line = String::new();
        BufReader::new(first.stdout.as_mut().expect("stdout"))
            .read_line(&mut line)
            .expect("part 1's first line");
        assert!(line.starts_with("nucleus part 1: serving"), "{line}");
    }
    // Once the world has taken part 1, a second process offering itself as part 1 is not.
    let twin = spawn(&["nucleus", "--bus", &url, "--part", "1", "--timeout", "3"])
        .expect("a second part 1");
    let parts = [first, part(&url, 2, Some(&part_logs_s[1]))];
    let o = world.wait_with_output().expect("the world");
    let said = text(&o.stderr);
    assert!(o.status.success(), "{said}");
    assert!(
        said.contains("parts [") && said.contains("joined"),
        "{said}"
    );
    let mut hosted = 0;
    for p in parts {
        let o = p.wait_with_output().expect("a part");
        let part_said = format!("{}{}", text(&o.stdout), text(&o.stderr));
        assert!(o.status.success(), "{part_said}");
        let n: u32 = part_said
            .split("hosted ")
            .nth(1)
            .and_then(|r| r.split_whitespace().next())
            .and_then(|n| n.parse().ok())
            .unwrap_or_else(|| panic!("{part_said}"));
        assert!(
            n >= 10,
            "each part hosts about half of the 21 boxes: {part_said}"
        );
        hosted += n;
    }
    assert_eq!(hosted, 21, "every box hosted once");
    let o = twin.wait_with_output().expect("the second part 1");
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("took part 1"),
        "{}",
        text(&o.stderr)
    );
    let o = watcher.wait_with_output().expect("watch");
    let watch_said = format!("{}{}", text(&o.stdout), text(&o.stderr));
    assert!(o.status.success(), "{watch_said}");
    assert!(watch_said.contains("matches the world's"), "{watch_said}");
    assert!(
        frames_by_number(&out) == want,
        "the watcher of the spread world drew other frames than in-process playback"
    );
    // The world's recording, with what its parts sent, replays without them; each part's own
    // recording, of what the world sent it, replays without the world.
    for log in [&log_s, &part_logs_s[0], &part_logs_s[1]] {
        let o = ultraport(&["replay", log, "--check"], &[]);
        assert!(o.status.success(), "{log}: {}", text(&o.stderr));
        assert!(
            text(&o.stdout).contains("replay matches: 10 frames"),
            "{}",
            text(&o.stdout)
        );
    }
}

/// Channel 001 over `parts` part processes, 40 frames at 10 a second, the last part killed once
/// frame 5 is drawn: the world's log dump, what it said, and the frames (with the in-process ones).
fn kill_a_part(name: &str, parts: u16) -> (String, String, Frames, Frames) {
    let dir = scratch(name);
    let s = server(&dir);
    let url = format!("nats://127.0.0.1:{}", s.port);
    let want = boxes_in_process(&dir, "40");
    let out = dir.join("watched");
    let watcher = watch_with(&url, &out, &[]);
    let log = dir.join("world.ermes");
    let log_s = log.to_string_lossy().into_owned();
    let parts_s = parts.to_string();
    let world = spawn(&[
        "play",
        "channels/001-boxes",
        "--frames",
        "40",
        "--size",
        "160x120",
        "--bus",
        &url,
        "--serve",
        "--rate",
        "10",
        "--delegate",
        "zsmpl_library/Box",
        "--parts",
        &parts_s,
        "--part-timeout",
        "1",
        "--record",
        &log_s,
    ])
    .expect("start the world");
    let mut running: Vec<_> = (1..=parts).map(|k| part(&url, k, None)).collect();
    let mut doomed = running.pop().expect("a part");
    let t = Instant::now();
    while !out.join("frame-0005.png").exists() {
        // A liveness bound, generous: beside the whole suite on two cores the parts start slowly.
        assert!(t.elapsed().as_secs() < 180, "nothing was drawn");
        std::thread::sleep(Duration::from_millis(20));
    }
    doomed.kill().expect("kill the part");
    let _ = doomed.wait();
    let o = world.wait_with_output().expect("the world");
    let said = text(&o.stderr);
    assert!(o.status.success(), "{said}");
    for p in running {
        let o = p.wait_with_output().expect("a part");
        assert!(o.status.success(), "{}", text(&o.stderr));
    }
    let o = watcher.wait_with_output().expect("watch");
    let watch_said = format!("{}{}", text(&o.stdout), text(&o.stderr));
    assert!(o.status.success(), "{watch_said}");
    assert!(
        watch_said.contains("watched 40 of 40 frames"),
        "{watch_said}"
    );
    let o = ultraport(&["replay", &log_s, "--check"], &[]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let o = ultraport(&["replay", &log_s, "--dump"], &[]);
    let got = frames_by_number(&out);
    assert_eq!(got.len(), 40);
    (text(&o.stdout), said, got, want)
}

type Frames = std::collections::BTreeMap<u64, Vec<u8>>;

#[test]
fn a_killed_nucleus_part_s_cellulae_move_to_the_part_left_and_the_world_goes_on() {
    let (dump, said, got, want) = kill_a_part("parts-killed", 2);
    assert!(
        said.contains("Nucleus part 2 stopped answering; its ")
            && said.contains("cellula subtrees go to the 1 parts left"),
        "{said}"
    );
    let lost = frames_of(&dump, "SessionPartLost: part 2 lost");
    let [lost] = lost[..] else {
        panic!("one loss of part 2 in the log:\n{dump}");
    };
    assert!((5..39).contains(&lost), "lost at frame {lost}");
    // Part 1 hosts part 2's boxes anew within the frame of the loss: every frame is the
    // in-process one.
    for f in 0..40 {
        assert!(
            got[&f] == want[&f],
            "frame {f} differs (the loss at frame {lost})"
        );
    }
}

#[test]
fn the_cellulae_of_the_last_part_killed_are_marked_unavailable_and_the_world_goes_on() {
    let (dump, said, got, want) = kill_a_part("parts-killed-last", 1);
    assert!(
        said.contains(
            "Nucleus part 1 stopped answering; its 21 cellula subtrees are marked unavailable"
        ),
        "{said}"
    );
    let lost = frames_of(&dump, "SessionPartLost: part 1 lost");
    let [lost] = lost[..] else {
        panic!("one loss of part 1 in the log:\n{dump}");
    };
    assert!((5..39).contains(&lost), "lost at frame {lost}");
    // Up to the loss the frames are the in-process ones; after it, the boxes are gone.
    for f in 0..lost {
        assert!(got[&f] == want[&f], "frame {f}, before the loss, differs");
    }
    for f in lost + 1..40 {
        assert!(
            got[&f] != want[&f],
            "frame {f}, after the loss, still shows the boxes"
        );
    }
}

/// A channel of three tabulae that talk (ALI_SendMessage): the root instances two lamps, both
/// delegated; at its second tick it sends lamp A a message; A turns green, answers the root (which
/// raises its marker) and tells lamp B (in the other part), which turns blue.
fn talking_channel(dir: &Path) -> std::path::PathBuf {
    let folder = dir.join("talk");
    let lib = folder.join("talk");
    std::fs::create_dir_all(&lib).expect("mkdir");
    std::fs::write(
        folder.join("channel.toml"),
        "number = 90\ntitle = \"talk\"\nroot = \"talk/Root\"\nwidth = 160\nheight = 120\nfps = 2.0\n",
    )
    .expect("channel.toml");
    let tile = r#"
u32 tile(f32 x, f32 z, f32 s, f32 r, f32 g, f32 b, u32 material)
{
    u32 mesh, prims;
    prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    ALI_SgAddVertex(prims, x - s, 0, z - s, 0, -1, 0, 0, 0);
    ALI_SgAddVertex(prims, x + s, 0, z - s, 0, -1, 0, 1, 0);
    ALI_SgAddVertex(prims, x + s, 0, z + s, 0, -1, 0, 1, 1);
    ALI_SgAddVertex(prims, x - s, 0, z + s, 0, -1, 0, 0, 1);
    ALI_SgAddTriangle(prims, 0, 1, 2);
    ALI_SgAddTriangle(prims, 0, 2, 3);
    ALI_SgInitialize(prims);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, r, g, b, 1.0);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, r, g, b, 1.0);
    ALI_SgInitialize(material);
    mesh = ALI_SgCreateNode(UM_SG_MESH);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
    return mesh;
}
"#;
    let root = format!(
        r#"#include "ali.h"
#include "talk.h"
{tile}
u32 marker;
void _new_()
{{
    u32 cam, sky, b;
    cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0, -6, 0, 0, 0, 0, 40.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
    sky = ALI_SgCreateNode(UM_SG_LIGHT);
    ALI_SgLightAmbient(sky, 1, 1, 1);
    ALI_SgInitialize(sky);
    ALI_SgAttach(sky, UM_SG_ROOT);
    marker = ALI_SgCreateNode(UM_SG_MESH);
    tile(0, -1.2, 0.3, 0.9, 0.9, 0.9, ALI_SgCreateNode(UM_SG_MATERIAL));
    b = ALI_InstanceTranslatedCellula(UM_TAB_talk_Lamp, true, 1.2, 0, 0);
    ALI_SetTabulaParamInt(UM_VB_MESS_TEST_0, b);
    ALI_InstanceTranslatedCellula(UM_TAB_talk_Lamp, true, -1.2, 0, 0);
}}
void _tick_(f64 t)
{{
    /* At the second tick, to lamp A (the second instanced: this root is 0, B is 1). */
    if (t == 0.5) {{ ALI_SendMessage(2, 1, 0.0); }}
}}
void _message_(u32 from, u32 kind, f64 value)
{{
    if (kind == 2) {{ tile(0, 1.2, 0.3, 0.9, 0.2, 0.1, ALI_SgCreateNode(UM_SG_MATERIAL)); }}
}}
"#
    );
    let lamp = format!(
        r#"#include "ali.h"
{tile}
u32 material;
void _new_()
{{
    material = ALI_SgCreateNode(UM_SG_MATERIAL);
    tile(0, 0, 0.5, 0.3, 0.3, 0.3, material);
}}
void _message_(u32 from, u32 kind, f64 value)
{{
    u32 other;
    if (kind == 1) {{
        ALI_SgMaterialColor(material, UM_SG_AMBIENT, 0.1, 0.8, 0.2, 1.0);
        ALI_SgInitialize(material);
        ALI_SendMessage(from, 2, 0.0);
        other = (u32)ALI_GetTabulaParamInt(UM_VB_MESS_TEST_0);
        ALI_SendMessage(other, 3, 0.0);
    }}
    if (kind == 3) {{
        ALI_SgMaterialColor(material, UM_SG_AMBIENT, 0.1, 0.2, 0.9, 1.0);
        ALI_SgInitialize(material);
    }}
}}
"#
    );
    std::fs::write(lib.join("Root.c"), root).expect("Root.c");
    std::fs::write(lib.join("Lamp.c"), lamp).expect("Lamp.c");
    folder
}

#[test]
fn tabulae_in_different_processes_talk_through_the_world() {
    let dir = scratch("parts-talk");
    let channel = talking_channel(&dir);
    let channel_s = channel.to_string_lossy().into_owned();
    let s = server(&dir);
    let url = format!("nats://127.0.0.1:{}", s.port);
    let local = dir.join("local");
    let local_s = local.to_string_lossy().into_owned();
    let o = ultraport(
        &["play", &channel_s, "--frames", "8", "--out", &local_s],
        &[],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let want = frames_by_number(&local);
    assert!(
        want[&0] != want[&7],
        "the messages change the picture in process"
    );
    let out = dir.join("watched");
    let watcher = watch_with(&url, &out, &[]);
    let log = dir.join("world.ermes");
    let log_s = log.to_string_lossy().into_owned();
    let world = spawn(&[
        "play",
        &channel_s,
        "--frames",
        "8",
        "--bus",
        &url,
        "--serve",
        "--rate",
        "0",
        "--delegate",
        "talk/Lamp",
        "--parts",
        "2",
        "--record",
        &log_s,
    ])
    .expect("start the world");
    let parts = [part(&url, 1, None), part(&url, 2, None)];
    let o = world.wait_with_output().expect("the world");
    assert!(o.status.success(), "{}", text(&o.stderr));
    for p in parts {
        let o = p.wait_with_output().expect("a part");
        assert!(o.status.success(), "{}", text(&o.stderr));
    }
    let o = watcher.wait_with_output().expect("watch");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let got = frames_by_number(&out);
    // Between processes a message takes a step more, so the middle frames may lag; once
    // delivered, the world looks as it does in one process.
    assert!(got[&0] == want[&0], "the first frame differs");
    assert!(
        got[&7] == want[&7],
        "the messages did not reach their tabulae across processes"
    );
    let o = ultraport(&["replay", &log_s, "--dump"], &[]);
    let dump = text(&o.stdout);
    assert!(
        dump.contains("PartMail from tabula#2 to tabula#0: kind 2"),
        "{dump}"
    );
    let o = ultraport(&["replay", &log_s, "--check"], &[]);
    assert!(o.status.success(), "{}", text(&o.stderr));
}

#[test]
fn a_visitor_cannot_ask_or_move_as_another_when_the_server_keeps_names_apart() {
    use ermes::nats::{NatsAuth, NatsBus};
    use ermes::{Address, Envelope, InstanceId, Message, TunnelInput};
    let dir = scratch("visitors-permissions");
    let v = ermes::wire::VERSION;
    // Each visitor may publish only on its own name's subjects (and answer inboxes).
    let users = format!(
        r#"authorization {{
  users = [
    {{ user: "world", password: "world-pw" }}
    {{ user: "bea", password: "bea-pw", permissions: {{ publish: ["ermes.v{v}.visitor.bea.>", "_INBOX.>"], subscribe: ">" }} }}
    {{ user: "al", password: "al-pw", permissions: {{ publish: ["ermes.v{v}.visitor.al.>", "_INBOX.>"], subscribe: ">" }} }}
  ]
}}"#
    );
    let s = server_with(&dir, &users);
    let url = format!("nats://127.0.0.1:{}", s.port);
    let as_user = |u: &'static str, p: &'static str| {
        vec![("ULTRAPORT_NATS_USER", u), ("ULTRAPORT_NATS_PASSWORD", p)]
    };
    let log = dir.join("world.ermes");
    let log_s = log.to_string_lossy().into_owned();
    let world = spawn_with(
        &[
            "play",
            "channels/003-orrery",
            "--frames",
            "150",
            "--fps",
            "1000",
            "--size",
            "160x120",
            "--bus",
            &url,
            "--serve",
            "--rate",
            "25",
            "--record",
            &log_s,
        ],
        &as_user("world", "world-pw"),
    )
    .expect("start the world");
    let bea_out = dir.join("bea");
    let bea = watch_as(
        &url,
        &bea_out,
        &["--join", "--avatar"],
        &as_user("bea", "bea-pw"),
    );
    let t = Instant::now();
    while frames_by_number(&bea_out).is_empty() {
        assert!(t.elapsed().as_secs() < 60, "Bea drew nothing");
        std::thread::sleep(Duration::from_millis(20));
    }
    // Al asks for an avatar under Bea's name: the server drops his request, nobody answers.
    let o = spawn_with(
        &[
            "watch",
            "--bus",
            &url,
            "--out",
            &dir.join("al").to_string_lossy(),
            "--join",
            "--avatar",
            "--name",
            "bea",
            "--timeout",
            "3",
        ],
        &as_user("al", "al-pw"),
    )
    .expect("al")
    .wait_with_output()
    .expect("al");
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("answered the join"),
        "{}",
        text(&o.stderr)
    );
    // Al sends a key for Bea's avatar on her input subject: dropped by the server. Bea's own
    // does the same: it arrives (so the first would have, were it allowed).
    let key = |user: &str, password: &str, code: u32| {
        let bus = NatsBus::connect(
            &url,
            &NatsAuth::UserPassword {
                user: user.into(),
                password: password.into(),
            },
            "ermes",
        )
        .expect("connect");
        let subject = bus.visitor_subject("bea", "input").expect("subject");
        let e = Envelope {
            seq: 1,
            from: Address::Tabula(InstanceId(5)),
            to: Address::Subsystem(ermes::Subsystem::Nucleus),
            body: Message::Input(Box::new(TunnelInput::Key {
                code,
                pressed: true,
            })),
        };
        let _ = bus.publish_on(&subject, &e, None);
        let _ = bus.flush();
        std::thread::sleep(Duration::from_millis(300));
    };
    key("al", "al-pw", 83);
    key("bea", "bea-pw", 87);
    let o = world.wait_with_output().expect("the world");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let o = bea.wait_with_output().expect("Bea");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let o = ultraport(&["replay", &log_s, "--dump"], &[]);
    let dump = text(&o.stdout);
    assert!(dump.contains("SessionVisit of visitor 1"), "{dump}");
    assert!(
        !dump.contains("SessionVisit of visitor 2"),
        "Al got an avatar as Bea:\n{dump}"
    );
    assert!(
        dump.contains("tabula#5 -> tabula#5 Input key 87 pressed true"),
        "Bea's own key did not reach her avatar:\n{dump}"
    );
    assert!(
        !dump.contains("Input key 83"),
        "Al's key for Bea's avatar reached it:\n{dump}"
    );
}
