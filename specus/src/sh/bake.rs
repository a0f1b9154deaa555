//! Progressive precomputation of a lighter's per-vertex transfer (seed H6, H8), on worker threads
//! beside rendering.
//!
//! A [`Baker`] owns one job: the meshes of a lighter's subtree in the lighter's frame. A coordinator
//! thread builds the BVH of all their triangles (the occluders are the subtree itself), then runs two
//! passes over the vertices, each split into chunks of [`CHUNK`] vertices that `threads` workers
//! claim in turn:
//!
//! 1. **Rough** (the seed's "first a few samples near the light"): the exact unshadowed transfer
//!    times the visibility of the one direction towards the sun given at the start — a single ray
//!    per vertex, so the first shaded frame comes within a fraction of a second, with the sun's
//!    shadows already in place (hard, for that sun).
//! 2. **Full**: the Monte Carlo shadowed transfer from `samples` directions ([`super::shadowed`]),
//!    which replaces the rough chunks as they finish.
//! 3. **Bounces** (with [`BakeJob::bounces`] > 0): the direct transfer plus the light bounced off
//!    the subtree's own surfaces once, twice, … ([`super::interreflect`]), each bounce a pass over
//!    every vertex that reads the previous one's result (kept here in `f64`) and replaces it.
//!
//! An unshadowed job has no rough pass (its direct pass is exact, no rays). Each finished chunk is
//! sent to the owner, which drains them with [`Baker::poll`] between frames. Each traced pass
//! prepares [`SAMPLE_SETS`] sample sets in the frame of `+z` with their basis values
//! ([`super::HemisphereSet`]); a vertex traces the one its seed (the job's seed, its mesh and its
//! index) picks, so the result is the same for any number of threads and any order of completion. Dropping the baker cancels it (workers stop at their next vertex) and joins.

use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, mpsc};
use std::thread::JoinHandle;

use glam::DVec3;

use super::interreflect::{BounceSurfaces, bounced};
use super::transfer::{HemisphereSet, shadowed_in};
use super::{Sampling, coefficient_count, samples, unshadowed};
use crate::raycast::{Bvh, Ray};

/// Vertices per unit of work.
pub const CHUNK: usize = 64;

/// One mesh of a job, in the lighter's frame.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct BakeMesh {
    pub positions: Vec<DVec3>,
    /// Unit vertex normals, one per position (missing or degenerate ones are replaced by the
    /// area-weighted normal of the vertex's triangles).
    pub normals: Vec<DVec3>,
    pub indices: Vec<u32>,
    /// Diffuse albedo per channel (linear rgb) in `[0, 1]` (what a bounce off this mesh keeps).
    pub albedo: [f64; 3],
}

/// What to precompute.
#[derive(Debug, Clone, PartialEq)]
pub struct BakeJob {
    pub order: usize,
    pub samples: usize,
    pub sampling: Sampling,
    /// Trace visibility (shadowed transfer) or not.
    pub shadowed: bool,
    pub seed: u64,
    /// The unit direction towards the sun for the rough pass (`None`: the rough pass is the
    /// unshadowed transfer).
    pub sun: Option<DVec3>,
    /// Interreflection bounces after the direct pass (0: none).
    pub bounces: usize,
    pub meshes: Vec<BakeMesh>,
}

impl BakeJob {
    /// Transfer vectors per vertex: one, or with bounces three (red, green, blue: the bounced
    /// light takes the colour of the surfaces it comes off).
    pub fn channels(&self) -> usize {
        if self.bounces > 0 { 3 } else { 1 }
    }

    /// Floats per vertex in every chunk of the job: `channels() · order²` (with three channels the
    /// rough and direct passes repeat their vector).
    pub fn floats_per_vertex(&self) -> usize {
        self.channels() * coefficient_count(self.order)
    }

    /// The pass whose chunks are the finished result.
    pub fn final_pass(&self) -> BakePass {
        match self.bounces {
            0 => BakePass::Full,
            b => BakePass::Bounce(b as u32),
        }
    }
}

/// Which pass a chunk comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum BakePass {
    Rough,
    /// The direct transfer (shadowed by Monte Carlo, or the exact unshadowed one).
    Full,
    /// The direct transfer plus `b` bounces of interreflection ([`super::interreflect`]).
    Bounce(u32),
}

/// Finished transfer vectors of `count` consecutive vertices of one mesh:
/// [`BakeJob::floats_per_vertex`] floats per vertex, vertex after vertex.
#[derive(Debug, Clone, PartialEq)]
pub struct BakeChunk {
    pub pass: BakePass,
    pub mesh: usize,
    pub first: usize,
    pub coefficients: Vec<f32>,
}

/// A running precomputation (see the module doc).
#[derive(Debug)]
pub struct Baker {
    /// Set to stop the workers (at their next vertex).
    cancel: Arc<AtomicBool>,
    results: mpsc::Receiver<BakeChunk>,
    coordinator: Option<JoinHandle<()>>,
}

impl Baker {
    /// Starts `job` on `threads` workers (at least one).
    pub fn start(job: BakeJob, threads: usize) -> Baker {
        let cancel = Arc::new(AtomicBool::new(false));
        let (send, results) = mpsc::channel();
        let c = cancel.clone();
        let coordinator = std::thread::Builder::new()
            .name("specus sh bake".into())
            .spawn(move || run(job, threads.max(1), &c, &send))
            .ok();
        Baker {
            cancel,
            results,
            coordinator,
        }
    }

    /// The chunks finished since the last call, in no particular order.
    pub fn poll(&self) -> Vec<BakeChunk> {
        self.results.try_iter().collect()
    }

    /// Waits up to `timeout` for chunks: those finished by then, and whether the job is over
    /// (every chunk has been sent, or the coordinator is gone).
    pub fn wait(&self, timeout: std::time::Duration) -> (Vec<BakeChunk>, bool) {
        match self.results.recv_timeout(timeout) {
            Ok(first) => {
                let mut out = vec![first];
                out.extend(self.results.try_iter());
                (out, false)
            }
            Err(mpsc::RecvTimeoutError::Timeout) => (Vec::new(), false),
            Err(mpsc::RecvTimeoutError::Disconnected) => (Vec::new(), true),
        }
    }

    /// Stops the workers at their next vertex (what they finish is not sent).
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }

    /// Blocks until the job is over and returns every chunk not yet polled.
    pub fn finish(mut self) -> Vec<BakeChunk> {
        if let Some(c) = self.coordinator.take() {
            // A worker that panicked has sent what it finished; the rest is missing.
            let _ = c.join();
        }
        self.poll()
    }
}

impl Drop for Baker {
    fn drop(&mut self) {
        self.cancel();
        if let Some(c) = self.coordinator.take() {
            let _ = c.join();
        }
    }
}

/// The vertex normals of `m`, each the given one if it is finite and not zero, else the
/// area-weighted normal of the vertex's triangles (else zero).
fn vertex_normals(m: &BakeMesh) -> Vec<DVec3> {
    let mut face = vec![DVec3::ZERO; m.positions.len()];
    for t in m.indices.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| i as usize);
        if let (Some(pa), Some(pb), Some(pc)) =
            (m.positions.get(a), m.positions.get(b), m.positions.get(c))
        {
            let n = (*pb - *pa).cross(*pc - *pa);
            for i in [a, b, c] {
                face[i] += n;
            }
        }
    }
    (0..m.positions.len())
        .map(|i| {
            let given = m.normals.get(i).copied().unwrap_or(DVec3::ZERO);
            let n = given.normalize_or_zero();
            if n != DVec3::ZERO && n.is_finite() {
                n
            } else {
                face[i].normalize_or_zero()
            }
        })
        .collect()
}

/// Where the rays of each vertex of `m` start from, before the lift along the normal: the vertex
/// moved by `lift` towards the centroid of its triangles, in its tangent plane. A vertex on a
/// mesh's border (the edge of a wall where it meets another wall) lies in the other surface's
/// plane, and a ray from it into that surface would start on it and slip through; moved into its
/// own surface's interior, it starts beside the other one. Inner vertices of a flat grid do not
/// move (their triangles' centroid is the vertex).
pub(super) fn ray_points(m: &BakeMesh, normals: &[DVec3], lift: f64) -> Vec<DVec3> {
    let mut centroid = vec![(DVec3::ZERO, 0u32); m.positions.len()];
    for t in m.indices.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]].map(|i| i as usize);
        if let (Some(pa), Some(pb), Some(pc)) =
            (m.positions.get(a), m.positions.get(b), m.positions.get(c))
        {
            let mid = (*pa + *pb + *pc) / 3.0;
            for i in [a, b, c] {
                centroid[i].0 += mid;
                centroid[i].1 += 1;
            }
        }
    }
    m.positions
        .iter()
        .zip(normals)
        .zip(&centroid)
        .map(|((&p, &n), &(sum, count))| {
            if count == 0 {
                return p;
            }
            let mut t = sum / f64::from(count) - p;
            t -= n * n.dot(t);
            let len = t.length();
            if len > 1e-9 * lift.max(f64::MIN_POSITIVE) && len.is_finite() {
                p + t * (lift / len).min(0.5)
            } else {
                p
            }
        })
        .collect()
}

/// The seed of vertex `v` of mesh `m` (SplitMix64 of the three).
pub(super) fn vertex_seed(seed: u64, m: usize, v: usize) -> u64 {
    let mut z = seed ^ (m as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15) ^ ((v as u64) << 20);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The triangles of a job and, per triangle, its mesh and vertex indices.
type Triangles = (Vec<[glam::Vec3; 3]>, Vec<(u32, [u32; 3])>);

fn triangles(job: &BakeJob) -> Triangles {
    let mut tris = Vec::new();
    let mut owners = Vec::new();
    for (k, m) in job.meshes.iter().enumerate() {
        for t in m.indices.chunks_exact(3) {
            let v = [t[0], t[1], t[2]].map(|i| m.positions.get(i as usize).copied());
            if let [Some(a), Some(b), Some(c)] = v {
                tris.push([a.as_vec3(), b.as_vec3(), c.as_vec3()]);
                owners.push((k as u32, [t[0], t[1], t[2]]));
            }
        }
    }
    (tris, owners)
}

/// The coordinator: BVH, then the passes.
fn run(job: BakeJob, threads: usize, cancel: &AtomicBool, send: &mpsc::Sender<BakeChunk>) {
    let normals: Vec<Vec<DVec3>> = job.meshes.iter().map(vertex_normals).collect();
    let mut lo = DVec3::splat(f64::INFINITY);
    let mut hi = DVec3::splat(f64::NEG_INFINITY);
    for p in job.meshes.iter().flat_map(|m| &m.positions) {
        lo = lo.min(*p);
        hi = hi.max(*p);
    }
    let (tris, owners) = triangles(&job);
    // Positions are finite (the scene validates them); a build error leaves nothing occluded.
    let bvh = if job.shadowed || job.bounces > 0 {
        Bvh::build(&tris).unwrap_or_default()
    } else {
        Bvh::default()
    };
    let extent = if lo.x <= hi.x {
        (hi - lo).length()
    } else {
        1.0
    };
    // Lifts the ray origins off their surface: far above the f32 rounding of coordinates of the
    // scene's size, far below any feature.
    let lift = 1e-4 * extent.max(1e-3);
    let points: Vec<Vec<DVec3>> = job
        .meshes
        .iter()
        .zip(&normals)
        .map(|(m, n)| ray_points(m, n, lift))
        .collect();
    let units: Vec<(usize, usize)> = job
        .meshes
        .iter()
        .enumerate()
        .flat_map(|(m, mesh)| {
            (0..mesh.positions.len())
                .step_by(CHUNK)
                .map(move |v| (m, v))
        })
        .collect();
    let mut passes = Vec::new();
    if job.shadowed {
        passes.push(BakePass::Rough);
    }
    passes.push(BakePass::Full);
    passes.extend((1..=job.bounces as u32).map(BakePass::Bounce));
    // Floats per vertex: the transfer's coefficients, once per channel.
    let n = job.floats_per_vertex();
    let channels = job.channels();
    let albedo: Vec<[f64; 3]> = job
        .meshes
        .iter()
        .map(|m| m.albedo.map(|a| a.clamp(0.0, 1.0)))
        .collect();
    // The direct transfer and the last bounce's, per mesh (kept only when a bounce follows).
    let mut direct: Vec<Vec<f64>> = Vec::new();
    let mut previous: Vec<Vec<f64>> = Vec::new();
    for &pass in &passes {
        // Kept for the bounce after it (the final pass feeds nothing).
        let keep = pass != BakePass::Rough && pass != job.final_pass();
        let surfaces = BounceSurfaces {
            triangles: &owners,
            transfer: &previous,
            normals: &normals,
            albedo: &albedo,
        };
        let (count, seed) = match pass {
            // The same sets for every bounce: each bounce applies the same estimate of the
            // transport to the last, so each one only adds light.
            BakePass::Bounce(_) => (bounce_samples(job.samples), job.seed ^ BOUNCE_SEED),
            _ => (job.samples, job.seed),
        };
        let traced = pass != BakePass::Rough && (job.shadowed || pass != BakePass::Full);
        let sets = if traced {
            sample_pool(job.order, job.sampling, count, seed)
        } else {
            Vec::new()
        };
        // The rough and direct transfer are the same for every channel.
        let repeat = |t: Vec<f64>| t.repeat(channels);
        let transfer = |m: usize, v: usize, p: DVec3, nrm: DVec3| match pass {
            BakePass::Rough => repeat(rough(&job, &bvh, p, nrm, lift)),
            BakePass::Full if job.shadowed => {
                repeat(shadowed_in(pool_set(&sets, seed, m, v), p, nrm, &bvh, lift))
            }
            BakePass::Full => repeat(unshadowed(job.order, nrm)),
            BakePass::Bounce(_) => {
                let mut t = direct[m][v * n..(v + 1) * n].to_vec();
                bounced(
                    p,
                    nrm,
                    &bvh,
                    pool_set(&sets, seed, m, v),
                    lift,
                    surfaces,
                    &mut t,
                );
                t
            }
        };
        let Some(results) = run_pass(
            &job, &points, &normals, &units, threads, cancel, send, pass, keep, &transfer,
        ) else {
            return;
        };
        if keep {
            let mut out: Vec<Vec<f64>> = job
                .meshes
                .iter()
                .map(|m| vec![0.0; m.positions.len() * n])
                .collect();
            for (m, first, c) in results {
                out[m][first * n..first * n + c.len()].copy_from_slice(&c);
            }
            if pass == BakePass::Full {
                direct = out.clone();
            }
            previous = out;
        }
    }
}

/// Sample sets per pass: each vertex traces one of them (chosen by its seed), so that the basis is
/// evaluated once per set rather than once per ray, while neighbouring vertices still draw
/// different sets.
pub const SAMPLE_SETS: usize = 16;

/// The [`SAMPLE_SETS`] sets of a pass.
pub(super) fn sample_pool(
    order: usize,
    sampling: Sampling,
    count: usize,
    seed: u64,
) -> Vec<HemisphereSet> {
    (0..SAMPLE_SETS)
        .map(|k| {
            let set = samples(sampling, count, vertex_seed(seed, usize::MAX, k));
            HemisphereSet::new(order, &set)
        })
        .collect()
}

/// The set of vertex `v` of mesh `m`.
pub(super) fn pool_set(sets: &[HemisphereSet], seed: u64, m: usize, v: usize) -> &HemisphereSet {
    &sets[(vertex_seed(seed, m, v) % sets.len() as u64) as usize]
}

/// Sets the bounces' sample sets apart from the direct pass's (the golden ratio of 2⁶⁴).
const BOUNCE_SEED: u64 = 0x9e37_79b9_7f4a_7c15;

/// Rays per vertex and bounce: the bounced light is smooth, so a quarter of the direct samples
/// (at least 16).
pub fn bounce_samples(samples: usize) -> usize {
    (samples / 4).max(16)
}

/// One pass over every vertex on `threads` workers: each chunk is sent to the owner as it is
/// done; with `keep`, the `f64` results come back too, as (mesh, first vertex, coefficients).
/// `None`: cancelled, or the owner is gone.
#[allow(clippy::too_many_arguments)]
fn run_pass(
    job: &BakeJob,
    points: &[Vec<DVec3>],
    normals: &[Vec<DVec3>],
    units: &[(usize, usize)],
    threads: usize,
    cancel: &AtomicBool,
    send: &mpsc::Sender<BakeChunk>,
    pass: BakePass,
    keep: bool,
    transfer: &(dyn Fn(usize, usize, DVec3, DVec3) -> Vec<f64> + Sync),
) -> Option<Vec<(usize, usize, Vec<f64>)>> {
    let n = job.floats_per_vertex();
    let next = AtomicUsize::new(0);
    let stopped = AtomicBool::new(false);
    let results = std::thread::scope(|s| {
        let workers: Vec<_> = (0..threads)
            .map(|_| {
                s.spawn(|| {
                    let mut kept = Vec::new();
                    loop {
                        let Some(&(m, first)) = units.get(next.fetch_add(1, Ordering::Relaxed))
                        else {
                            return kept;
                        };
                        let end = (first + CHUNK).min(points[m].len());
                        let mut chunk = Vec::with_capacity((end - first) * n);
                        let vertices = points[m][first..end].iter().zip(&normals[m][first..end]);
                        for (v, (&p, &nrm)) in (first..end).zip(vertices) {
                            // Checked per vertex: a dropped baker (on the render thread) waits for
                            // one vertex's rays at most, not a chunk's.
                            if cancel.load(Ordering::Relaxed) {
                                stopped.store(true, Ordering::Relaxed);
                                return kept;
                            }
                            chunk.extend(transfer(m, v, p, nrm));
                        }
                        let sent = BakeChunk {
                            pass,
                            mesh: m,
                            first,
                            coefficients: chunk.iter().map(|&c| c as f32).collect(),
                        };
                        if send.send(sent).is_err() {
                            stopped.store(true, Ordering::Relaxed);
                            return kept;
                        }
                        if keep {
                            kept.push((m, first, chunk));
                        }
                    }
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap_or_default())
            .collect::<Vec<_>>()
    });
    (!stopped.load(Ordering::Relaxed)).then_some(results)
}

/// The rough transfer: unshadowed, times the visibility towards the sun (see the module doc).
fn rough(job: &BakeJob, bvh: &Bvh, p: DVec3, n: DVec3, lift: f64) -> Vec<f64> {
    let mut t = unshadowed(job.order, n);
    if let Some(sun) = job.sun {
        let ray = Ray::new((p + n * lift).as_vec3(), sun.as_vec3());
        if n != DVec3::ZERO && bvh.any_hit(&ray, 0.0, f32::INFINITY) {
            t.iter_mut().for_each(|c| *c = 0.0);
        }
    }
    t
}
