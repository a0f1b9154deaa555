//! Spherical-harmonic relighting on the GPU (seed H1, H6): each lighter's per-vertex transfer
//! vectors in one storage buffer, its light vector in the frame uniforms, the dot product in the
//! vertex shader.
//!
//! On each extraction ([`ShLighting::prepare_extraction`]) every lighter's job is derived from its
//! drawables (positions and normals in the lighter group's frame, so moving the camera or the whole
//! group re-bakes nothing); a job whose key (the lighter's parameters, each drawable's primitives and
//! its transform relative to the group) is unchanged keeps its baker and coefficients, a new one
//! starts a [`Baker`]; the last few jobs that left the extraction (a hidden lighter) are kept, so
//! that showing the lighter again re-bakes nothing. Each frame ([`ShLighting::prepare_frame`]) the finished chunks are copied into
//! the buffer, and each lighter's light vector is computed: for every directional light that lights
//! the lighter's group, its colour times the basis at the direction towards it turned into the
//! group's frame (`E · Y(R⁻¹ s)`, which equals rotating the light's coefficients by `R⁻¹`), plus
//! the sky's coefficients about the world's (the root's) up in that frame ([`crate::sh::sky`]),
//! plus the environment map's, projected once and rotated into that frame
//! ([`super::sh_environment`]).
//! Nothing is re-projected per vertex when the sun moves.
//!
//! With [`RenderSettings::sh_progressive`](super::RenderSettings) (the viewer) frames show the
//! precompute as it goes: until a lighter's rough pass is complete its subtree is lit per pixel as
//! without it, then the rough result, refined chunk by chunk. Without (playback, replay, tests),
//! a frame waits for the precompute, so every frame is the same on every machine.

use std::collections::HashMap;
use std::hash::{Hash, Hasher};

use std::sync::Arc;

use ermes::{LightDesc, LighterDesc, NodeId, PrimitivesDesc, SgNodeDesc, ShSampling, ShTransfer};
use glam::{DMat3, DMat4, DVec3};

use super::sh_environment::{EnvironmentCache, in_group_frame, world_to_group_rotation};
use crate::scene::{ContentKey, Drawable, Extracted, SceneGraph};
use crate::sh::{
    BakeChunk, BakeJob, BakeMesh, BakePass, Baker, Sampling, ShStoreError, SubdivideError, eval,
    job_digest, load, save, sky, subdivide,
};

/// Coefficients per lighter in the frame uniforms (order 8).
pub(crate) const MAX_SH_COEFFS: usize = (ermes::MAX_SH_ORDER * ermes::MAX_SH_ORDER) as usize;

/// Jobs kept for lighters that left the extraction.
const IDLE_JOBS: usize = 4;

/// Where a drawable's coefficients are: first float, coefficients per transfer vector, lighter
/// slot, transfer vectors per vertex (1, or 3 for red, green and blue).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub(crate) struct ShSlot {
    pub base: u32,
    pub count: u32,
    pub lighter: u32,
    pub channels: u32,
}

/// One lighter's precompute.
#[derive(Debug)]
struct LighterJob {
    key: u64,
    /// The store's digest of the job ([`job_digest`]).
    digest: [u64; 2],
    node: NodeId,
    order: usize,
    /// Transfer vectors per vertex ([`BakeJob::channels`]).
    channels: usize,
    /// The meshes' drawables, in job order, and their vertex counts.
    meshes: Vec<(NodeId, usize)>,
    /// Per mesh, the subdivided primitives baked and drawn instead of the node's, and their key
    /// (`None`: the node's own; [`LighterDesc::max_edge`]).
    subdivided: Vec<Option<(ContentKey, Arc<PrimitivesDesc>)>>,
    /// All coefficients, mesh after mesh (what the GPU buffer holds for this lighter).
    coefficients: Vec<f32>,
    /// Per vertex: the best pass written so far (`None`: nothing yet).
    vertex_pass: Vec<Option<BakePass>>,
    /// First vertex of each mesh in `coefficients` / (`channels · order²`).
    mesh_start: Vec<usize>,
    /// The pass that finishes a vertex.
    final_pass: BakePass,
    baker: Option<Baker>,
    /// Vertices with their final pass, and with any.
    refined: usize,
    written: usize,
}

impl LighterJob {
    /// Writes a finished chunk of job `k` (unless it would replace a better pass) and queues its
    /// upload.
    fn apply(&mut self, k: usize, chunk: BakeChunk, dirty: &mut Vec<(usize, usize, usize)>) {
        let n = self.channels * self.order * self.order;
        let Some(&start) = self.mesh_start.get(chunk.mesh) else {
            return;
        };
        let first_vertex = start + chunk.first;
        let count = chunk.coefficients.len() / n.max(1);
        let Some(passes) = self.vertex_pass.get_mut(first_vertex..first_vertex + count) else {
            return;
        };
        // A rough chunk never replaces a full one.
        if passes.iter().any(|p| p.is_some_and(|p| p > chunk.pass)) {
            return;
        }
        self.written += passes.iter().filter(|p| p.is_none()).count();
        if chunk.pass == self.final_pass {
            self.refined += count;
        }
        passes.fill(Some(chunk.pass));
        let at = first_vertex * n;
        self.coefficients[at..at + chunk.coefficients.len()].copy_from_slice(&chunk.coefficients);
        dirty.push((k, at, chunk.coefficients.len()));
    }
}

/// How far the precompute a frame waits for has come: vertices with their final transfer, of all
/// the frame's SH-lit vertices.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShProgress {
    pub refined: usize,
    pub vertices: usize,
    /// The frame still waits (false: the last call of a wait, which is over).
    pub waiting: bool,
}

/// Called about every 100 ms while a frame waits for the SH precompute, and once when the wait
/// is over (playback's progress bar).
pub type ShObserver = Box<dyn FnMut(ShProgress) + Send>;

/// The GPU side of SH lighting (see the module doc).
#[derive(Debug)]
pub(crate) struct ShLighting {
    jobs: Vec<LighterJob>,
    /// Jobs of lighters not in the last extraction, most recent first, at most [`IDLE_JOBS`].
    idle: Vec<LighterJob>,
    /// Each SH-lit drawable's slot, by mesh node.
    slots: HashMap<NodeId, ShSlot>,
    /// The subdivided primitives of the drawables whose lighter subdivides, by mesh node.
    subdivided: HashMap<NodeId, (ContentKey, Arc<PrimitivesDesc>)>,
    pub buffer: wgpu::Buffer,
    /// Bumped when `buffer` is re-created (bind groups holding it are rebuilt).
    pub generation: u64,
    /// Float offset of each job's coefficients in `buffer`.
    offsets: Vec<usize>,
    /// Chunks to upload: (job, first float, count).
    dirty: Vec<(usize, usize, usize)>,
    threads: usize,
    /// Frames show the precompute as it goes (else each frame waits for it to finish).
    pub progressive: bool,
    /// Told how a wait for the precompute goes.
    pub observer: ObserverSlot,
    /// The folder of stored results ([`crate::sh::save`]; `None`: nothing is stored).
    pub store: Option<std::path::PathBuf>,
    /// Store files that could not be read (the job was computed again) or written, since the
    /// last [`ShLighting::take_store_errors`].
    store_errors: Vec<ShStoreError>,
    /// The lighters' environment maps, projected in the world.
    environments: EnvironmentCache,
    /// Vertices whose transfer came from the store, over the renderer's life.
    pub stored: usize,
}

/// An [`ShObserver`] or none, in a `Debug` struct.
#[derive(Default)]
pub(crate) struct ObserverSlot(pub Option<ShObserver>);

impl std::fmt::Debug for ObserverSlot {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(if self.0.is_some() {
            "Some(observer)"
        } else {
            "None"
        })
    }
}

fn storage(device: &wgpu::Device, floats: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("specus sh coefficients"),
        size: (floats.max(4) * 4) as u64,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// The key of a lighter's job: its parameters and its drawables' content and placement.
fn job_key(desc: &LighterDesc, meshes: &[(&Drawable, DMat4)]) -> u64 {
    let mut h = std::collections::hash_map::DefaultHasher::new();
    (desc.order, desc.samples, desc.seed).hash(&mut h);
    (desc.sampling as u8, desc.transfer as u8, desc.bounces).hash(&mut h);
    desc.max_edge.to_bits().hash(&mut h);
    for (d, m) in meshes {
        d.mesh.hash(&mut h);
        d.primitives_key.hash(&mut h);
        m.to_cols_array().map(f64::to_bits).hash(&mut h);
        // The albedo matters to bounces only.
        if desc.bounces > 0 {
            albedo(d).map(f64::to_bits).hash(&mut h);
        }
    }
    h.finish()
}

/// Triangles a mesh may have once subdivided; past it, the lighter's edge is doubled for that mesh
/// until it fits.
const SUBDIVIDE_BUDGET: usize = 1 << 21;

/// `p` subdivided to edges of at most `max_edge` metres through `linear` (the mesh's frame to the
/// lighter's), the edge doubled until it fits [`SUBDIVIDE_BUDGET`], and its key: derived from the
/// primitives' key, the edge and `linear` (instances placed alike share it, and are drawn
/// instanced). `None`: nothing to split.
fn subdivided(
    p: &PrimitivesDesc,
    key: ContentKey,
    linear: DMat3,
    max_edge: f32,
) -> Option<(ContentKey, Arc<PrimitivesDesc>)> {
    let mut edge = f64::from(max_edge);
    let desc = loop {
        match subdivide(p, linear, edge, SUBDIVIDE_BUDGET) {
            Ok(d) => break d,
            Err(SubdivideError::OverBudget { .. }) if edge < f64::MAX / 2.0 => edge *= 2.0,
            Err(_) => return None,
        }
    };
    if desc.indices.len() == p.indices.len() {
        return None;
    }
    let derived = |salt: u64| {
        let mut h = std::collections::hash_map::DefaultHasher::new();
        (salt, key, max_edge.to_bits()).hash(&mut h);
        linear.to_cols_array().map(f64::to_bits).hash(&mut h);
        h.finish()
    };
    Some(([derived(1), derived(2)], Arc::new(desc)))
}

/// A drawable's albedo for interreflection: its diffuse colour (linear rgb, without its textures).
fn albedo(d: &Drawable) -> [f64; 3] {
    let [r, g, b, _] = d.material_desc.diffuse.map(f64::from);
    [r, g, b].map(|c| c.clamp(0.0, 1.0))
}

/// The unit directions towards the directional lights that light `group` (lights attached to it or
/// to an ancestor), with their colours, in the frame's world.
fn lights_of(scene: &SceneGraph, ex: &Extracted, group: NodeId) -> Vec<(usize, DVec3, [f32; 3])> {
    let mut ancestors = vec![group];
    let mut cur = scene.node(group).and_then(|n| n.parent());
    while let Some(p) = cur {
        ancestors.push(p);
        cur = scene.node(p).and_then(|n| n.parent());
    }
    // As for drawables (`SceneGraph::scope_lights`): lights beyond the 64th light everything.
    ex.lights
        .iter()
        .enumerate()
        .filter(|(i, l)| *i >= 64 || ancestors.contains(&l.scope))
        .filter_map(|(i, l)| match l.light {
            LightDesc::Directional { direction, color } => {
                let s = -DVec3::from(direction.map(f64::from)).normalize_or_zero();
                (s != DVec3::ZERO).then_some((i, s, color))
            }
            _ => None,
        })
        .collect()
}

impl ShLighting {
    pub fn new(device: &wgpu::Device) -> ShLighting {
        let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
        ShLighting {
            jobs: Vec::new(),
            idle: Vec::new(),
            slots: HashMap::new(),
            subdivided: HashMap::new(),
            buffer: storage(device, 0),
            generation: 0,
            offsets: Vec::new(),
            dirty: Vec::new(),
            // One core stays with the renderer.
            threads: threads.saturating_sub(1).max(1),
            progressive: false,
            observer: ObserverSlot::default(),
            store: None,
            store_errors: Vec::new(),
            environments: EnvironmentCache::default(),
            stored: 0,
        }
    }

    /// The slot of a drawable's coefficients, if a lighter lights it.
    pub fn slot(&self, mesh: NodeId) -> Option<ShSlot> {
        self.slots.get(&mesh).copied()
    }

    /// The primitives drawn for a mesh whose lighter subdivides it, with their key.
    pub fn subdivided(&self, mesh: NodeId) -> Option<(ContentKey, &PrimitivesDesc)> {
        self.subdivided.get(&mesh).map(|(k, p)| (*k, &**p))
    }

    /// The keys of every subdivided mesh the jobs hold (idle ones too), which stay resident.
    pub fn subdivided_keys(&self) -> impl Iterator<Item = ContentKey> + '_ {
        self.jobs
            .iter()
            .chain(&self.idle)
            .flat_map(|j| j.subdivided.iter().flatten().map(|(k, _)| *k))
    }

    /// Sets up the jobs of a new extraction (see the module doc).
    pub fn prepare_extraction(
        &mut self,
        device: &wgpu::Device,
        scene: &SceneGraph,
        ex: &Extracted,
    ) {
        // The jobs of the last extraction first, then the idle ones (most recent first).
        let mut old: Vec<LighterJob> = std::mem::take(&mut self.jobs);
        old.append(&mut self.idle);
        for (k, lighter) in ex.lighters.iter().enumerate() {
            // Composed along the tree path from the lighter's group, not through the frame's
            // anchor, so that the key does not change (by rounding) when the viewer moves.
            let drawables: Vec<(&Drawable, DMat4)> = ex
                .drawables
                .iter()
                .filter(|d| d.shown && d.lighter == Some(k))
                .filter_map(|d| Some((d, scene.anchored_transform(lighter.scope, d.mesh)?)))
                .collect();
            let key = job_key(&lighter.desc, &drawables);
            if let Some(i) = old
                .iter()
                .position(|j| j.key == key && j.node == lighter.node)
            {
                self.jobs.push(old.remove(i));
                continue;
            }
            let mut meshes = Vec::new();
            let mut bake = Vec::new();
            let mut subdivisions = Vec::new();
            for (d, m) in &drawables {
                let Some(SgNodeDesc::Primitives(p)) =
                    scene.node(d.primitives).and_then(|n| n.desc())
                else {
                    continue;
                };
                let sub = (lighter.desc.max_edge > 0.0)
                    .then(|| {
                        let linear = DMat3::from_mat4(*m);
                        subdivided(p, d.primitives_key, linear, lighter.desc.max_edge)
                    })
                    .flatten();
                let p = sub.as_ref().map_or(p, |(_, s)| &**s);
                subdivisions.push(sub.clone());
                let normal = DMat3::from_mat4(*m).inverse().transpose();
                bake.push(BakeMesh {
                    positions: p
                        .positions
                        .iter()
                        .map(|v| m.transform_point3(DVec3::from(v.map(f64::from))))
                        .collect(),
                    normals: p
                        .normals
                        .iter()
                        .map(|n| (normal * DVec3::from(n.map(f64::from))).normalize_or_zero())
                        .collect(),
                    indices: p.indices.clone(),
                    albedo: albedo(d),
                });
                meshes.push((d.mesh, p.positions.len()));
            }
            let order = lighter.desc.order as usize;
            let vertices: usize = meshes.iter().map(|m| m.1).sum();
            let rotation = DMat3::from_mat4(lighter.world.inverse());
            let sun = lights_of(scene, ex, lighter.scope)
                .first()
                .map(|(_, s, _)| (rotation * *s).normalize_or_zero())
                .filter(|s| *s != DVec3::ZERO);
            let job = BakeJob {
                order,
                samples: lighter.desc.samples as usize,
                sampling: match lighter.desc.sampling {
                    ShSampling::Jittered => Sampling::Jittered,
                    ShSampling::Hammersley => Sampling::Hammersley,
                },
                shadowed: lighter.desc.transfer == ShTransfer::Shadowed,
                seed: lighter.desc.seed,
                sun,
                bounces: lighter.desc.bounces.min(ermes::MAX_SH_BOUNCES) as usize,
                meshes: bake,
            };
            let final_pass = job.final_pass();
            let digest = job_digest(&job);
            let stored = match &self.store {
                Some(dir) => match load(dir, digest, order, job.channels(), vertices) {
                    Ok(c) => c,
                    Err(e) => {
                        self.store_errors.push(e);
                        None
                    }
                },
                None => None,
            };
            let mut mesh_start = Vec::with_capacity(meshes.len());
            let mut acc = 0;
            for m in &meshes {
                mesh_start.push(acc);
                acc += m.1;
            }
            let from_store = stored.is_some();
            self.stored += if from_store { vertices } else { 0 };
            let (channels, per_vertex) = (job.channels(), job.floats_per_vertex());
            self.jobs.push(LighterJob {
                key,
                digest,
                node: lighter.node,
                order,
                channels,
                meshes,
                subdivided: subdivisions,
                coefficients: stored.unwrap_or_else(|| vec![0.0; vertices * per_vertex]),
                vertex_pass: vec![from_store.then_some(final_pass); vertices],
                mesh_start,
                final_pass,
                baker: (!from_store).then(|| Baker::start(job, self.threads)),
                refined: if from_store { vertices } else { 0 },
                written: if from_store { vertices } else { 0 },
            });
        }
        // Jobs no longer extracted (a hidden lighter, a changed subtree) stay a while, so that
        // showing or restoring it again re-bakes nothing.
        old.truncate(IDLE_JOBS);
        self.idle = old;
        // The buffer: every job's coefficients, in job order.
        self.offsets.clear();
        self.slots.clear();
        self.subdivided.clear();
        let mut total = 0;
        for (k, j) in self.jobs.iter().enumerate() {
            self.offsets.push(total);
            let n = j.order * j.order;
            for (&(mesh, _), sub) in j.meshes.iter().zip(&j.subdivided) {
                if let Some(sub) = sub {
                    self.subdivided.insert(mesh, sub.clone());
                }
            }
            for (&(mesh, _), &start) in j.meshes.iter().zip(&j.mesh_start) {
                self.slots.insert(
                    mesh,
                    ShSlot {
                        base: (total + start * n * j.channels) as u32,
                        count: n as u32,
                        lighter: k as u32,
                        channels: j.channels as u32,
                    },
                );
            }
            total += j.coefficients.len();
        }
        if (total.max(4) * 4) as u64 != self.buffer.size() {
            self.buffer = storage(device, total);
            self.generation += 1;
        }
        self.dirty = (0..self.jobs.len())
            .map(|k| (k, 0, self.jobs[k].coefficients.len()))
            .collect();
    }

    /// Copies finished chunks into the buffer and returns what the frame's SH uniforms are made
    /// of: the light vectors, per lighter the mask (by index in `ex.lights`, which the caller maps
    /// to slots) of the lights its SH term replaces, and the bits of the lighters that are ready.
    pub fn prepare_frame(
        &mut self,
        queue: &wgpu::Queue,
        scene: &SceneGraph,
        ex: &Extracted,
    ) -> (Vec<[f32; 4]>, [u64; ermes::MAX_LIGHTERS], u32) {
        let mut vectors = vec![[0.0f32; 4]; ermes::MAX_LIGHTERS * MAX_SH_COEFFS];
        let mut replaced = [0u64; ermes::MAX_LIGHTERS];
        let mut ready = 0u32;
        let total_vertices = self.vertices();
        let mut refined_before = 0;
        for (k, job) in self.jobs.iter_mut().enumerate() {
            if let Some(b) = job.baker.take() {
                if self.progressive {
                    for chunk in b.poll() {
                        job.apply(k, chunk, &mut self.dirty);
                    }
                    job.baker = Some(b);
                } else {
                    // The frame waits for the precompute, telling the observer how it goes.
                    loop {
                        let (chunks, over) = b.wait(std::time::Duration::from_millis(100));
                        for chunk in chunks {
                            job.apply(k, chunk, &mut self.dirty);
                        }
                        if over || job.refined >= job.vertex_pass.len() {
                            break;
                        }
                        if let Some(observe) = &mut self.observer.0 {
                            observe(ShProgress {
                                refined: refined_before + job.refined,
                                vertices: total_vertices,
                                waiting: true,
                            });
                        }
                    }
                    if let Some(observe) = &mut self.observer.0 {
                        observe(ShProgress {
                            refined: refined_before + job.refined,
                            vertices: total_vertices,
                            waiting: false,
                        });
                    }
                }
                if job.refined >= job.vertex_pass.len() {
                    job.baker = None;
                    if let Some(dir) = &self.store {
                        let (order, channels) = (job.order, job.channels);
                        match save(dir, job.digest, order, channels, &job.coefficients) {
                            Ok(_) => {}
                            Err(e) => self.store_errors.push(e),
                        }
                    }
                }
            }
            refined_before += job.refined;
            let Some(lighter) = ex.lighters.get(k) else {
                continue;
            };
            if job.written >= job.vertex_pass.len() {
                ready |= 1 << k;
            }
            let rotation = DMat3::from_mat4(lighter.world.inverse());
            for (i, s, color) in lights_of(scene, ex, lighter.scope) {
                replaced[k] |= 1u64.checked_shl(i as u32).unwrap_or(0);
                let y = eval(job.order, (rotation * s).normalize_or_zero());
                for (c, y) in vectors[k * MAX_SH_COEFFS..].iter_mut().zip(&y) {
                    for ch in 0..3 {
                        c[ch] += color[ch] * *y as f32;
                    }
                }
            }
            // The sky, graded about the world's (the root's) up turned into the group's frame.
            let up = (lighter.to_root.inverse() * DVec3::Z).normalize_or(DVec3::Z);
            let d = &lighter.desc;
            for ch in 0..3 {
                let [z, h, g] = [d.sky[ch], d.horizon[ch], d.ground[ch]].map(f64::from);
                if z == 0.0 && h == 0.0 && g == 0.0 {
                    continue;
                }
                let c = sky(job.order, up, z, h, g);
                for (v, c) in vectors[k * MAX_SH_COEFFS..].iter_mut().zip(&c) {
                    v[ch] += *c as f32;
                }
            }
            // The environment map, projected in the world once, turned into the group's frame.
            if let Some((texture, key)) = lighter.environment
                && let Some(world) = self.environments.world(scene, texture, key, job.order)
            {
                let to_group = world_to_group_rotation(lighter.to_root);
                let scale = f64::from(d.environment_scale);
                let c = in_group_frame(&world, to_group, job.order, scale);
                for (ch, c) in c.iter().enumerate() {
                    for (v, c) in vectors[k * MAX_SH_COEFFS..].iter_mut().zip(c) {
                        v[ch] += *c as f32;
                    }
                }
            }
        }
        self.environments.sweep();
        for (k, at, len) in self.dirty.drain(..) {
            let (Some(job), Some(&offset)) = (self.jobs.get(k), self.offsets.get(k)) else {
                continue;
            };
            if len > 0 {
                queue.write_buffer(
                    &self.buffer,
                    ((offset + at) * 4) as u64,
                    bytemuck::cast_slice(&job.coefficients[at..at + len]),
                );
            }
        }
        (vectors, replaced, ready)
    }

    /// The store errors since the last call (each a file that was computed again, or not
    /// written).
    pub fn take_store_errors(&mut self) -> Vec<ShStoreError> {
        std::mem::take(&mut self.store_errors)
    }

    /// Vertices whose full transfer is in the buffer.
    pub fn refined(&self) -> usize {
        self.jobs.iter().map(|j| j.refined).sum()
    }

    /// Vertices with a transfer in the buffer (rough or refined).
    pub fn shaded(&self) -> usize {
        self.jobs.iter().map(|j| j.written).sum()
    }

    /// Vertices lit by SH.
    pub fn vertices(&self) -> usize {
        self.jobs.iter().map(|j| j.vertex_pass.len()).sum()
    }
}
