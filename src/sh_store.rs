//! The command line's side of SH precomputation: where finished results are stored between runs
//! (`--sh-store`), and the progress bar a frame that waits for the precompute shows (a bar with
//! an ETA on a terminal, a plain line every few seconds otherwise).

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use specus::render::{ShObserver, ShProgress};

/// The store folder: `--sh-store DIR`, else `$XDG_CACHE_HOME/ultraport/sh`, else
/// `$HOME/.cache/ultraport/sh`; `None` with `--no-sh-store` or when neither variable is set.
pub fn store_dir(arg: Option<&Path>, disabled: bool) -> Option<PathBuf> {
    if disabled {
        return None;
    }
    if let Some(dir) = arg {
        return Some(dir.to_path_buf());
    }
    let var = |k: &str| {
        std::env::var_os(k)
            .filter(|v| !v.is_empty())
            .map(PathBuf::from)
    };
    var("XDG_CACHE_HOME")
        .or_else(|| var("HOME").map(|h| h.join(".cache")))
        .map(|c| c.join("ultraport").join("sh"))
}

/// The observer of a frame's wait for the precompute: a progress bar on a terminal (stderr),
/// else a line `SH precompute: N of M vertices (P%)` at most every 5 s, and one at the end if
/// any was written.
pub fn progress_observer() -> ShObserver {
    let target = ProgressDrawTarget::stderr();
    if target.is_hidden() {
        let mut last: Option<Instant> = None;
        let started = Instant::now();
        return Box::new(move |p: ShProgress| {
            let due = last.is_none_or(|t| t.elapsed() >= Duration::from_secs(5));
            if p.waiting && due {
                last = Some(Instant::now());
                eprintln!(
                    "SH precompute: {} of {} vertices ({:.0}%)",
                    p.refined,
                    p.vertices,
                    100.0 * p.refined as f64 / p.vertices.max(1) as f64
                );
            } else if !p.waiting && last.is_some() {
                last = None;
                eprintln!(
                    "SH precompute: {} of {} vertices after {:.1} s",
                    p.refined,
                    p.vertices,
                    started.elapsed().as_secs_f64()
                );
            }
        });
    }
    let bar = ProgressBar::with_draw_target(None, target);
    if let Ok(style) = ProgressStyle::with_template(
        "SH precompute {bar:40.cyan/blue} {pos}/{len} vertices {percent}% ETA {eta}",
    ) {
        bar.set_style(style);
    }
    Box::new(move |p: ShProgress| {
        bar.set_length(p.vertices as u64);
        bar.set_position(p.refined as u64);
        if !p.waiting {
            bar.finish_and_clear();
            bar.reset();
        }
    })
}
