//! `play --bus nats://…`: the Nucleus's scene-graph stream through a real `nats-server` (Debian
//! package, started here on a free loopback port with token authorisation) draws what in-process
//! playback draws, records the same session, and a server that is down or refuses the credential
//! is a clear error before anything is played.

use std::net::TcpStream;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use crate::support;

use support::{scratch, text, ultraport};

/// A `nats-server` child; killed when dropped.
pub(super) struct Server {
    child: Child,
    pub(super) port: u16,
    /// The server's HTTP monitoring port (`/varz`).
    monitor: u16,
}

impl Server {
    /// The messages the server has received so far (`in_msgs` of its `/varz`).
    fn messages_in(&self) -> u64 {
        use std::io::{Read, Write};
        let mut c = TcpStream::connect(("127.0.0.1", self.monitor)).expect("monitor");
        c.write_all(b"GET /varz HTTP/1.0\r\nHost: localhost\r\n\r\n")
            .expect("request");
        let mut body = String::new();
        c.read_to_string(&mut body).expect("varz");
        let at = body.find("\"in_msgs\":").expect("in_msgs in /varz") + 10;
        body[at..]
            .trim_start()
            .split(|c: char| !c.is_ascii_digit())
            .next()
            .and_then(|n| n.parse().ok())
            .expect("a count")
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

pub(super) const TOKEN: &str = "bus-test-token";

/// A server with token authorisation on a free port of its own.
pub(super) fn server(dir: &Path) -> Server {
    server_with(dir, &format!("authorization {{ token: \"{TOKEN}\" }}"))
}

/// A server on a free port of its own with `authorization` (a nats-server configuration block).
pub(super) fn server_with(dir: &Path, authorization: &str) -> Server {
    let bin = ["/usr/sbin/nats-server", "/usr/bin/nats-server"]
        .into_iter()
        .find(|p| Path::new(p).exists())
        .expect("nats-server is not installed: run scripts/setup.sh (Debian package nats-server)");
    for _ in 0..5 {
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .expect("a free port")
            .port();
        let monitor = std::net::TcpListener::bind("127.0.0.1:0")
            .and_then(|l| l.local_addr())
            .expect("a free port")
            .port();
        let conf = dir.join(format!("nats-{port}.conf"));
        std::fs::write(
            &conf,
            format!("listen: 127.0.0.1:{port}\nhttp: 127.0.0.1:{monitor}\n{authorization}\n"),
        )
        .expect("conf");
        let mut child = Command::new(bin)
            .arg("-c")
            .arg(&conf)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .expect("start nats-server");
        let t = Instant::now();
        while TcpStream::connect(("127.0.0.1", port)).is_err() && t.elapsed().as_secs() < 10 {
            std::thread::sleep(Duration::from_millis(20));
        }
        std::thread::sleep(Duration::from_millis(100));
        // Another test's server may have taken the port meanwhile: ours has then exited.
        if matches!(child.try_wait(), Ok(None)) {
            return Server {
                child,
                port,
                monitor,
            };
        }
    }
    panic!("no nats-server could listen");
}

fn frames(dir: &Path) -> Vec<Vec<u8>> {
    let mut names: Vec<_> = std::fs::read_dir(dir)
        .expect("frames")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "png"))
        .collect();
    names.sort();
    names
        .iter()
        .map(|p| std::fs::read(p).expect("frame"))
        .collect()
}

/// `ultraport ARGS` started with the test's token, its output piped.
pub(super) fn spawn(args: &[&str]) -> std::io::Result<Child> {
    spawn_with(args, &[("ULTRAPORT_NATS_TOKEN", TOKEN)])
}

/// `ultraport ARGS` started with the environment `env` (credentials), its output piped.
pub(super) fn spawn_with(args: &[&str], env: &[(&str, &str)]) -> std::io::Result<Child> {
    Command::new(env!("CARGO_BIN_EXE_ultraport"))
        .current_dir(support::root())
        .args(args)
        .envs(env.iter().copied())
        .env(
            "XDG_CACHE_HOME",
            Path::new(env!("CARGO_TARGET_TMPDIR")).join("xdg-cache"),
        )
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
}

/// An `ultraport watch` child writing to `out` (with `--join` when `join`), once it says it is
/// listening.
fn watch(url: &str, out: &Path, join: bool) -> Child {
    watch_with(url, out, if join { &["--join"] } else { &[] })
}

/// An `ultraport watch` child writing to `out`, with `extra` arguments, once it says it is
/// listening.
pub(super) fn watch_with(url: &str, out: &Path, extra: &[&str]) -> Child {
    watch_as(url, out, extra, &[("ULTRAPORT_NATS_TOKEN", TOKEN)])
}

/// As [`watch_with`], with the environment `env` (credentials).
pub(super) fn watch_as(url: &str, out: &Path, extra: &[&str], env: &[(&str, &str)]) -> Child {
    use std::io::{BufRead, BufReader};
    let out = out.to_string_lossy().into_owned();
    let mut args = vec!["watch", "--bus", url, "--out", &out, "--timeout", "60"];
    args.extend(extra);
    let mut child = spawn_with(&args, env).expect("start watch");
    let mut line = String::new();
    BufReader::new(child.stdout.as_mut().expect("stdout"))
        .read_line(&mut line)
        .expect("watch's first line");
    assert!(line.starts_with("watch: listening on"), "{line}");
    child
}

#[test]
fn play_over_nats_draws_and_records_what_in_process_playback_does() {
    let dir = scratch("play-bus");
    let s = server(&dir);
    let url = format!("nats://127.0.0.1:{}", s.port);
    let s_ = |p: &Path| p.to_string_lossy().into_owned();
    // The orrery: moving cellulae, so every frame sends scene-graph messages.
    let play = |name: &str, bus: Option<&str>, token: &str| {
        let out = dir.join(name);
        let log = dir.join(format!("{name}.ermes"));
        let mut args = vec![
            "play".to_string(),
            "channels/003-orrery".into(),
            "--frames".into(),
            "4".into(),
            "--size".into(),
            "160x90".into(),
            "--out".into(),
            s_(&out),
            "--record".into(),
            s_(&log),
        ];
        if let Some(b) = bus {
            args.extend(["--bus".to_string(), b.to_string()]);
        }
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = ultraport(&args, &[("ULTRAPORT_NATS_TOKEN", token)]);
        (o, out, log)
    };
    let (o, local, local_log) = play("local", None, "");
    assert!(o.status.success(), "{}", text(&o.stderr));
    let before = s.messages_in();
    let (o, remote, remote_log) = play("remote", Some(&url), TOKEN);
    assert!(o.status.success(), "{}", text(&o.stderr));
    // The server carried them: as many messages as play says went through it (and the probe of
    // the subscription).
    let err = text(&o.stderr);
    let relayed: u64 = err
        .lines()
        .find_map(|l| l.strip_prefix("bus: "))
        .and_then(|l| l.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no bus summary: {err}"));
    assert!(relayed > 20, "{err}");
    let carried = s.messages_in() - before;
    assert!(
        (relayed..=relayed + 2).contains(&carried),
        "the server carried {carried} messages, play relayed {relayed}"
    );
    let (a, b) = (frames(&local), frames(&remote));
    assert_eq!(a.len(), 4);
    assert!(
        a == b,
        "the frames drawn over NATS differ from in-process playback"
    );
    assert_eq!(
        std::fs::read(&local_log).expect("log"),
        std::fs::read(&remote_log).expect("log"),
        "the recorded sessions differ"
    );
    // A refused credential, and a server that is not there: errors naming the URL, nothing drawn.
    let (o, out, _) = play("refused", Some(&url), "wrong-token");
    assert!(!o.status.success());
    let err = text(&o.stderr);
    assert!(err.contains(&format!("--bus {url}")), "{err}");
    assert!(
        !out.join("frame-0000.png").exists(),
        "a frame was drawn: {err}"
    );
    drop(s);
    let (o, _, _) = play("down", Some(&url), TOKEN);
    assert!(!o.status.success());
    let err = text(&o.stderr);
    assert!(
        err.contains(&format!("--bus {url}")) && err.contains("connect"),
        "{err}"
    );
}

#[test]
fn a_served_world_is_drawn_by_watchers_in_other_processes() {
    let dir = scratch("play-serve");
    let s = server(&dir);
    let url = format!("nats://127.0.0.1:{}", s.port);
    let s_ = |p: &Path| p.to_string_lossy().into_owned();
    let local = dir.join("local");
    let o = ultraport(
        &[
            "play",
            "channels/003-orrery",
            "--frames",
            "5",
            "--size",
            "160x90",
            "--out",
            &s_(&local),
        ],
        &[],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    // Two watchers, each listening before the world starts.
    let watchers: Vec<(Child, std::path::PathBuf)> = (0..2)
        .map(|k| {
            let out = dir.join(format!("watch{k}"));
            (watch(&url, &out, false), out)
        })
        .collect();
    let o = ultraport(
        &[
            "play",
            "channels/003-orrery",
            "--frames",
            "5",
            "--size",
            "160x90",
            "--bus",
            &url,
            "--serve",
        ],
        &[("ULTRAPORT_NATS_TOKEN", TOKEN)],
    );
    assert!(o.status.success(), "{}", text(&o.stderr));
    let want = frames(&local);
    assert_eq!(want.len(), 5);
    for (child, out) in watchers {
        let o = child.wait_with_output().expect("watch");
        let said = format!("{}{}", text(&o.stdout), text(&o.stderr));
        assert!(o.status.success(), "{said}");
        assert!(
            said.contains("watched 5 of 5 frames") && said.contains("matches the world's"),
            "{said}"
        );
        assert!(frames(&out) == want, "a watcher drew other frames: {said}");
    }
    // Nobody serving: a watcher says so instead of waiting for ever.
    let o = ultraport(
        &[
            "watch",
            "--bus",
            &url,
            "--out",
            &s_(&dir.join("idle")),
            "--timeout",
            "1",
        ],
        &[("ULTRAPORT_NATS_TOKEN", TOKEN)],
    );
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("nothing came from"),
        "{}",
        text(&o.stderr)
    );
}

/// A watcher that joins a served world while it runs (`watch --join`) gets the session so far from
/// the world, and draws every following frame exactly as in-process playback and a watcher there
/// from the start do; the world counts the join, and a join with no world running is a clear
/// error.
#[test]
fn a_watcher_joining_a_running_world_draws_the_frames_that_follow() {
    let dir = scratch("play-join");
    let s = server(&dir);
    let url = format!("nats://127.0.0.1:{}", s.port);
    let s_ = |p: &Path| p.to_string_lossy().into_owned();
    let run = ["channels/003-orrery", "--frames", "300", "--size", "160x90"];
    let local = dir.join("local");
    let mut args = vec!["play"];
    args.extend(run);
    let local_s = s_(&local);
    args.extend(["--out", &local_s]);
    let o = ultraport(&args, &[]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let early_out = dir.join("early");
    let early = watch(&url, &early_out, false);
    // A served world is live: 300 frames at 50 per second take six seconds.
    let mut args = vec!["play"];
    args.extend(run);
    args.extend(["--bus", &url, "--serve"]);
    let world = spawn(&args).expect("start the world");
    // Join once the early watcher has drawn frame 10.
    let t = Instant::now();
    while !early_out.join("frame-0010.png").exists() {
        assert!(t.elapsed().as_secs() < 60, "the early watcher drew nothing");
        std::thread::sleep(Duration::from_millis(20));
    }
    let late_out = dir.join("late");
    let late = watch(&url, &late_out, true);
    let o = world.wait_with_output().expect("the world");
    let said = text(&o.stderr);
    assert!(o.status.success(), "{said}");
    assert!(said.contains("1 late joins answered"), "{said}");
    let want = frames(&local);
    assert_eq!(want.len(), 300);
    let o = early.wait_with_output().expect("watch");
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert!(
        frames(&early_out) == want,
        "the early watcher drew other frames"
    );
    let o = late.wait_with_output().expect("watch --join");
    let said = format!("{}{}", text(&o.stdout), text(&o.stderr));
    assert!(o.status.success(), "{said}");
    assert!(
        said.contains("watch: joined after") && said.contains("matches the world's"),
        "{said}"
    );
    let mut drawn: Vec<_> = std::fs::read_dir(&late_out)
        .expect("frames")
        .map(|e| e.expect("entry").path())
        .collect();
    drawn.sort();
    let first = drawn.first().expect("the late watcher drew frames");
    assert!(
        drawn.len() >= 10 && drawn.len() < 290,
        "{} frames from {}: {said}",
        drawn.len(),
        first.display()
    );
    for p in &drawn {
        let name = p.file_name().expect("name");
        let same = std::fs::read(local.join(name)).expect("the same frame played in process");
        assert!(
            std::fs::read(p).expect("frame") == same,
            "{} differs",
            p.display()
        );
    }
    // No world running: the join says so.
    let o = ultraport(
        &[
            "watch",
            "--bus",
            &url,
            "--out",
            &s_(&dir.join("nobody")),
            "--timeout",
            "1",
            "--join",
        ],
        &[("ULTRAPORT_NATS_TOKEN", TOKEN)],
    );
    assert!(!o.status.success());
    assert!(
        text(&o.stderr).contains("answered the join"),
        "{}",
        text(&o.stderr)
    );
}
