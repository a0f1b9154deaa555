//! `ultraport bench generation`: the two-pass, resource-budgeted generator (`nucleus::generation`) on
//! synthetic worlds of 10^4, 10^5 and 10^6 cellulae (`--quick`: 10^4 and 10^5), on one core.
//!
//! The world: a root 100 km across; every cellula has 6 to 14 children (xorshift-seeded) placed inside
//! it at a quarter of its size, 0.1 % of them orbiting their parent; every cellula is instanced from
//! anywhere (threshold 1e-7) and has three detail levels, so a full pass scores every cellula. The
//! budget is the host's ([`nucleus::generation::MachineProbe::host`]), which the worlds exceed, so the
//! second pass really rations.
//!
//! Metrics (`N` = 1e4, 1e5, 1e6):
//! - `full_N_s`, `full_N_cellulae_per_s`: a full two-pass run (`Generator::full`), median of repeats;
//!   target >= 5 million cellulae/s.
//! - `linearity_1e6_vs_1e4` (or `_1e5_vs_1e4` in quick mode): time per cellula of the large world over
//!   the small one; 1 is linear.
//! - `incremental_N_median_ms`, `incremental_N_p99_ms` (N = 1e4, 1e5): `Generator::update` per tick
//!   while the ultranaut flies straight through the world at 1 km/s (20 m per 50 Hz tick) 200 m above
//!   the ground, time advancing 20 ms per tick; target < 2 ms for 1e5.
//! - `incremental_N_evaluated`: median cellulae re-scored per tick.
//! - `idle_tick_N_us`: `update` with nothing moved and the same time.

use std::time::Instant;

use anyhow::Result;
use nucleus::cellula::glam::DVec3;
use nucleus::cellula::{CellulaId, CellulaSpec, CellulaTree, Motion, UltranautPath};
use nucleus::generation::{Content, CostVector, DetailLevel, Generator, Hysteresis, MachineProbe};

use super::{Report, median_time};

/// A small deterministic PRNG (xorshift64*).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

const ROOT_RADIUS: f64 = 1e5;

/// The synthetic world of `n` cellulae (module doc), built breadth first.
fn world(n: usize) -> Result<(CellulaTree, Vec<Content>)> {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15 ^ n as u64);
    let mut tree = CellulaTree::new(CellulaSpec::fixed("root", DVec3::ZERO, ROOT_RADIUS))?;
    let mut size = vec![ROOT_RADIUS];
    let mut next_parent = 0usize;
    while tree.len() < n {
        let p = next_parent;
        next_parent += 1;
        let fan = 6 + (rng.next() % 9) as usize;
        for _ in 0..fan.min(n - tree.len()) {
            let s = size[p] * 0.25;
            let at = DVec3::new(
                rng.range(-0.7, 0.7),
                rng.range(-0.7, 0.7),
                rng.range(-0.05, 0.05),
            ) * size[p];
            let mut spec = CellulaSpec::fixed("c", at, s * 0.5);
            if rng.next().is_multiple_of(1000) {
                spec.motion = Motion::Circular {
                    radius: at.length(),
                    period: rng.range(20.0, 200.0),
                    phase: rng.range(0.0, std::f64::consts::TAU),
                    axis: DVec3::Z,
                };
            }
            tree.add_child(CellulaId(p as u32), spec)?;
            size.push(s);
        }
    }
    tree.update_radii(0.0)?;
    let level = |min_score: f64, tri: u64, tex: u64, ins: u64| DetailLevel {
        min_score,
        cost: CostVector::new(tri, tex, ins, 0),
    };
    let content = (0..tree.len())
        .map(|i| Content {
            importance: 0.5 + (i % 4) as f64 * 0.5,
            min_score: 1e-7,
            levels: vec![
                level(1e-7, 12, 256, 50),
                level(0.01, 500, 16 << 10, 400),
                level(0.08, 8000, 256 << 10, 2000),
            ],
        })
        .collect();
    Ok((tree, content))
}

fn viewer(tree: &CellulaTree, x: f64) -> Result<UltranautPath> {
    Ok(UltranautPath::to_leaf(
        tree,
        tree.root(),
        DVec3::new(x, 0.3 * x, 200.0),
    )?)
}

fn percentile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i.min(sorted.len() - 1)]
}

pub fn run(quick: bool) -> Result<Report> {
    let mut report = Report::new("generation", quick);
    let budget = MachineProbe::host().budget();
    report
        .notes
        .push(format!("budget from MachineProbe::host(): {budget}"));
    let sizes: &[(usize, &str)] = if quick {
        &[(10_000, "1e4"), (100_000, "1e5")]
    } else {
        &[(10_000, "1e4"), (100_000, "1e5"), (1_000_000, "1e6")]
    };
    let mut per_cellula = Vec::new();
    for &(n, name) in sizes {
        let (tree, content) = world(n)?;
        let mut g = Generator::new(&tree, &content, budget, Hysteresis::default())?;
        let me = viewer(&tree, -0.9 * ROOT_RADIUS)?;
        let reps = match (quick, n) {
            (_, 1_000_000) => 5,
            (true, _) => 5,
            (false, _) => 11,
        };
        let mut stats = g.full(&tree, 0.0, &me)?;
        let full = median_time(reps, || {
            if let Ok(s) = g.full(&tree, 0.0, &me) {
                stats = s;
            }
        })
        .as_secs_f64();
        report.metric(&format!("full_{name}_s"), full);
        report.metric(&format!("full_{name}_cellulae_per_s"), n as f64 / full);
        report.metric(&format!("full_{name}_instanced"), stats.instanced as f64);
        let spent = g.total_spent();
        per_cellula.push((name, full / n as f64));
        let mut row = std::collections::BTreeMap::new();
        row.insert("cellulae".into(), serde_json::json!(n));
        row.insert("full_s".into(), serde_json::json!(full));
        row.insert("instanced".into(), serde_json::json!(stats.instanced));
        row.insert("evaluated".into(), serde_json::json!(stats.evaluated));
        row.insert("spent".into(), serde_json::json!(spent.to_string()));

        if n <= 100_000 {
            // Fly through: 200 ticks of 20 m, time advancing 20 ms per tick.
            let ticks = 200;
            let mut g = Generator::new(&tree, &content, budget, Hysteresis::default())?;
            let start = -0.5 * ROOT_RADIUS;
            let mut me = viewer(&tree, start)?;
            g.full(&tree, 0.0, &me)?;
            let mut times = Vec::with_capacity(ticks);
            let mut evaluated = Vec::with_capacity(ticks);
            let mut t = 0.0;
            for i in 1..=ticks {
                let x = start + 20.0 * i as f64;
                me.set_offset(DVec3::new(x, 0.3 * x, 200.0))?;
                t += 0.02;
                let clock = Instant::now();
                let s = g.update(&tree, t, &me)?;
                times.push(clock.elapsed().as_secs_f64() * 1e3);
                evaluated.push(s.evaluated as f64);
            }
            times.sort_by(f64::total_cmp);
            evaluated.sort_by(f64::total_cmp);
            report.metric(
                &format!("incremental_{name}_median_ms"),
                percentile(&times, 0.5),
            );
            report.metric(
                &format!("incremental_{name}_p99_ms"),
                percentile(&times, 0.99),
            );
            report.metric(
                &format!("incremental_{name}_evaluated"),
                percentile(&evaluated, 0.5),
            );
            // Idle: nothing moved, same time.
            let idle = median_time(101, || {
                let _ = g.update(&tree, t, &me);
            });
            report.metric(&format!("idle_tick_{name}_us"), idle.as_secs_f64() * 1e6);
            row.insert(
                "incremental_median_ms".into(),
                serde_json::json!(percentile(&times, 0.5)),
            );
        }
        report.table.push(row);
    }
    if let (Some(first), Some(last)) = (per_cellula.first(), per_cellula.last())
        && per_cellula.len() > 1
    {
        report.metric(
            &format!("linearity_{}_vs_{}", last.0, first.0),
            last.1 / first.1,
        );
    }
    Ok(report)
}
