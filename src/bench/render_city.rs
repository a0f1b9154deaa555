//! `ultraport bench render`, the moving city: channel 5's tabulae (`channels/005-city`) played
//! frame by frame through the whole pipeline — the Nucleus' tick (the tabulae's `_tick_`, two-pass
//! generation, the messages), their application to the scene graph, and the renderer's frame —
//! with the camera on its scripted tour and the cars driving, so that every frame is new: the
//! extraction's cache, the culling and the shadow fit see a moving scene (the static city of
//! [`super::render`] is the cached counterpart). The full run plays `city/District` (50 x 50
//! blocks, 10 000 buildings) at 1920x1080 with shadows on; `--quick` the channel's own 3 x 3 blocks.
//!
//! Metrics (`moving_city.` prefix), over the frames after the first `WARM` (which upload the
//! meshes), each a median unless named otherwise:
//! - `frame_ms` (and `frame_p99_ms`, `frame_worst_ms`): tick + apply + the renderer's frame to GPU
//!   idle, wall time; `fps` = 1000 / median. Each frame waits for the GPU, so the stages add up.
//! - `pipelined_frame_ms` (and `_p99_ms`, `_worst_ms`), `pipelined_fps`: the next `frames` frames
//!   played as playback's time base runs them (seed R1): the Nucleus ticks frame N + 1 on a worker
//!   thread while the renderer builds frame N, and the GPU draws frame N while the CPU goes on
//!   (one frame in flight): the period between consecutive frames' ends; `pipelined_tick_ms`,
//!   `_build_ms` (the renderer's `submit`), `_both_ms` (until both are done), `_apply_ms`,
//!   `_wait_ms` (for the GPU to finish the frame before): the period's parts, medians.
//! - `tick_ms`, `apply_ms`: the Nucleus' tick with its generation, and the messages' application.
//! - `extract_ms`, `cull_ms`, `shadow_plan_ms`, `plan_ms` (of it `upload_ms`, the instances' and
//!   indirect arguments' writes), `encode_ms`: the renderer's CPU build by stage
//!   (`specus::render::RenderStats`); `build_ms` their total with the rest, `submit_ms`,
//!   `gpu_ms` (from the return of `submit` to idle); `gpu_passes_ms` the GPU's own time for the
//!   frame's passes (timestamps between them, NaN where the adapter has none), of it
//!   `gpu_shadow_maps_ms` the shadow maps', `gpu_shadow_mask_ms` the shadow mask's and its blur's,
//!   `gpu_main_ms` the main pass's, `gpu_finish_ms` the inset's and the frame copy's.
//! - `buildings`, `frames`, `draw_calls` (instanced batches), `draw_commands` (what the main pass
//!   issued for them: one indirect multi-draw per run of one pipeline, material and geometry slab
//!   where the device has them), `shadow_draws`, `shadow_draw_commands`, `triangles`,
//!   `shadow_triangles`: of the last frame.
//! - `reextracted_frames`: the measured frames that extracted the scene anew (its structure
//!   changed: generation created or deleted nodes); `moved_drawables_per_frame`: the drawables the
//!   others moved, showed or hid in place, on average.

use std::time::Instant;

use anyhow::{Context, Result, anyhow};
use nucleus::Channel;
use nucleus::generation::MachineProbe;
use nucleus::timebase::{TimeBase, TimeBaseConfig};
use specus::{Gpu, RenderSettings, Renderer};
use ultraport::session::Session;

use super::Report;

/// Frames played before measuring (uploads, the first generation passes).
const WARM: u64 = 3;

fn percentile(mut v: Vec<f64>, q: f64) -> f64 {
    if v.is_empty() {
        return f64::NAN;
    }
    v.sort_by(f64::total_cmp);
    v[((v.len() - 1) as f64 * q).round() as usize]
}

pub fn run(report: &mut Report, gpu: &Gpu, quick: bool) -> Result<()> {
    let dir = std::path::Path::new("channels/005-city");
    let mut channel = Channel::load(dir).context("loading channels/005-city")?;
    let (root, blocks, size, frames) = if quick {
        ("city/City", 3, (480, 270), 8)
    } else {
        ("city/District", 50, (1920, 1080), 60)
    };
    channel.config.root = root.to_string();
    // The channel's budget, as playback gives it: the same generation on every machine.
    let t = Instant::now();
    let (mut session, _config, startup) = Session::start(channel, &MachineProbe::host())?;
    session.apply(None, &startup)?;
    report.metric("moving_city.start_s", t.elapsed().as_secs_f64());
    let mut renderer = Renderer::with_settings(gpu, RenderSettings::new(size.0, size.1))
        .map_err(|e| anyhow!("{e}"))?;
    renderer.enable_gpu_timer(gpu);
    let mut samples: Vec<[f64; 17]> = Vec::new();
    let mut stats = renderer.stats();
    let (mut reextracted, mut moved) = (0usize, 0usize);
    for frame in 0..WARM + frames {
        let t0 = Instant::now();
        let produced = session.tick(session.tick_for(frame))?;
        let t1 = Instant::now();
        session.apply(Some(frame), &produced)?;
        let t2 = Instant::now();
        stats = renderer
            .submit(gpu, &session.scene)
            .map_err(|e| anyhow!("frame {frame}: {e}"))?;
        let t3 = Instant::now();
        renderer
            .wait_idle(gpu)
            .map_err(|e| anyhow!("waiting for the GPU: {e}"))?;
        let t4 = Instant::now();
        let passes = renderer
            .gpu_times(gpu)
            .map_err(|e| anyhow!("reading the GPU timestamps: {e}"))?;
        if frame < WARM {
            continue;
        }
        reextracted += usize::from(stats.reextracted);
        moved += stats.moved_drawables;
        let ms = |a: Instant, b: Instant| (b - a).as_secs_f64() * 1e3;
        let ns = |n: u64| n as f64 / 1e6;
        samples.push([
            ms(t0, t4),
            ms(t0, t1),
            ms(t1, t2),
            ns(stats.extract_ns),
            ns(stats.cull_ns),
            ns(stats.shadow_plan_ns),
            ns(stats.plan_ns),
            ns(stats.upload_ns),
            ns(stats.encode_ns),
            ns(stats.build_ns),
            ns(stats.submit_ns),
            ms(t3, t4),
            passes.map_or(f64::NAN, |p| p.total_ms()),
            passes.map_or(f64::NAN, |p| p.shadow_maps_ms),
            passes.map_or(f64::NAN, |p| p.shadow_mask_ms),
            passes.map_or(f64::NAN, |p| p.main_ms),
            passes.map_or(f64::NAN, |p| p.finish_ms),
        ]);
    }
    // Then as playback's time base runs them (seed R1): the Nucleus ticks frame N + 1 on a
    // worker thread while the renderer builds frame N (`TimeBase::run_period`), and the GPU
    // draws frame N while the CPU goes on to N + 1 (one frame in flight,
    // `Renderer::wait_previous`); the period is the time between consecutive frames' ends.
    let mut time_base = TimeBase::new(TimeBaseConfig::default());
    let mut periods = Vec::new();
    // Per period: the tick, the build beside it, the time to the end of both, the apply, the wait.
    let mut parts: Vec<[f64; 5]> = Vec::new();
    let mut last: Option<Instant> = None;
    for frame in WARM + frames..WARM + 2 * frames {
        let t0 = Instant::now();
        let tick = session.tick_for(frame);
        let Session { nucleus, scene, .. } = &mut session;
        let (produced, submitted, times) = time_base.run_period(
            || -> Result<Vec<_>> {
                nucleus
                    .tick(tick)
                    .with_context(|| format!("frame {frame}"))?;
                Ok(nucleus.drain_outputs())
            },
            || renderer.submit(gpu, scene),
        );
        submitted.map_err(|e| anyhow!("frame {}: {e}", frame - 1))?;
        let t1 = Instant::now();
        session.apply(Some(frame), &produced?)?;
        let t2 = Instant::now();
        renderer
            .wait_previous(gpu)
            .map_err(|e| anyhow!("waiting for the GPU: {e}"))?;
        let now = Instant::now();
        if let Some(before) = last {
            periods.push((now - before).as_secs_f64() * 1e3);
            let ms = |a: Instant, b: Instant| (b - a).as_secs_f64() * 1e3;
            parts.push([
                times.create_s * 1e3,
                times.render_s * 1e3,
                ms(t0, t1),
                ms(t1, t2),
                ms(t2, now),
            ]);
        }
        last = Some(now);
    }
    let names = ["tick", "build", "both", "apply", "wait"];
    for (k, name) in names.iter().enumerate() {
        let v = parts.iter().map(|p| p[k]).collect();
        report.metric(
            &format!("moving_city.pipelined_{name}_ms"),
            percentile(v, 0.5),
        );
    }
    renderer
        .wait_idle(gpu)
        .map_err(|e| anyhow!("waiting for the GPU: {e}"))?;
    let period = percentile(periods.clone(), 0.5);
    report.metric("moving_city.pipelined_frame_ms", period);
    report.metric(
        "moving_city.pipelined_frame_p99_ms",
        percentile(periods.clone(), 0.99),
    );
    report.metric(
        "moving_city.pipelined_frame_worst_ms",
        percentile(periods, 1.0),
    );
    report.metric("moving_city.pipelined_fps", 1e3 / period);
    let column = |k: usize| samples.iter().map(|s| s[k]).collect::<Vec<f64>>();
    let frame = column(0);
    let median = percentile(frame.clone(), 0.5);
    report.metric("moving_city.frame_ms", median);
    report.metric("moving_city.frame_p99_ms", percentile(frame.clone(), 0.99));
    report.metric("moving_city.frame_worst_ms", percentile(frame, 1.0));
    report.metric("moving_city.fps", 1e3 / median);
    let names = [
        "tick_ms",
        "apply_ms",
        "extract_ms",
        "cull_ms",
        "shadow_plan_ms",
        "plan_ms",
        "upload_ms",
        "encode_ms",
        "build_ms",
        "submit_ms",
        "gpu_ms",
        "gpu_passes_ms",
        "gpu_shadow_maps_ms",
        "gpu_shadow_mask_ms",
        "gpu_main_ms",
        "gpu_finish_ms",
    ];
    for (k, name) in names.iter().enumerate() {
        report.metric(
            &format!("moving_city.{name}"),
            percentile(column(k + 1), 0.5),
        );
    }
    report.metric("moving_city.buildings", f64::from(4 * blocks * blocks));
    report.metric("moving_city.frames", frames as f64);
    report.metric("moving_city.reextracted_frames", reextracted as f64);
    report.metric(
        "moving_city.moved_drawables_per_frame",
        moved as f64 / frames as f64,
    );
    report.metric("moving_city.draw_calls", stats.draws as f64);
    report.metric("moving_city.draw_commands", stats.draw_commands as f64);
    report.metric("moving_city.shadow_draws", stats.shadow_draws as f64);
    report.metric(
        "moving_city.shadow_draw_commands",
        stats.shadow_draw_commands as f64,
    );
    report.metric("moving_city.triangles", stats.triangles as f64);
    report.metric(
        "moving_city.shadow_triangles",
        stats.shadow_triangles as f64,
    );
    report.notes.push(format!(
        "moving city: {root} ({} buildings) at {}x{}, {frames} frames after {WARM} warm-up frames, \
         camera touring and cars driving: median {median:.1} ms ({:.1} frames/s)",
        4 * blocks * blocks,
        size.0,
        size.1,
        1e3 / median
    ));
    Ok(())
}
