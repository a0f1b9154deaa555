//! Whole-system test of the desktop viewer (`ultraport view`) under Xvfb with the software Vulkan
//! driver: it opens on channel 3; real X events from `xdotool` walk the channel's ultranaut tabula
//! towards the brick, take the camera and fly it closer, click the brick (its tabula is inspected),
//! resize, minimise and restore the window (GPU memory stays flat), and give the camera back; the
//! screenshots show the world moved with the input, the session is recorded and `replay --check`
//! repeats it, and the viewer exits cleanly. With no display it says so and points to `play`.

use crate::support;

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

use support::{root, scratch, text, ultraport};

/// An X server of its own on display `:N`, stopped on drop.
struct Xvfb {
    child: std::process::Child,
    display: String,
}

impl Drop for Xvfb {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// The viewer tests run one at a time: each drives a software-rendered window against timed input,
/// and two at once on a small machine coalesce its resize events.
static ONE_VIEWER: std::sync::Mutex<()> = std::sync::Mutex::new(());

fn xvfb() -> Xvfb {
    use std::io::BufRead;
    // `-displayfd 1`: Xvfb picks a free display and writes its number, so tests run side by side.
    let mut child = Command::new("Xvfb")
        .args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "1280x800x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("Xvfb (Debian `xvfb`, installed by scripts/setup.sh)");
    let mut line = String::new();
    let stdout = child.stdout.take().expect("Xvfb's stdout");
    std::io::BufReader::new(stdout)
        .read_line(&mut line)
        .expect("Xvfb writes its display number");
    let n: u32 = line
        .trim()
        .parse()
        .unwrap_or_else(|_| panic!("Xvfb wrote {line:?}"));
    let display = format!(":{n}");
    let socket = format!("/tmp/.X11-unix/X{n}");
    let deadline = Instant::now() + Duration::from_secs(10);
    while !std::path::Path::new(&socket).exists() {
        assert!(Instant::now() < deadline, "Xvfb never came up on {display}");
        std::thread::sleep(Duration::from_millis(50));
    }
    Xvfb { child, display }
}

/// The share of an image's pixels that are the brick's red.
fn red_share(path: &std::path::Path) -> f64 {
    let img = image::open(path).expect("png").to_rgba8();
    let red = img
        .pixels()
        .filter(|p| {
            i32::from(p[0]) > i32::from(p[1]) + 40 && i32::from(p[0]) > i32::from(p[2]) + 40
        })
        .count();
    red as f64 / f64::from(img.width() * img.height())
}

/// The "world WxH: GPU memory N bytes (…) for the world, M bytes for the window" lines the viewer
/// prints after each resize of the world: (size, N, M).
fn memory_by_size(stdout: &str) -> Vec<(String, u64, u64)> {
    stdout
        .lines()
        .filter_map(|l| {
            let rest = l.strip_prefix("world ")?;
            let (size, rest) = rest.split_once(": GPU memory ")?;
            let world = rest.split_whitespace().next()?.parse().ok()?;
            let (_, window) = rest.split_once("for the world, ")?;
            let window = window.split_whitespace().next()?.parse().ok()?;
            Some((size.to_string(), world, window))
        })
        .collect()
}

#[test]
fn the_viewer_flies_inspects_resizes_records_and_exits() {
    let _one = ONE_VIEWER
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let x = xvfb();
    let dir = scratch("view");
    let (log, shot) = (dir.join("view.ermes"), dir.join("last.png"));
    let channel = root().join("channels/003-orrery");
    // Run in the scratch folder: F12 screenshots land there.
    let mut viewer = Command::new(env!("CARGO_BIN_EXE_ultraport"))
        .current_dir(&dir)
        .env("DISPLAY", &x.display)
        .env_remove("WAYLAND_DISPLAY")
        .env("XDG_DATA_HOME", dir.join("data"))
        .args([
            "view",
            &channel.to_string_lossy(),
            "--record",
            &log.to_string_lossy(),
            "--screenshot",
            &shot.to_string_lossy(),
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn the viewer");
    // Its output line by line as it comes, so the test can wait for what it asked.
    let (lines_tx, lines) = std::sync::mpsc::channel::<String>();
    let reader = {
        use std::io::BufRead;
        let out = viewer.stdout.take().expect("the viewer's stdout");
        std::thread::spawn(move || {
            let mut all = String::new();
            for line in std::io::BufReader::new(out).lines().map_while(Result::ok) {
                all.push_str(&line);
                all.push('\n');
                let _ = lines_tx.send(line);
            }
            all
        })
    };
    // Waits (bounded) for a line of the viewer's starting with `prefix`.
    let wait_for = |prefix: &str| {
        let deadline = Instant::now() + Duration::from_secs(60);
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            match lines.recv_timeout(left) {
                Ok(l) if l.starts_with(prefix) => return,
                Ok(_) => {}
                Err(e) => panic!("waiting for `{prefix}` from the viewer: {e}"),
            }
        }
    };
    let xdotool = |args: &[&str]| {
        let out = Command::new("xdotool")
            .env("DISPLAY", &x.display)
            .args(args)
            .output()
            .expect("xdotool (Debian `xdotool`, installed by scripts/setup.sh)");
        assert!(
            out.status.success(),
            "xdotool {args:?}: {}",
            text(&out.stderr)
        );
        out
    };
    let found = xdotool(&["search", "--sync", "--name", "Ultraport"]);
    let window = text(&found.stdout)
        .lines()
        .next()
        .unwrap_or_default()
        .to_string();
    assert!(!window.is_empty(), "no viewer window");
    let w = window.as_str();
    // Real X events through XTEST: three W taps go to the channel's ultranaut tabula; then Tab takes
    // the camera, W held flies it towards the brick, F12 writes what it sees, a click on the brick
    // inspects its tabula.
    xdotool(&["windowfocus", "--sync", w, "sleep", "2"]);
    xdotool(&[
        "key", "w", "sleep", "0.4", "key", "w", "sleep", "0.4", "key", "w",
    ]);
    xdotool(&["sleep", "1", "key", "Tab", "sleep", "0.5", "keydown", "w"]);
    xdotool(&[
        "sleep", "1.2", "keyup", "w", "sleep", "0.5", "key", "F12", "sleep", "0.5",
    ]);
    xdotool(&[
        "mousemove",
        "--window",
        w,
        "240",
        "190",
        "click",
        "1",
        "sleep",
        "0.5",
    ]);
    // Resizes (three times each of two sizes), a minimise and a restore.
    // Each resize waits for the viewer to report the new size's memory (a slow software renderer
    // would otherwise coalesce them).
    while lines.try_recv().is_ok() {}
    for _ in 0..3 {
        for size in [["900", "600"], ["700", "500"]] {
            xdotool(&["windowsize", w, size[0], size[1]]);
            wait_for("world ");
        }
    }
    xdotool(&[
        "windowunmap",
        w,
        "sleep",
        "0.5",
        "windowmap",
        w,
        "sleep",
        "0.5",
    ]);
    // Back to the path (1 s), then quit.
    xdotool(&[
        "windowfocus",
        w,
        "key",
        "Tab",
        "sleep",
        "3",
        "key",
        "Escape",
    ]);
    let deadline = Instant::now() + Duration::from_secs(120);
    let status = loop {
        if let Some(s) = viewer.try_wait().expect("wait") {
            break s;
        }
        assert!(Instant::now() < deadline, "the viewer did not exit");
        std::thread::sleep(Duration::from_millis(100));
    };
    let out = viewer.wait_with_output().expect("output");
    let stdout = reader.join().expect("the reader thread");
    assert!(status.success(), "{stdout}\n{}", text(&out.stderr));
    for line in [
        "ultranaut takes the view",
        "inspect (",
        "ultranaut gives the view back",
        "viewed ",
    ] {
        assert!(stdout.contains(line), "`{line}` missing:\n{stdout}");
    }
    // The brick's tabula, described by the Nucleus.
    assert!(stdout.contains("): orrery/Site serial 0x"), "{stdout}");
    // GPU memory: the same at each size once it has been seen (nothing leaks per resize). The world
    // sizes of the two window sizes depend on the panel's layout, so they are read, not assumed.
    let memory = memory_by_size(&stdout);
    let mut revisited = 0;
    for (size, ..) in &memory {
        let at: Vec<(u64, u64)> = memory
            .iter()
            .filter(|(s, ..)| s == size)
            .map(|m| (m.1, m.2))
            .collect();
        if at.len() >= 3 {
            // The renderer's targets: exactly the same bytes at each visit.
            assert!(
                at[1..].iter().all(|m| m.0 == at[1].0),
                "{size} grows: {at:?}"
            );
            // The window's: egui's vertex buffers may grow once to fit the panels' content (a few
            // hundred bytes), never by a target's worth per resize.
            let grown = at.last().map_or(0, |m| m.1).saturating_sub(at[1].1);
            assert!(grown < 4096, "{size}: the window's memory grows: {at:?}");
            revisited += 1;
        }
    }
    assert!(
        revisited >= 2,
        "two sizes visited three times each: {memory:?}"
    );
    // The world moved with the input: the channel's first frame, the tabula's three steps, the
    // ultranaut's flight (much closer), and back on the path at the end.
    let first = dir.join("played");
    let run = ultraport(
        &[
            "play",
            &channel.to_string_lossy(),
            "--frames",
            "1",
            "--out",
            &first.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let flown = stdout
        .lines()
        .find(|l| l.starts_with("ultraport-") && l.ends_with(".png"))
        .map(|l| dir.join(l))
        .expect("the F12 screenshot");
    let (before, flying, after) = (
        red_share(&first.join("frame-0000.png")),
        red_share(&flown),
        red_share(&shot),
    );
    eprintln!("brick share: first frame {before:.4}, flying {flying:.4}, back {after:.4}");
    assert!(before > 0.001, "the first frame shows the brick: {before}");
    assert!(
        after > before * 1.15,
        "three 5 cm steps bring the brick closer: {before} -> {after}"
    );
    assert!(
        flying > after * 1.5,
        "the flight goes closer still: {flying} vs {after}"
    );
    // Recorded with its keys, pick and views, and replayed headless.
    let dump = text(&ultraport(&["replay", &log.to_string_lossy(), "--dump"], &[]).stdout);
    let presses = dump.matches("Input key 87 pressed true").count();
    // Three taps, each recorded (an X server may add an auto-repeat under load).
    assert!((3..=6).contains(&presses), "W presses recorded: {presses}");
    assert!(dump.contains("PickRequest"), "{dump}");
    assert!(
        dump.contains("SetUltranautView eye"),
        "the flight is recorded"
    );
    assert!(dump.contains("SetUltranautView none"), "and the return");
    let check = ultraport(&["replay", &log.to_string_lossy(), "--check"], &[]);
    assert!(check.status.success(), "{}", text(&check.stderr));
}

#[test]
fn no_display_is_a_clear_error_pointing_to_play() {
    let out = Command::new(env!("CARGO_BIN_EXE_ultraport"))
        .current_dir(root())
        .env_remove("DISPLAY")
        .env_remove("WAYLAND_DISPLAY")
        .args(["view", "channels/003-orrery", "--frames", "1"])
        .output()
        .expect("spawn");
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(
        err.contains("no display") && err.contains("ultraport play"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}

/// `--remote`: with no channel folders and an empty local store, the list holds the Primum
/// Tabularium's channel (from its `/v1/legions`), the viewer opens it, fetches its closure into the
/// local store and plays it; the store keeps it.
#[test]
fn the_viewer_lists_fetches_and_plays_a_primum_tabularium_channel() {
    use support::{run_ok, serve};
    let _one = ONE_VIEWER
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let x = xvfb();
    let dir = scratch("view-remote");
    let s = |p: &std::path::Path| p.to_string_lossy().into_owned();
    let (server_db, local_db) = (dir.join("server.redb"), dir.join("local.redb"));
    let (folders, shot) = (dir.join("no-folders"), dir.join("remote.png"));
    std::fs::create_dir_all(&folders).expect("mkdir");
    run_ok(
        &[
            "legion",
            "build",
            "channels/002-gallery",
            "--db",
            &s(&server_db),
        ],
        &[],
    );
    let server = serve(&s(&server_db));
    let out = Command::new(env!("CARGO_BIN_EXE_ultraport"))
        .current_dir(&dir)
        .env("DISPLAY", &x.display)
        .env_remove("WAYLAND_DISPLAY")
        .args([
            "view",
            "--db",
            &s(&local_db),
            "--remote",
            &server.url,
            "--channels",
            &s(&folders),
            "--frames",
            "30",
            "--screenshot",
            &s(&shot),
        ])
        .output()
        .expect("spawn the viewer");
    let stdout = text(&out.stdout);
    assert!(out.status.success(), "{stdout}\n{}", text(&out.stderr));
    assert!(
        stdout.contains("channel 002 ") && stdout.contains("(Primum Tabularium)"),
        "{stdout}"
    );
    assert!(stdout.contains("viewed 30 frame(s)"), "{stdout}");
    // A rendered world, not a blank frame: many pixels away from the most common colour.
    let img = image::open(&shot).expect("the screenshot").to_rgba8();
    let mut counts = std::collections::HashMap::new();
    img.pixels()
        .for_each(|p| *counts.entry(p.0).or_insert(0usize) += 1);
    let common = counts.values().copied().max().unwrap_or(0);
    let total = (img.width() * img.height()) as usize;
    assert!(
        total - common > total / 5,
        "{} of {total} pixels differ from the background",
        total - common
    );
    drop(server);
    let ls = run_ok(&["tabularium", "ls", "--db", &s(&local_db)], &[]);
    assert!(
        ls.contains("channel_2/Channel"),
        "fetched into the store: {ls}"
    );
}

/// No adapter (the Vulkan loader pointed at no driver): a clear error naming the fix and `play`,
/// no window left behind, no panic.
#[test]
fn no_adapter_is_a_clear_error_pointing_to_play() {
    let _one = ONE_VIEWER
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner);
    let x = xvfb();
    let out = Command::new(env!("CARGO_BIN_EXE_ultraport"))
        .current_dir(root())
        .env("DISPLAY", &x.display)
        .env_remove("WAYLAND_DISPLAY")
        .env("WGPU_BACKEND", "vulkan")
        .env("VK_DRIVER_FILES", "/nonexistent/icd.json")
        .env("VK_ICD_FILENAMES", "/nonexistent/icd.json")
        .args(["view", "channels/003-orrery", "--frames", "1"])
        .output()
        .expect("spawn");
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(
        err.contains("no GPU")
            && err.contains("mesa-vulkan-drivers")
            && err.contains("ultraport play"),
        "{err}"
    );
    assert!(!err.contains("panicked"), "{err}");
}
