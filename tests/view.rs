//! Whole-system test of the desktop viewer (`ultraport view`) under Xvfb with the software Vulkan
//! driver: it opens on channel 3, real X key events from `xdotool` walk the ultranaut towards the
//! brick, the last frame is written to a PNG and shows the brick larger than the channel's first
//! frame, the session is recorded and `replay --check` repeats it, and the viewer exits cleanly.
//! With no display it says so and points to `play`.

mod support;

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

fn xvfb() -> Xvfb {
    let n = 90 + std::process::id() % 400;
    let display = format!(":{n}");
    let child = Command::new("Xvfb")
        .args([
            display.as_str(),
            "-screen",
            "0",
            "1280x800x24",
            "-nolisten",
            "tcp",
        ])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("Xvfb (Debian `xvfb`, installed by scripts/setup.sh)");
    let socket = format!("/tmp/.X11-unix/X{n}");
    let deadline = Instant::now() + Duration::from_secs(10);
    while !std::path::Path::new(&socket).exists() {
        assert!(Instant::now() < deadline, "Xvfb never came up on {display}");
        std::thread::sleep(Duration::from_millis(50));
    }
    Xvfb { child, display }
}

fn red_pixels(path: &std::path::Path) -> usize {
    let img = image::open(path).expect("png").to_rgba8();
    img.pixels()
        .filter(|p| {
            i32::from(p[0]) > i32::from(p[1]) + 40 && i32::from(p[0]) > i32::from(p[2]) + 40
        })
        .count()
}

#[test]
fn the_viewer_opens_moves_with_keys_records_and_exits() {
    let x = xvfb();
    let dir = scratch("view");
    let (log, shot) = (dir.join("view.ermes"), dir.join("last.png"));
    let mut viewer = Command::new(env!("CARGO_BIN_EXE_ultraport"))
        .current_dir(root())
        .env("DISPLAY", &x.display)
        .env_remove("WAYLAND_DISPLAY")
        .args([
            "view",
            "channels/003-orrery",
            "--frames",
            "90",
            "--record",
            &log.to_string_lossy(),
            "--screenshot",
            &shot.to_string_lossy(),
        ])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawn the viewer");
    // Wait for its window, focus it, and press W three times (real X events through XTEST).
    let xdotool = |args: &[&str]| {
        Command::new("xdotool")
            .env("DISPLAY", &x.display)
            .args(args)
            .output()
            .expect("xdotool (Debian `xdotool`, installed by scripts/setup.sh)")
    };
    let found = xdotool(&["search", "--sync", "--name", "Ultraport"]);
    let window = text(&found.stdout)
        .lines()
        .next()
        .unwrap_or_default()
        .to_string();
    assert!(
        !window.is_empty(),
        "no viewer window: {}",
        text(&found.stderr)
    );
    let keys = xdotool(&[
        "windowfocus",
        "--sync",
        &window,
        "key",
        "w",
        "sleep",
        "0.3",
        "key",
        "w",
        "sleep",
        "0.3",
        "key",
        "w",
    ]);
    assert!(keys.status.success(), "{}", text(&keys.stderr));
    let deadline = Instant::now() + Duration::from_secs(240);
    let status = loop {
        if let Some(s) = viewer.try_wait().expect("wait") {
            break s;
        }
        assert!(Instant::now() < deadline, "the viewer did not exit");
        std::thread::sleep(Duration::from_millis(100));
    };
    let out = viewer.wait_with_output().expect("output");
    assert!(
        status.success(),
        "{}\n{}",
        text(&out.stdout),
        text(&out.stderr)
    );
    assert!(
        text(&out.stdout).contains("viewed 90 frame(s)"),
        "{}",
        text(&out.stdout)
    );
    // The world, moved by the keys: the brick larger than in the channel's first played frame.
    let first = dir.join("played");
    let run = ultraport(
        &[
            "play",
            "channels/003-orrery",
            "--frames",
            "1",
            "--out",
            &first.to_string_lossy(),
        ],
        &[],
    );
    assert!(run.status.success(), "{}", text(&run.stderr));
    let (before, after) = (red_pixels(&first.join("frame-0000.png")), red_pixels(&shot));
    eprintln!("brick pixels: first frame {before}, after three steps {after}");
    assert!(before > 100, "the first frame shows the brick: {before}");
    assert!(
        after > before + 60,
        "three 5 cm steps bring the brick closer: {before} -> {after}"
    );
    // Recorded with its key events, and replayed headless.
    let dump = ultraport(&["replay", &log.to_string_lossy(), "--dump"], &[]);
    let presses = text(&dump.stdout)
        .matches("Input key 87 pressed true")
        .count();
    // Three taps, each recorded (an X server may add an auto-repeat under load).
    assert!((3..=6).contains(&presses), "W presses recorded: {presses}");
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
