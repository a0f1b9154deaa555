//! Whole-system tests of `ultraport legion build` and `ultraport tabularium ls|show|verify|gc`, through
//! the built binary, on a real store file in a scratch folder.

use crate::support;

use std::path::Path;

use support::{copy_tree, root, run_ok, scratch, serve, text, ultraport};

fn s(p: &Path) -> String {
    p.to_string_lossy().into_owned()
}

#[test]
fn legion_build_is_idempotent_and_versions_only_what_changed() {
    let dir = scratch("tabularium-build");
    let legion = dir.join("zsmpl_library");
    copy_tree(&root().join("channels/001-boxes/zsmpl_library"), &legion);
    let db = dir.join("store").join("t.redb");
    let header = dir.join("zsmpl_library.h");
    let (legion_s, db_s, header_s) = (s(&legion), s(&db), s(&header));

    let out = run_ok(
        &[
            "legion",
            "build",
            &legion_s,
            "--db",
            &db_s,
            "--header-out",
            &header_s,
        ],
        &[],
    );
    assert!(out.contains("6 tabulae, 6 new version(s)"), "{out}");
    let h = std::fs::read_to_string(&header).expect("header written");
    assert!(h.contains("#define UM_TAB_zsmpl_library_Box "), "{h}");
    assert!(
        !legion.join("zsmpl_library.h").exists(),
        "the source folder is not written"
    );

    let before = std::fs::read(&db).expect("store file");
    let out = run_ok(&["legion", "build", &legion_s, "--db", &db_s], &[]);
    assert!(
        out.contains("0 new version(s), 6 unchanged, nothing written"),
        "{out}"
    );
    assert_eq!(
        std::fs::read(&db).expect("store file"),
        before,
        "store bytes unchanged"
    );

    // The stored header is the one written.
    let stored = run_ok(&["legion", "header", "zsmpl_library", "--db", &db_s], &[]);
    assert_eq!(stored, h);

    // Change one tabula's data: only it gets a new version.
    let png = legion.join("TextureAlpha.png");
    let mut bytes = std::fs::read(&png).expect("png");
    bytes.push(0);
    std::fs::write(&png, bytes).expect("write png");
    let out = run_ok(&["legion", "build", &legion_s, "--db", &db_s], &[]);
    assert!(out.contains("1 new version(s), 5 unchanged"), "{out}");
    assert!(out.contains("v2 zsmpl_library/TextureAlpha"), "{out}");

    let ls = run_ok(&["tabularium", "ls", "--db", &db_s], &[]);
    let alpha = ls
        .lines()
        .find(|l| l.ends_with("zsmpl_library/TextureAlpha"))
        .expect("listed");
    let cols: Vec<&str> = alpha.split_whitespace().collect();
    assert_eq!(&cols[1..3], ["2", "2"], "{ls}");
    assert!(ls.contains("6 tabulae"), "{ls}");

    // gc drops the old TextureAlpha version (nothing pins it), verify stays clean.
    let gc = run_ok(&["tabularium", "gc", "--db", &db_s], &[]);
    assert!(gc.contains("kept 6 record(s), removed 1"), "{gc}");
    let verify = run_ok(&["tabularium", "verify", "--db", &db_s], &[]);
    assert!(
        verify.contains("verified 6 record(s) of 6 tabulae: 0 problem(s)"),
        "{verify}"
    );
}

#[test]
fn show_and_verify_and_the_default_store_path() {
    let dir = scratch("tabularium-show");
    let data_home = s(&dir.join("xdg"));
    let env = [("XDG_DATA_HOME", data_home.as_str())];
    let legion = s(&root().join("channels/001-boxes/zsmpl_library"));
    run_ok(&["legion", "build", &legion], &env);
    assert!(
        dir.join("xdg/ultraport/tabularium.redb").is_file(),
        "default store under $XDG_DATA_HOME"
    );

    let show = run_ok(&["tabularium", "show", "zsmpl_library/Boxes"], &env);
    assert!(show.contains("zsmpl_library/Boxes"), "{show}");
    assert!(show.contains("procedural: zsmpl_library/Boxes.c"), "{show}");
    assert!(show.contains("compiled by psaltria "), "{show}");
    assert!(show.contains("references: 5"), "{show}");
    assert!(show.contains("-> zsmpl_library/Box v1"), "{show}");

    // By number, and the Data portion of a texture.
    let ls = run_ok(&["tabularium", "ls"], &env);
    let serial = ls
        .lines()
        .find(|l| l.ends_with("zsmpl_library/TextureRefGrid"))
        .and_then(|l| l.split_whitespace().next())
        .expect("serial")
        .to_string();
    let show = run_ok(&["tabularium", "show", &serial], &env);
    assert!(show.contains("TextureRefGrid.png (texture, "), "{show}");

    let verify = run_ok(&["tabularium", "verify"], &env);
    assert!(verify.contains("0 problem(s)"), "{verify}");

    let out = ultraport(&["tabularium", "show", "999", "--version", "3"], &env);
    assert!(!out.status.success());
    assert!(text(&out.stderr).contains("#999"), "{}", text(&out.stderr));
}

#[test]
fn a_legion_that_does_not_compile_stores_nothing() {
    let dir = scratch("tabularium-bad");
    let legion = dir.join("bad_lib");
    std::fs::create_dir_all(&legion).expect("mkdir");
    std::fs::write(
        legion.join("Broken.c"),
        "void _new_() { undefined_thing(; }\n",
    )
    .expect("write");
    let db = s(&dir.join("t.redb"));
    let out = ultraport(&["legion", "build", &s(&legion), "--db", &db], &[]);
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(
        err.contains("bad_lib/Broken") && err.contains("nothing was stored"),
        "{err}"
    );
    let ls = run_ok(&["tabularium", "ls", "--db", &db], &[]);
    assert!(ls.contains("0 tabulae"), "{ls}");
}

#[test]
fn serve_and_fetch_a_legion_closure_then_work_offline() {
    let dir = scratch("tabularium-remote");
    let server_db = s(&dir.join("server.redb"));
    let local_db = s(&dir.join("local.redb"));
    let legion = s(&root().join("channels/001-boxes/zsmpl_library"));
    run_ok(&["legion", "build", &legion, "--db", &server_db], &[]);
    let ls = run_ok(&["tabularium", "ls", "--db", &server_db], &[]);
    let boxes = ls
        .lines()
        .find(|l| l.ends_with("zsmpl_library/Boxes"))
        .and_then(|l| l.split_whitespace().next())
        .expect("Boxes listed")
        .to_string();

    let server = serve(&server_db);
    let url = server.url.clone();
    let out = run_ok(
        &[
            "tabularium",
            "fetch",
            &boxes,
            "--remote",
            &url,
            "--db",
            &local_db,
        ],
        &[],
    );
    assert!(out.contains("fetched 6 record(s)"), "{out}");
    assert!(
        out.contains(&format!("tabula #{boxes} v1 is ready")),
        "{out}"
    );
    let verify = run_ok(&["tabularium", "verify", "--db", &local_db], &[]);
    assert!(
        verify.contains("verified 6 record(s) of 6 tabulae: 0 problem(s)"),
        "{verify}"
    );
    let show = run_ok(
        &[
            "tabularium",
            "show",
            "zsmpl_library/Boxes",
            "--db",
            &local_db,
        ],
        &[],
    );
    assert!(show.contains("references: 5"), "{show}");
    assert!(show.contains("-> zsmpl_library/Box v1"), "{show}");

    // `show --remote` into a fresh store fetches first.
    let fresh = s(&dir.join("fresh.redb"));
    let show = run_ok(
        &[
            "tabularium",
            "show",
            &boxes,
            "--remote",
            &url,
            "--db",
            &fresh,
        ],
        &[],
    );
    assert!(show.contains("fetched 6 record(s)"), "{show}");
    assert!(show.contains("-> zsmpl_library/Box v1"), "{show}");

    // A serial the server does not have.
    let out = ultraport(
        &[
            "tabularium",
            "fetch",
            "999",
            "--remote",
            &url,
            "--db",
            &local_db,
        ],
        &[],
    );
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(
        err.contains("tabula #999 (latest) does not exist on") && err.contains(&url),
        "{err}"
    );

    // Offline: the server is gone and the closure is cached.
    drop(server);
    let out = run_ok(
        &[
            "tabularium",
            "fetch",
            &format!("{boxes}@1"),
            "--remote",
            &url,
            "--db",
            &local_db,
        ],
        &[],
    );
    assert!(
        out.contains("fetched 0 record(s)") && out.contains("6 already stored"),
        "{out}"
    );
    let out = ultraport(
        &[
            "tabularium",
            "fetch",
            "999",
            "--remote",
            &url,
            "--db",
            &local_db,
        ],
        &[],
    );
    assert!(!out.status.success());
    assert!(
        text(&out.stderr).contains("gave up after"),
        "{}",
        text(&out.stderr)
    );
}

/// A channel whose `lib/Block` declares an Interface (`Block.interface`): `size` (float 0.5 in
/// [0.1, 2]) and `shade` (int 1). Root instances one Block with the defaults and one with `size`
/// set to `size` (the `UM_PARAM_lib_Block_size` id of the legion header).
fn interface_channel(dir: &Path, size: &str) -> std::path::PathBuf {
    let ch = dir.join("iface");
    let lib = ch.join("lib");
    std::fs::create_dir_all(&lib).expect("mkdir");
    std::fs::write(
        ch.join("channel.toml"),
        "number = 93\ntitle = \"interface\"\nroot = \"lib/Root\"\nwidth = 160\nheight = 80\nfps = 10.0\n",
    )
    .expect("toml");
    std::fs::write(
        lib.join("Block.interface"),
        "[[param]]\nname = \"size\"\ndefault = 0.5\nrange = [0.1, 2.0]\ndescription = \"half the side (m)\"\n\n[[param]]\nname = \"shade\"\ndefault = 1\ndescription = \"1: red, 0: blue\"\n",
    )
    .expect("interface");
    std::fs::write(
        lib.join("Root.c"),
        format!(
            r#"
#include "ali.h"
#include "lib.h"
void _new_() {{
    u32 cam = ALI_SgCreateNode(UM_SG_CAMERA);
    ALI_SgCamera(cam, 0, -10, 0, 0, 0, 0, 40.0);
    ALI_SgInitialize(cam);
    ALI_SgAttach(cam, UM_SG_ROOT);
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Block, true, -2, 0, 0);
    ALI_SetTabulaParamFloat(UM_PARAM_lib_Block_size, {size});
    ALI_InstanceTranslatedCellula(UM_TAB_lib_Block, true, 2, 0, 0);
}}
"#
        ),
    )
    .expect("root");
    std::fs::write(
        lib.join("Block.c"),
        r#"
#include "ali.h"
#include "lib.h"
void _new_() {
    f64 h = ALI_GetTabulaParamFloat(UM_PARAM_lib_Block_size);
    f32 red = (f32)ALI_GetTabulaParamInt(UM_PARAM_lib_Block_shade);
    u32 prims = ALI_SgCreateNode(UM_SG_PRIMITIVES);
    u32 mesh = ALI_SgCreateNode(UM_SG_MESH);
    u32 material = ALI_SgCreateNode(UM_SG_MATERIAL);
    ALI_SgAddVertex(prims, -h, 0, -h, 0, -1, 0, 0, 1);
    ALI_SgAddVertex(prims, h, 0, -h, 0, -1, 0, 1, 1);
    ALI_SgAddVertex(prims, h, 0, h, 0, -1, 0, 1, 0);
    ALI_SgAddVertex(prims, -h, 0, h, 0, -1, 0, 0, 0);
    ALI_SgAddTriangle(prims, 0, 1, 2);
    ALI_SgAddTriangle(prims, 0, 2, 3);
    ALI_SgInitialize(prims);
    ALI_SgMaterialColor(material, UM_SG_AMBIENT, 0, 0, 0, 1);
    ALI_SgMaterialColor(material, UM_SG_DIFFUSE, 0, 0, 0, 1);
    ALI_SgMaterialColor(material, UM_SG_EMISSIVE, red, 0, 1 - red, 1);
    ALI_SgInitialize(material);
    ALI_SgInitialize(mesh);
    ALI_SgAttach(material, mesh);
    ALI_SgAttach(prims, mesh);
    ALI_SgAttach(mesh, UM_SG_CELLULA);
}
"#,
    )
    .expect("block");
    ch
}

/// Seed T2 on the command line: a legion folder's `Name.interface` is stored with the tabula
/// (`tabularium show` lists it) and defines `UM_PARAM_*` ids in the legion header; a played tabula
/// reads its declared defaults, the instancing tabula overrides them, and a value out of range stops
/// the instancing tabula with the parameter's name and the source line.
#[test]
fn declared_parameters_have_defaults_overrides_and_ranges() {
    let dir = scratch("interface");
    let ch = interface_channel(&dir, "1.5");
    let out = dir.join("frames");
    run_ok(&["play", &s(&ch), "--frames", "1", "--out", &s(&out)], &[]);
    let img = image::open(out.join("frame-0000.png"))
        .expect("frame")
        .to_rgba8();
    let (w, h) = (img.width(), img.height());
    let red = |x0: u32, x1: u32| {
        (x0..x1)
            .flat_map(|x| (0..h).map(move |y| (x, y)))
            .filter(|&(x, y)| img.get_pixel(x, y)[0] > 200)
            .count()
    };
    let (left, right) = (red(0, w / 2), red(w / 2, w));
    eprintln!("red pixels: default block {left}, overridden block {right}");
    // Both red (shade's default 1); the overridden one three times as wide: nine times the area.
    assert!(left > 20, "the default block: {left} px");
    let ratio = right as f64 / left as f64;
    assert!((7.0..=11.0).contains(&ratio), "area ratio {ratio}");
    // Stored with the legion, listed by show, named in the header.
    let db = dir.join("store.redb");
    run_ok(
        &["legion", "build", &s(&ch.join("lib")), "--db", &s(&db)],
        &[],
    );
    let show = run_ok(&["tabularium", "show", "lib/Block", "--db", &s(&db)], &[]);
    assert!(show.contains("interface: 2 parameter(s)"), "{show}");
    assert!(
        show.contains("size: float = 0.5 in [0.1, 2]  half the side (m)"),
        "{show}"
    );
    assert!(show.contains("shade: int = 1"), "{show}");
    let header = run_ok(&["legion", "header", "lib", "--db", &s(&db)], &[]);
    assert!(
        header.contains("#define UM_PARAM_lib_Block_size 1000u"),
        "{header}"
    );
    // Out of range: refused with the parameter's name, at the instancing call.
    let bad = interface_channel(&dir.join("bad"), "5.0");
    let run = ultraport(
        &[
            "play",
            &s(&bad),
            "--frames",
            "1",
            "--out",
            &s(&dir.join("bad-out")),
        ],
        &[],
    );
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(
        err.contains("parameter `size` of lib/Block = 5 is outside its range [0.1, 2]"),
        "{err}"
    );
    assert!(err.contains("Root.c:"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // A malformed Interface names its file and line.
    std::fs::write(
        ch.join("lib/Block.interface"),
        "[[param]]\nname = \"size\"\ndefault = 9.0\nrange = [0.1, 2.0]\n",
    )
    .expect("write");
    let run = ultraport(&["play", &s(&ch), "--frames", "1", "--out", &s(&out)], &[]);
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(
        err.contains("Block.interface:1: `size`: the default 9 is outside its range [0.1, 2]"),
        "{err}"
    );
}

/// Seed T4 on the command line: `legion build` of a channel folder stores the channel; `play 2`
/// plays it from the store (the same frames as from the folder) and replays; `play 2 --remote URL`
/// into an empty store fetches the channel's closure from a real Primum Tabularium on loopback and
/// plays, and plays again once the server is gone. A number not in the store, and a server that is
/// gone before anything was fetched, are clear errors that leave the store as it was.
#[test]
fn channels_play_from_the_store_and_from_a_primum_tabularium() {
    let dir = scratch("stored-channel");
    let server_db = dir.join("server.redb");
    let built = run_ok(
        &[
            "legion",
            "build",
            "channels/002-gallery",
            "--db",
            &s(&server_db),
        ],
        &[],
    );
    assert!(
        built.contains("stored as") && built.contains("channel_2/Channel"),
        "{built}"
    );
    let again = run_ok(
        &[
            "legion",
            "build",
            "channels/002-gallery",
            "--db",
            &s(&server_db),
        ],
        &[],
    );
    assert!(
        again.contains("nothing written") && again.contains(", unchanged"),
        "{again}"
    );
    let frames = |args: &[&str], out: &Path| {
        let mut all = args.to_vec();
        let o = s(out);
        all.extend([
            "--frames", "2", "--width", "240", "--height", "135", "--out", &o,
        ]);
        run_ok(&all, &[]);
        (0..2)
            .map(|i| {
                image::open(out.join(format!("frame-{i:04}.png")))
                    .expect("frame")
                    .to_rgba8()
            })
            .collect::<Vec<_>>()
    };
    let from_folder = frames(&["play", "channels/002-gallery"], &dir.join("folder"));
    let from_store = frames(&["play", "2", "--db", &s(&server_db)], &dir.join("store"));
    assert!(
        from_folder == from_store,
        "the stored channel plays the folder's frames"
    );
    // Recorded from the store, replayed from it.
    let log = dir.join("stored.ermes");
    run_ok(
        &[
            "play",
            "2",
            "--db",
            &s(&server_db),
            "--frames",
            "2",
            "--record",
            &s(&log),
        ],
        &[],
    );
    let check = run_ok(&["replay", &s(&log), "--check"], &[]);
    assert!(check.contains("replay matches"), "{check}");
    // Not in the store.
    let run = ultraport(
        &[
            "play",
            "9",
            "--db",
            &s(&server_db),
            "--out",
            &s(&dir.join("x")),
        ],
        &[],
    );
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(err.contains("channel 9 is not in the store"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    // From a Primum Tabularium into an empty store, then offline.
    let local_db = dir.join("local.redb");
    let server = serve(&s(&server_db));
    let url = server.url.clone();
    let fetched = frames(
        &["play", "2", "--db", &s(&local_db), "--remote", &url],
        &dir.join("fetched"),
    );
    assert!(
        fetched == from_folder,
        "the fetched channel plays the same frames"
    );
    drop(server);
    let offline = frames(&["play", "2", "--db", &s(&local_db)], &dir.join("offline"));
    assert!(offline == from_folder, "offline, from what was fetched");
    let verify = run_ok(&["tabularium", "verify", "--db", &s(&local_db)], &[]);
    assert!(verify.contains(": 0 problem(s)"), "{verify}");
    // The server is gone: a clear error naming it, and the store keeps nothing half-fetched.
    let empty_db = dir.join("empty.redb");
    let run = ultraport(
        &[
            "play",
            "2",
            "--db",
            &s(&empty_db),
            "--remote",
            &url,
            "--out",
            &s(&dir.join("y")),
        ],
        &[],
    );
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(
        err.contains("fetching channel 2 from") && err.contains(&url),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    let ls = run_ok(&["tabularium", "ls", "--db", &s(&empty_db)], &[]);
    assert!(!ls.contains("channel_2/Channel"), "{ls}");
}

/// A server that goes away mid-fetch: a loopback listener that answers every request with the start
/// of a record answer (the protocol's headers, a body of 4096 bytes promised, 100 sent) and hangs up. `play 2 --remote`
/// retries a bounded number of times, then fails with a clear error naming the server, and the
/// local store keeps nothing of the channel.
#[test]
fn a_server_that_goes_away_mid_fetch_is_a_clear_error() {
    use std::io::{Read, Write};
    let listener = std::net::TcpListener::bind("127.0.0.1:0").expect("bind");
    let url = format!("http://{}", listener.local_addr().expect("addr"));
    let served = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let count = served.clone();
    std::thread::spawn(move || {
        for stream in listener.incoming() {
            let Ok(mut s) = stream else { continue };
            let mut buf = [0u8; 4096];
            let _ = s.read(&mut buf);
            let serial = String::from_utf8_lossy(&buf)
                .split('/')
                .nth(3)
                .unwrap_or("0")
                .to_string();
            let head = format!(
                "HTTP/1.1 200 OK\r\ncontent-type: application/octet-stream\r\ncontent-length: 4096\r\nx-tabula-serial: {serial}\r\nx-tabula-version: 1\r\nx-tabula-sha256: {}\r\n\r\n",
                "ab".repeat(32)
            );
            let _ = s.write_all(head.as_bytes());
            let _ = s.write_all(&[0x55; 100]);
            let _ = s.flush();
            count.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            // Dropped here: the connection closes with 3996 bytes still owed.
        }
    });
    let dir = scratch("mid-fetch");
    let db = dir.join("local.redb");
    let run = ultraport(
        &[
            "play",
            "2",
            "--db",
            &s(&db),
            "--remote",
            &url,
            "--out",
            &s(&dir.join("f")),
        ],
        &[],
    );
    assert!(!run.status.success());
    let err = text(&run.stderr);
    assert!(
        err.contains("fetching channel 2 from") && err.contains(&url),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
    let attempts = served.load(std::sync::atomic::Ordering::SeqCst);
    assert!(
        (2..=10).contains(&attempts),
        "retried a bounded number of times: {attempts}"
    );
    let ls = run_ok(&["tabularium", "ls", "--db", &s(&db)], &[]);
    assert!(!ls.contains("channel_2"), "{ls}");
    assert!(!dir.join("f/frame-0000.png").exists());
}
