//! Data-driven snapshot checks: `check(actual, snapshot_file)` compares text with a committed snapshot
//! and shows the first differing line; `ULTRAPORT_UPDATE_SNAPSHOTS=1` rewrites the snapshot instead.

use std::path::Path;

/// Compares `actual` with the snapshot at `path` (relative to the repository root).
pub fn check(actual: &str, path: &str) {
    let full = super::root().join(path);
    if std::env::var_os("ULTRAPORT_UPDATE_SNAPSHOTS").is_some() {
        if let Some(dir) = full.parent() {
            std::fs::create_dir_all(dir).expect("mkdir");
        }
        std::fs::write(&full, actual).expect("write snapshot");
        return;
    }
    let expected = std::fs::read_to_string(&full).unwrap_or_else(|e| {
        panic!(
            "snapshot {} is missing ({e}); run with ULTRAPORT_UPDATE_SNAPSHOTS=1 to create it",
            full.display()
        )
    });
    if expected != actual {
        let (line, (e, a)) = expected
            .lines()
            .zip(actual.lines())
            .enumerate()
            .find(|(_, (e, a))| e != a)
            .map(|(i, p)| (i + 1, p))
            .unwrap_or((
                expected.lines().count().min(actual.lines().count()) + 1,
                ("<end>", "<end>"),
            ));
        let actual_path = full.with_extension("actual");
        let _ = std::fs::write(&actual_path, actual);
        panic!(
            "{} differs from its snapshot at line {line}:\n  expected: {e}\n  actual:   {a}\n(full output in {})",
            Path::new(path).display(),
            actual_path.display()
        );
    }
}
