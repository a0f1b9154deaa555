//! The time base (seed R1–R3): a target period, creation of the new state and rendering of the
//! previous one in parallel, overrun counting, and the adaptive resource budget.
//!
//! Each period the caller hands [`TimeBase::run_period`] two closures: `create` (the Nucleus
//! running the tabulae for simulation time *t + period*, producing scene-graph messages for the
//! next state) and `render` (Specus drawing the state it already holds). They run at the same
//! time — `create` on a scoped worker thread, `render` on the calling thread, which keeps the GPU
//! device on the thread that made it — so the scene state is double-buffered: the messages
//! `create` produces are applied only after both have finished, between periods. The period's
//! [`FrameStats`] (both timings) go to the Nucleus as an Ermes `Stats` message, and a period whose
//! slower half took longer than the target period is an overrun.
//!
//! **Budget strategy** ([`BudgetController`]): the Nucleus scales the machine's maximum resource
//! vector by a factor `scale` in `[min_scale, 1]` before the two-pass generation distributes it.
//! From each period's load `L = max(create_s, render_s) / period`:
//! * `L > 1` (overrun): multiplicative decrease, `scale *= max(0.5, 0.9 / L)` — enough to bring the
//!   next period back under the target if cost is proportional to detail, never more than halving;
//! * `L < low_water` (default 0.7): additive increase, `scale += step` (default 0.05), so detail
//!   returns gradually and one fast period does not bring back a level that overran;
//! * in between: hold. The band between `low_water` and 1 is the hysteresis that keeps the scale
//!   from oscillating around the limit.
//!
//! It is the AIMD rule of TCP congestion control: fast retreat, slow probing. Because it only
//! reads the timings, it is a pure function of the `Stats` stream, so a replayed session adapts
//! exactly as the recorded one did.

use std::time::{Duration, Instant};

use ermes::FrameStats;

/// Settings of the time base.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeBaseConfig {
    /// Target period in seconds (default 1/50 s: 50 Hz).
    pub period_s: f64,
    /// Sleep until the end of each period (the viewer); headless playback runs as fast as it can.
    pub pace: bool,
}

impl Default for TimeBaseConfig {
    fn default() -> Self {
        TimeBaseConfig {
            period_s: 1.0 / 50.0,
            pace: false,
        }
    }
}

/// Runs periods and keeps their statistics.
#[derive(Debug)]
pub struct TimeBase {
    config: TimeBaseConfig,
    frame: u64,
    overruns: u64,
}

impl TimeBase {
    pub fn new(config: TimeBaseConfig) -> TimeBase {
        TimeBase {
            config,
            frame: 0,
            overruns: 0,
        }
    }

    pub fn config(&self) -> TimeBaseConfig {
        self.config
    }

    /// Periods run so far.
    pub fn frames(&self) -> u64 {
        self.frame
    }

    /// Periods whose slower process took longer than the target period.
    pub fn overruns(&self) -> u64 {
        self.overruns
    }

    /// Runs `create` (on a worker thread) and `render` (on this thread) in parallel; returns
    /// both results and the period's statistics (timings filled in, counts left to the caller).
    pub fn run_period<A, B>(
        &mut self,
        create: impl FnOnce() -> A + Send,
        render: impl FnOnce() -> B,
    ) -> (A, B, FrameStats)
    where
        A: Send,
    {
        let start = Instant::now();
        let ((a, create_s), (b, render_s)) = std::thread::scope(|s| {
            let worker = s.spawn(|| {
                let t = Instant::now();
                let a = create();
                (a, t.elapsed().as_secs_f64())
            });
            let t = Instant::now();
            let b = render();
            let rendered = (b, t.elapsed().as_secs_f64());
            match worker.join() {
                Ok(created) => (created, rendered),
                // A panic in `create` is the caller's bug: pass it on unchanged.
                Err(p) => std::panic::resume_unwind(p),
            }
        });
        let stats = FrameStats {
            frame: self.frame,
            create_s,
            render_s,
            draw_calls: 0,
            triangles: 0,
        };
        self.frame += 1;
        if create_s.max(render_s) > self.config.period_s {
            self.overruns += 1;
        }
        if self.config.pace {
            let left = self.config.period_s - start.elapsed().as_secs_f64();
            if left > 0.0 {
                std::thread::sleep(Duration::from_secs_f64(left));
            }
        }
        (a, b, stats)
    }
}

/// The adaptive budget scale (see the module doc for the strategy).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BudgetController {
    scale: f64,
    /// Lowest scale (detail never drops to nothing because of timing alone).
    pub min_scale: f64,
    /// Load under which the scale grows.
    pub low_water: f64,
    /// Additive increase per period under `low_water`.
    pub step: f64,
}

impl Default for BudgetController {
    fn default() -> Self {
        BudgetController {
            scale: 1.0,
            min_scale: 0.05,
            low_water: 0.7,
            step: 0.05,
        }
    }
}

impl BudgetController {
    /// The current scale of the maximum resource vector, in `[min_scale, 1]`.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Adapts the scale to one period's statistics; returns the new scale. Timings that are not
    /// finite or negative, and a period that is not positive, leave the scale unchanged.
    pub fn update(&mut self, stats: &FrameStats, period_s: f64) -> f64 {
        let worst = stats.create_s.max(stats.render_s);
        if !(worst.is_finite() && worst >= 0.0 && period_s.is_finite() && period_s > 0.0) {
            return self.scale;
        }
        let load = worst / period_s;
        if load > 1.0 {
            self.scale *= (0.9 / load).max(0.5);
        } else if load < self.low_water {
            self.scale += self.step;
        }
        self.scale = self.scale.clamp(self.min_scale.clamp(0.0, 1.0), 1.0);
        self.scale
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::mpsc;

    fn stats(create_s: f64, render_s: f64) -> FrameStats {
        FrameStats {
            create_s,
            render_s,
            ..FrameStats::default()
        }
    }

    #[test]
    fn create_and_render_run_at_the_same_time() {
        // Each half waits for a message the other sends from inside its own closure: this only
        // completes if both are running at once (run one after the other, it times out).
        let (to_render, from_create) = mpsc::channel();
        let (to_create, from_render) = mpsc::channel();
        let mut tb = TimeBase::new(TimeBaseConfig::default());
        let wait = Duration::from_secs(20);
        let (a, b, st) = tb.run_period(
            move || {
                to_render.send(1).ok();
                from_render.recv_timeout(wait).ok()
            },
            move || {
                to_create.send(2).ok();
                from_create.recv_timeout(wait).ok()
            },
        );
        assert_eq!((a, b), (Some(2), Some(1)));
        assert_eq!(st.frame, 0);
        assert_eq!(tb.frames(), 1);
    }

    #[test]
    fn overruns_are_counted() {
        let mut tb = TimeBase::new(TimeBaseConfig {
            period_s: 0.0,
            pace: false,
        });
        // With a zero period every period that takes any time overruns.
        for _ in 0..3 {
            tb.run_period(|| std::thread::sleep(Duration::from_millis(1)), || ());
        }
        assert_eq!((tb.frames(), tb.overruns()), (3, 3));
        let mut tb = TimeBase::new(TimeBaseConfig {
            period_s: 3600.0,
            pace: false,
        });
        tb.run_period(|| (), || ());
        assert_eq!(tb.overruns(), 0);
    }

    /// A renderer whose time is proportional to the detail it is given: deliberately slow (twice
    /// the period at full detail) for a while, then fast again. The budget must shrink until the
    /// periods fit, and recover to full detail once the renderer is fast.
    #[test]
    fn slow_renderer_shrinks_the_budget_and_it_recovers() {
        let period = 0.02;
        let mut c = BudgetController::default();
        let mut history = Vec::new();
        for k in 0..200 {
            let cost_at_full = if k < 80 { 2.0 * period } else { 0.3 * period };
            let render_s = cost_at_full * c.scale();
            history.push((render_s / period, c.update(&stats(0.001, render_s), period)));
        }
        // Shrinks: within a few periods the load is back under 1 and stays there.
        let settled = history[5..80].iter().all(|&(load, _)| load <= 1.0);
        assert!(settled, "{:?}", &history[..20]);
        let low = history[..80].iter().map(|h| h.1).fold(1.0, f64::min);
        assert!((0.3..=0.5).contains(&low), "lowest scale {low}");
        // Recovers: full detail again, gradually (not in one step).
        assert_eq!(history[199].1, 1.0);
        let first_full = history
            .iter()
            .skip(80)
            .position(|h| h.1 == 1.0)
            .unwrap_or(999);
        assert!(first_full > 5, "recovered in {first_full} periods");
    }

    #[test]
    fn hostile_timings_leave_the_budget_alone() {
        let mut c = BudgetController::default();
        for bad in [f64::NAN, f64::INFINITY, -1.0] {
            assert_eq!(c.update(&stats(bad, 0.0), 0.02), 1.0);
        }
        assert_eq!(c.update(&stats(1.0, 1.0), 0.0), 1.0);
        // A huge overrun halves at most, and the floor holds.
        assert_eq!(c.update(&stats(1e9, 0.0), 0.02), 0.5);
        for _ in 0..100 {
            c.update(&stats(1e9, 0.0), 0.02);
        }
        assert_eq!(c.scale(), c.min_scale);
    }
}
