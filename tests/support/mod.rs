//! Shared helpers of the whole-system tests.

// Each test crate uses its own subset of the helpers.
#![allow(dead_code)]

pub mod gltf;
pub mod image_compare;
pub mod snapshot;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh, empty scratch folder under the target directory.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("create scratch folder");
    dir
}

/// Runs the `ultraport` binary with `args` from the repository root. Its caches (the SH store)
/// go under the target directory, never the user's home (`envs` may say otherwise).
pub fn ultraport(args: &[&str], envs: &[(&str, &str)]) -> Output {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_ultraport"));
    cmd.current_dir(root()).args(args);
    cmd.env(
        "XDG_CACHE_HOME",
        PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("xdg-cache"),
    );
    for (k, v) in envs {
        cmd.env(k, v);
    }
    cmd.output().expect("run ultraport")
}

pub fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

/// Copies a folder tree (for building variants of a channel in a scratch folder).
pub fn copy_tree(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for entry in std::fs::read_dir(from).expect("read_dir") {
        let entry = entry.expect("entry");
        let target = to.join(entry.file_name());
        if entry.path().is_dir() {
            copy_tree(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).expect("copy");
        }
    }
}

/// Runs `ultraport` (see [`ultraport`]) and returns its stdout, failing with its stderr.
pub fn run_ok(args: &[&str], envs: &[(&str, &str)]) -> String {
    let out = ultraport(args, envs);
    assert!(
        out.status.success(),
        "ultraport {args:?} failed:\n{}\n{}",
        text(&out.stdout),
        text(&out.stderr)
    );
    text(&out.stdout)
}

/// `ultraport tabularium serve` on a free port (`--addr 127.0.0.1:0`, the URL read from its first
/// line), killed when dropped.
pub struct Served {
    child: std::process::Child,
    pub url: String,
    // Kept open: the server's stdout must not become a broken pipe.
    _stdout: std::io::BufReader<std::process::ChildStdout>,
}

impl Drop for Served {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

pub fn serve(db: &str) -> Served {
    use std::io::BufRead;
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_ultraport"))
        .current_dir(root())
        .args(["tabularium", "serve", "--db", db, "--addr", "127.0.0.1:0"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawn ultraport tabularium serve");
    let mut stdout = std::io::BufReader::new(child.stdout.take().expect("stdout"));
    let mut line = String::new();
    stdout.read_line(&mut line).expect("read the first line");
    let url = line
        .trim()
        .strip_prefix("listening on ")
        .unwrap_or_else(|| panic!("serve printed {line:?}"))
        .to_string();
    let served = Served {
        child,
        url,
        _stdout: stdout,
    };
    // Wait until it accepts (bounded).
    let addr = served.url.trim_start_matches("http://").to_string();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(10);
    while std::net::TcpStream::connect(&addr).is_err() {
        assert!(
            std::time::Instant::now() < deadline,
            "{addr} never accepted"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    served
}
