//! `ultraport bench sh`, the precompute part: the progressive bake (`specus::sh::Baker`, the code
//! the renderer runs beside its frames) of a city block of about 100 000 vertices, on one worker
//! thread and on every core.
//!
//! The scene: a ground grid of 256² vertices and 36 buildings whose five visible faces are 14²
//! vertex grids (100 816 vertices, 199 440 triangles), one mesh per building and one for the
//! ground, lit as a lighter of order 4 with 1024 jittered samples, shadowed, the sun low in the
//! south-west (`--quick`: a 64² ground, 6² faces, 256 samples). Measured, wall clock from
//! `Baker::start`:
//! - `bake.threads_<n>.first_shaded_s`: until every vertex has its rough transfer (the BVH build
//!   and one ray per vertex): the first frame that is shaded everywhere. The world's own start
//!   (Nucleus, messages, extraction) comes before it and is not included;
//! - `bake.threads_<n>.refined_s`: until every vertex has its full transfer;
//! - `bake.refined_mrays_per_s_per_core`: the full pass's shadow rays per second and thread;
//! - `bake.scaling`: the one-thread refined time over the all-core one;
//! - `bake.bounce_s` (full runs, all cores): one more pass of interreflection (a quarter of the
//!   samples, closest-hit rays), timed within one bake from the refined result to its end.
//!
//! The moving counterpart of nothing: a bake has no cache (the SH store is not used here).

use std::time::{Duration, Instant};

use anyhow::Result;
use glam::DVec3;
use specus::sh::{BakeJob, BakeMesh, BakePass, Baker, Sampling, bounce_samples};

use super::Report;

/// A `k x k` vertex grid from `o` along `u` and `v`, normal `n`.
fn panel(o: DVec3, u: DVec3, v: DVec3, k: usize) -> BakeMesh {
    let n = u.cross(v).normalize();
    let mut m = BakeMesh {
        albedo: [0.6; 3],
        ..BakeMesh::default()
    };
    for j in 0..k {
        for i in 0..k {
            let (s, t) = (i as f64 / (k - 1) as f64, j as f64 / (k - 1) as f64);
            m.positions.push(o + u * s + v * t);
            m.normals.push(n);
        }
    }
    for j in 0..k - 1 {
        for i in 0..k - 1 {
            let a = (j * k + i) as u32;
            let k = k as u32;
            m.indices.extend([a, a + 1, a + k + 1, a, a + k + 1, a + k]);
        }
    }
    m
}

/// Appends `b` to `a` (one mesh per building).
fn merge(a: &mut BakeMesh, b: BakeMesh) {
    let base = a.positions.len() as u32;
    a.positions.extend(b.positions);
    a.normals.extend(b.normals);
    a.indices.extend(b.indices.iter().map(|i| i + base));
    a.albedo = b.albedo;
}

/// The scene of the module doc.
pub fn city(ground: usize, face: usize) -> Vec<BakeMesh> {
    let mut meshes = vec![panel(
        DVec3::new(-120.0, -120.0, 0.0),
        DVec3::X * 240.0,
        DVec3::Y * 240.0,
        ground,
    )];
    // The same placement as the shadow benchmark's city block.
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 40) as f64 / (1u64 << 24) as f64
    };
    for j in 0..6 {
        for i in 0..6 {
            let (x, y) = (-75.0 + i as f64 * 30.0, -75.0 + j as f64 * 30.0);
            let (w, d) = (10.0 + 8.0 * next(), 10.0 + 8.0 * next());
            let h = 8.0 + 40.0 * next();
            let lo = DVec3::new(x, y, 0.0);
            let (ex, ey, ez) = (DVec3::X * w, DVec3::Y * d, DVec3::Z * h);
            let mut b = panel(lo + ez, ex, ey, face);
            merge(&mut b, panel(lo, ez, ex, face));
            merge(&mut b, panel(lo + ey, ex, ez, face));
            merge(&mut b, panel(lo, ey, ez, face));
            merge(&mut b, panel(lo + ex, ez, ey, face));
            meshes.push(b);
        }
    }
    meshes
}

/// Seconds until every vertex has its rough transfer, until every vertex has the full (unbounced)
/// one, and until every vertex has the final pass.
fn timed(job: BakeJob, threads: usize) -> (f64, f64, f64) {
    let vertices: usize = job.meshes.iter().map(|m| m.positions.len()).sum();
    let last = job.final_pass();
    let per_vertex = job.floats_per_vertex().max(1);
    let start = Instant::now();
    let baker = Baker::start(job, threads);
    let (mut rough, mut full, mut done) = (0usize, 0usize, 0usize);
    let (mut first, mut refined) = (None, None);
    loop {
        let (chunks, over) = baker.wait(Duration::from_millis(2));
        for c in &chunks {
            let n = c.coefficients.len() / per_vertex;
            match c.pass {
                BakePass::Rough => rough += n,
                BakePass::Full => full += n,
                _ => {}
            }
            if c.pass == last {
                done += n;
            }
        }
        if first.is_none() && rough >= vertices {
            first = Some(start.elapsed().as_secs_f64());
        }
        if refined.is_none() && full >= vertices {
            refined = Some(start.elapsed().as_secs_f64());
        }
        if over || done >= vertices {
            break;
        }
    }
    let end = start.elapsed().as_secs_f64();
    let refined = refined.unwrap_or(end);
    (first.unwrap_or(refined), refined, end)
}

/// The shadowed job of `meshes` (order 4, jittered, the sun low in the south-west).
fn job(meshes: &[BakeMesh], samples: usize, bounces: usize) -> BakeJob {
    BakeJob {
        order: 4,
        samples,
        sampling: Sampling::Jittered,
        shadowed: true,
        seed: 1,
        sun: Some(DVec3::new(-0.6, -0.45, 0.66).normalize()),
        bounces,
        meshes: meshes.to_vec(),
    }
}

/// Times the bake of `meshes` on one and on all cores into `<prefix>.threads_<n>.*`,
/// `<prefix>.scaling` and `<prefix>.refined_mrays_per_s_per_core`; returns the all-core refined
/// time and the core count.
fn measure(report: &mut Report, prefix: &str, meshes: &[BakeMesh], samples: usize) -> (f64, usize) {
    let vertices: usize = meshes.iter().map(|m| m.positions.len()).sum();
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let mut refined_by = Vec::new();
    let counts: &[usize] = if cores == 1 { &[1] } else { &[1, cores] };
    for &threads in counts {
        let (first, refined, _) = timed(job(meshes, samples, 0), threads);
        report.metric(&format!("{prefix}.threads_{threads}.first_shaded_s"), first);
        report.metric(&format!("{prefix}.threads_{threads}.refined_s"), refined);
        refined_by.push((threads, refined, first));
    }
    let (one, one_s, one_first) = refined_by[0];
    let (all, all_s, _) = refined_by[refined_by.len() - 1];
    // Jittered sets hold ⌊√n⌋² samples.
    let per_vertex = (samples as f64).sqrt().floor().powi(2);
    report.metric(
        &format!("{prefix}.refined_mrays_per_s_per_core"),
        vertices as f64 * per_vertex / (one_s - one_first).max(1e-9) / one as f64 / 1e6,
    );
    report.metric(&format!("{prefix}.scaling"), one_s / all_s);
    report.metric(&format!("{prefix}.vertices"), vertices as f64);
    report.metric(&format!("{prefix}.cores"), cores as f64);
    (all_s, all)
}

pub fn run(report: &mut Report, quick: bool) -> Result<()> {
    let (ground, face, samples) = if quick { (64, 6, 256) } else { (256, 14, 1024) };
    let meshes = city(ground, face);
    let vertices: usize = meshes.iter().map(|m| m.positions.len()).sum();
    let triangles: usize = meshes.iter().map(|m| m.indices.len() / 3).sum();
    let (_, cores) = measure(report, "bake", &meshes, samples);
    if !quick {
        // The bounce pass alone: from the moment every vertex is refined to the end of the run.
        let (_, refined, with_bounce) = timed(job(&meshes, samples, 1), cores);
        report.metric("bake.bounce_s", with_bounce - refined);
    }
    report.notes.push(format!(
        "bake: city of {vertices} vertices, {triangles} triangles, order 4, {samples} jittered \
         samples, shadowed; 1 and {cores} worker threads; bounce pass {} samples",
        bounce_samples(samples)
    ));
    Ok(())
}

/// The bake of an imported model's meshes (`<name>.bake.*`), as [`run`] for the city without the
/// bounce; and `<name>.world_to_first_shaded_s`: `startup_s` (the world loaded from the store and
/// started, its meshes extracted) plus the all-core time to every vertex's rough transfer — the
/// first frame shaded everywhere, less the GPU upload.
pub fn run_model(
    report: &mut Report,
    name: &str,
    meshes: Vec<BakeMesh>,
    startup_s: f64,
    quick: bool,
) {
    let samples = if quick { 256 } else { 1024 };
    let vertices: usize = meshes.iter().map(|m| m.positions.len()).sum();
    let prefix = format!("{name}.bake");
    let (_, cores) = measure(report, &prefix, &meshes, samples);
    let first = report
        .metrics
        .get(&format!("{prefix}.threads_{cores}.first_shaded_s"))
        .copied()
        .unwrap_or(f64::NAN);
    report.metric(
        &format!("{name}.world_to_first_shaded_s"),
        startup_s + first,
    );
    report.metric(&format!("{name}.startup_s"), startup_s);
    report.notes.push(format!(
        "{name}.bake: {} meshes, {vertices} vertices, order 4, {samples} jittered samples, \
         shadowed; 1 and {cores} worker threads",
        meshes.len()
    ));
}
