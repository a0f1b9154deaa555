//! `ultraport bench <name> [--quick] --json FILE`: benchmarks, each measured against its reference in
//! the same run (see `../shared/spec/TARGETS.md`). A report is a JSON object whose `metrics` maps metric
//! names to numbers; `table` holds the rows behind them for speed-against-error trade-offs.
//!
//! Timings are medians of several repetitions; `--quick` runs fewer, smaller repetitions (for CI smoke
//! runs), never different code.

pub mod ermes_bench;
mod ermes_nats;
pub mod generation;
pub mod raycast;
pub mod render;
pub mod render_city;
pub mod sh;
pub mod sh_bake;
pub mod sh_model;
pub mod sh_start;
mod shadow_flicker;
pub mod shadow_plot;
pub mod shadow_scenes;
pub mod shadows;
pub mod tabularium_bench;
pub mod vm;

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use serde::Serialize;

#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Which benchmark: ermes, vm, tabularium, generation, render, raycast, shadows, sh.
    pub name: String,
    /// Fewer and smaller repetitions.
    #[arg(long)]
    pub quick: bool,
    /// Where to write the JSON report.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// `bench ermes` only: also measure Ermes over this NATS server (`nats://HOST:PORT`;
    /// credentials from `ULTRAPORT_NATS_TOKEN` or `ULTRAPORT_NATS_USER`/`_PASSWORD`).
    #[arg(long, value_name = "URL")]
    pub bus: Option<String>,
}

/// A benchmark report.
#[derive(Debug, Default, Serialize)]
pub struct Report {
    pub bench: String,
    pub quick: bool,
    /// What machine and build produced the numbers.
    pub machine: BTreeMap<String, String>,
    pub metrics: BTreeMap<String, f64>,
    /// Free-form rows (e.g. one per variant), for tables and plots.
    pub table: Vec<BTreeMap<String, serde_json::Value>>,
    pub notes: Vec<String>,
    /// A markdown table of the rows, written beside the JSON as `FILE.md`.
    #[serde(skip)]
    pub markdown: Option<String>,
    /// A PNG plot of the trade-off, written beside the JSON as `FILE.png`.
    #[serde(skip)]
    pub plot: Option<Vec<u8>>,
}

impl Report {
    pub fn new(bench: &str, quick: bool) -> Report {
        let mut machine = BTreeMap::new();
        machine.insert(
            "cpus".into(),
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)
                .to_string(),
        );
        machine.insert("os".into(), std::env::consts::OS.into());
        machine.insert("arch".into(), std::env::consts::ARCH.into());
        machine.insert(
            "profile".into(),
            if cfg!(debug_assertions) {
                "debug"
            } else {
                "release"
            }
            .into(),
        );
        if let Ok(cpu) = std::fs::read_to_string("/proc/cpuinfo")
            && let Some(model) = cpu.lines().find_map(|l| l.strip_prefix("model name"))
        {
            machine.insert(
                "cpu".into(),
                model.trim_start_matches([' ', '\t', ':']).to_string(),
            );
        }
        Report {
            bench: bench.into(),
            quick,
            machine,
            ..Default::default()
        }
    }

    pub fn metric(&mut self, name: &str, value: f64) {
        println!("{name:<40} {value:>16.6}");
        self.metrics.insert(name.into(), value);
    }
}

/// The median of `reps` timings of `f` (after one warm-up run).
pub fn median_time(reps: usize, mut f: impl FnMut()) -> Duration {
    f();
    let mut times: Vec<Duration> = (0..reps.max(1))
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed()
        })
        .collect();
    times.sort();
    times[times.len() / 2]
}

pub fn bench(args: &BenchArgs) -> Result<()> {
    let report = match args.name.as_str() {
        "ermes" => {
            let mut report = ermes_bench::run(args.quick)?;
            if let Some(url) = &args.bus {
                ermes_nats::run(&mut report, url, args.quick)?;
            }
            report
        }
        "vm" => vm::run(args.quick)?,
        "tabularium" => tabularium_bench::run(args.quick)?,
        "generation" => generation::run(args.quick)?,
        "render" => render::run(args.quick)?,
        "shadows" => shadows::run(args.quick)?,
        "raycast" => raycast::run(args.quick)?,
        "sh" => sh::run(args.quick)?,
        other => {
            anyhow::bail!(
                "unknown benchmark `{other}`; known: ermes, vm, tabularium, generation, render, raycast, sh, shadows"
            )
        }
    };
    if cfg!(debug_assertions) {
        eprintln!("warning: this is a debug build; benchmark numbers need `cargo run --release`");
    }
    if let Some(path) = &args.json {
        let text = serde_json::to_string_pretty(&report)?;
        std::fs::write(path, text + "\n").with_context(|| format!("writing {}", path.display()))?;
        println!("report written to {}", path.display());
        if let Some(md) = &report.markdown {
            let p = path.with_extension("md");
            std::fs::write(&p, md).with_context(|| format!("writing {}", p.display()))?;
            println!("table written to {}", p.display());
        }
        if let Some(png) = &report.plot {
            let p = path.with_extension("png");
            std::fs::write(&p, png).with_context(|| format!("writing {}", p.display()))?;
            println!("plot written to {}", p.display());
        }
    }
    Ok(())
}

/// A scratch folder of a benchmark under the system's temporary folder, removed when dropped.
pub struct TempDir(pub std::path::PathBuf);

impl TempDir {
    /// `ultraport-<label>-bench-<pid>`, created.
    pub fn new(label: &str) -> anyhow::Result<TempDir> {
        let dir =
            std::env::temp_dir().join(format!("ultraport-{label}-bench-{}", std::process::id()));
        std::fs::create_dir_all(&dir)
            .map_err(|e| anyhow::anyhow!("creating {}: {e}", dir.display()))?;
        Ok(TempDir(dir))
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}
