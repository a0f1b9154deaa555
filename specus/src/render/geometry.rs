//! The geometry arena: the vertices and indices of every resident mesh in a few shared buffers
//! (slabs), so that a pass binds them once and draws each mesh by its offsets. There is no buffer
//! per mesh to bind, nor for wgpu to track per draw, and consecutive draws of one pipeline and
//! material can go out as one indirect multi-draw ([`super::passes::mesh`]).
//!
//! Space in a slab is handed out by `offset-allocator` (Sebastian Aaltonen's two-level
//! bin allocator: O(1) allocation and free, neighbours merged). A slab whose space runs out grows
//! to twice its size (or to what the mesh needs), its meshes copied over on the GPU, until it
//! reaches the device's buffer limit; then another slab opens. Slabs start small
//! ([`FIRST_VERTICES`], [`FIRST_INDICES`]), so that a small scene holds little memory.

use offset_allocator::{Allocation, Allocator};

use rustc_hash::FxHashMap;

use super::RenderError;
use super::vertex::Vertex;
use crate::scene::ContentKey;

/// Vertices and indices of a new slab.
const FIRST_VERTICES: u32 = 1 << 16;
const FIRST_INDICES: u32 = 1 << 18;
/// Allocations a slab's allocator has room for at first (it grows with the slab).
const FIRST_ALLOCS: u32 = 1 << 14;

/// Where one mesh's elements lie in a slab's buffer: `len` elements from `offset`.
#[derive(Clone, Copy)]
pub(crate) struct Span {
    pub offset: u32,
    pub len: u32,
    alloc: Allocation,
}

impl std::fmt::Debug for Span {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}..{}", self.offset, self.offset + self.len)
    }
}

/// A resident mesh: its slab, its vertices and indices there, and what the pipelines need to know.
#[derive(Debug, Clone, Copy)]
pub(crate) struct GpuPrimitives {
    pub slab: u32,
    pub vertices: Span,
    pub indices: Span,
    pub has_colors: bool,
    pub topology: ermes::Topology,
}

impl GpuPrimitives {
    /// The range of the index buffer a draw of this mesh reads.
    pub fn index_range(&self) -> std::ops::Range<u32> {
        self.indices.offset..self.indices.offset + self.indices.len
    }

    /// The value added to each index (the mesh's first vertex in the slab).
    pub fn base_vertex(&self) -> i32 {
        // Vertex spaces are capped below `i32::MAX` elements ([`Geometry::new`]).
        self.vertices.offset as i32
    }

    pub fn index_count(&self) -> u32 {
        self.indices.len
    }
}

/// One buffer of a slab with its allocator: elements of `stride` bytes.
struct Space {
    buffer: wgpu::Buffer,
    alloc: Allocator,
    capacity: u32,
    max_allocs: u32,
    stride: u64,
    usage: wgpu::BufferUsages,
    label: &'static str,
}

impl std::fmt::Debug for Space {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Space")
            .field("label", &self.label)
            .field("capacity", &self.capacity)
            .finish_non_exhaustive()
    }
}

impl Space {
    fn new(
        device: &wgpu::Device,
        label: &'static str,
        usage: wgpu::BufferUsages,
        stride: u64,
        capacity: u32,
        max_allocs: u32,
    ) -> Space {
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some(label),
            size: stride * u64::from(capacity),
            usage: usage | wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        Space {
            buffer,
            alloc: Allocator::with_max_allocs(capacity, max_allocs),
            capacity,
            max_allocs,
            stride,
            usage,
            label,
        }
    }

    fn allocate(&mut self, len: u32) -> Option<Span> {
        let alloc = self.alloc.allocate(len)?;
        Some(Span {
            offset: alloc.offset,
            len,
            alloc,
        })
    }

    /// Whether `len` elements fit now.
    fn fits(&mut self, len: u32) -> bool {
        match self.allocate(len) {
            Some(span) => {
                self.alloc.free(span.alloc);
                true
            }
            None => false,
        }
    }

    /// Replaces the buffer by one of `capacity` elements (and room for `max_allocs` allocations),
    /// moving the `spans` into it: allocated anew in order (a fresh allocator packs them end to
    /// end, so they fit whenever their total does) and copied by `encoder`.
    fn regrow<'a>(
        &mut self,
        device: &wgpu::Device,
        encoder: &mut wgpu::CommandEncoder,
        capacity: u32,
        max_allocs: u32,
        spans: impl Iterator<Item = &'a mut Span>,
    ) {
        let mut next = Space::new(
            device,
            self.label,
            self.usage,
            self.stride,
            capacity,
            max_allocs,
        );
        for old in spans {
            let Some(new) = next.allocate(old.len) else {
                unreachable!("a larger fresh space packs the old one's spans")
            };
            encoder.copy_buffer_to_buffer(
                &self.buffer,
                u64::from(old.offset) * self.stride,
                &next.buffer,
                u64::from(new.offset) * self.stride,
                u64::from(new.len) * self.stride,
            );
            *old = new;
        }
        *self = next;
    }
}

fn vertex_span(m: &mut GpuPrimitives) -> &mut Span {
    &mut m.vertices
}

fn index_span(m: &mut GpuPrimitives) -> &mut Span {
    &mut m.indices
}

/// A vertex space and an index space.
#[derive(Debug)]
struct Slab {
    vertices: Space,
    indices: Space,
    meshes: usize,
}

/// The arena of resident meshes, by the content key of what they were built from.
#[derive(Debug)]
pub(crate) struct Geometry {
    slabs: Vec<Slab>,
    meshes: FxHashMap<ContentKey, GpuPrimitives>,
    /// The most elements a vertex or index space may hold (the device's buffer limit).
    max_vertices: u32,
    max_indices: u32,
    /// Slab growths so far (each moves the slab's meshes).
    pub growths: usize,
}

fn elements(limit: u64, stride: u64) -> u32 {
    (limit / stride).min(i32::MAX as u64) as u32
}

impl Geometry {
    pub fn new(device: &wgpu::Device) -> Geometry {
        let limit = device.limits().max_buffer_size;
        Geometry {
            slabs: Vec::new(),
            meshes: FxHashMap::default(),
            max_vertices: elements(limit, size_of::<Vertex>() as u64),
            max_indices: elements(limit, 4),
            growths: 0,
        }
    }

    pub fn get(&self, key: &ContentKey) -> Option<&GpuPrimitives> {
        self.meshes.get(key)
    }

    pub fn contains(&self, key: &ContentKey) -> bool {
        self.meshes.contains_key(key)
    }

    pub fn len(&self) -> usize {
        self.meshes.len()
    }

    /// Slabs open (each a vertex and an index buffer).
    pub fn slab_count(&self) -> usize {
        self.slabs.len()
    }

    /// The vertex and index buffers of slab `slab`.
    pub fn buffers(&self, slab: u32) -> Option<(&wgpu::Buffer, &wgpu::Buffer)> {
        self.slabs
            .get(slab as usize)
            .map(|s| (&s.vertices.buffer, &s.indices.buffer))
    }

    /// Bytes of the slabs' buffers.
    pub fn memory_bytes(&self) -> u64 {
        self.slabs
            .iter()
            .map(|s| s.vertices.buffer.size() + s.indices.buffer.size())
            .sum()
    }

    /// Makes `vertices` and `indices` resident under `key` (replacing what was there), written by
    /// `queue` before the next submission. `node` names the mesh in the error when it exceeds the
    /// device's buffer limit.
    #[allow(clippy::too_many_arguments)]
    pub fn insert(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        node: ermes::NodeId,
        key: ContentKey,
        vertices: &[Vertex],
        indices: &[u32],
        flags: (bool, ermes::Topology),
    ) -> Result<(), RenderError> {
        let (nv, ni) = (vertices.len(), indices.len());
        if nv == 0 || ni == 0 {
            return Ok(());
        }
        let too_large = RenderError::MeshTooLarge {
            node,
            vertices: nv,
            indices: ni,
            max_bytes: device.limits().max_buffer_size,
        };
        if nv > self.max_vertices as usize || ni > self.max_indices as usize {
            return Err(too_large);
        }
        self.remove(&key);
        let (nv, ni) = (nv as u32, ni as u32);
        let (slab, v, i) = self.place(device, queue, nv, ni).ok_or(too_large)?;
        let s = &self.slabs[slab];
        queue.write_buffer(
            &s.vertices.buffer,
            u64::from(v.offset) * s.vertices.stride,
            bytemuck::cast_slice(vertices),
        );
        queue.write_buffer(
            &s.indices.buffer,
            u64::from(i.offset) * s.indices.stride,
            bytemuck::cast_slice(indices),
        );
        self.slabs[slab].meshes += 1;
        self.meshes.insert(
            key,
            GpuPrimitives {
                slab: slab as u32,
                vertices: v,
                indices: i,
                has_colors: flags.0,
                topology: flags.1,
            },
        );
        Ok(())
    }

    /// Room for `nv` vertices and `ni` indices: in an open slab, in the last one grown, or in a
    /// new one; `None` for a mesh no slab within the limits can take.
    fn place(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        nv: u32,
        ni: u32,
    ) -> Option<(usize, Span, Span)> {
        for (k, s) in self.slabs.iter_mut().enumerate() {
            if let Some(v) = s.vertices.allocate(nv) {
                if let Some(i) = s.indices.allocate(ni) {
                    return Some((k, v, i));
                }
                s.vertices.alloc.free(v.alloc);
            }
        }
        // Grow the last slab where it may grow, else open one.
        if let Some(last) = self.slabs.len().checked_sub(1)
            && let Some(placed) = self.grow(device, queue, last, nv, ni)
        {
            return Some(placed);
        }
        let grown = |first: u32, need: u32, max: u32| {
            first
                .max(need.saturating_mul(2).next_power_of_two())
                .min(max)
        };
        let mut s = Slab {
            vertices: Space::new(
                device,
                "specus vertices",
                wgpu::BufferUsages::VERTEX,
                size_of::<Vertex>() as u64,
                grown(FIRST_VERTICES, nv, self.max_vertices).max(nv),
                FIRST_ALLOCS,
            ),
            indices: Space::new(
                device,
                "specus indices",
                wgpu::BufferUsages::INDEX,
                4,
                grown(FIRST_INDICES, ni, self.max_indices).max(ni),
                FIRST_ALLOCS,
            ),
            meshes: 0,
        };
        // A mesh within a bin's rounding of the limit does not fit even a fresh slab.
        let (v, i) = (s.vertices.allocate(nv)?, s.indices.allocate(ni)?);
        self.slabs.push(s);
        Some((self.slabs.len() - 1, v, i))
    }

    /// Grows slab `k`'s spaces that cannot take `nv` vertices / `ni` indices (to twice their size,
    /// or more to fit) and places the mesh there; `None` (nothing changed) if such a space is at
    /// the limit.
    fn grow(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        k: usize,
        nv: u32,
        ni: u32,
    ) -> Option<(usize, Span, Span)> {
        let allocs = 2 * (self.slabs[k].meshes as u32 + 1);
        let target = |space: &mut Space, need: u32, max: u32| -> Option<Option<(u32, u32)>> {
            if space.fits(need) {
                return Some(None);
            }
            // Twice what is in use with the mesh at least, so that the spans packed anew always
            // fit (the allocator's bins round a request up by less than an eighth).
            let cap = u64::from(space.capacity);
            let used = cap - u64::from(space.alloc.storage_report().total_free_space);
            let least = 2 * (used + u64::from(need));
            let want = (2 * cap).max(least).min(u64::from(max));
            (want >= least).then_some(Some((want as u32, space.max_allocs.max(allocs))))
        };
        let slab = &mut self.slabs[k];
        let grow_v = target(&mut slab.vertices, nv, self.max_vertices)?;
        let grow_i = target(&mut slab.indices, ni, self.max_indices)?;
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("specus geometry growth"),
        });
        let slab_index = k as u32;
        type Pick = fn(&mut GpuPrimitives) -> &mut Span;
        let spaces: [(_, _, Pick); 2] = [
            (grow_v, &mut slab.vertices, vertex_span),
            (grow_i, &mut slab.indices, index_span),
        ];
        for (grow, space, pick) in spaces {
            if let Some((capacity, allocs)) = grow {
                let spans = self
                    .meshes
                    .values_mut()
                    .filter(|m| m.slab == slab_index)
                    .map(pick);
                space.regrow(device, &mut encoder, capacity, allocs, spans);
            }
        }
        if grow_v.is_some() || grow_i.is_some() {
            queue.submit([encoder.finish()]);
            self.growths += 1;
        }
        let v = slab.vertices.allocate(nv)?;
        match slab.indices.allocate(ni) {
            Some(i) => Some((k, v, i)),
            None => {
                slab.vertices.alloc.free(v.alloc);
                None
            }
        }
    }

    /// Frees the mesh under `key`, if resident.
    pub fn remove(&mut self, key: &ContentKey) {
        if let Some(m) = self.meshes.remove(key) {
            self.free(&m);
        }
    }

    fn free(&mut self, m: &GpuPrimitives) {
        if let Some(s) = self.slabs.get_mut(m.slab as usize) {
            s.vertices.alloc.free(m.vertices.alloc);
            s.indices.alloc.free(m.indices.alloc);
            s.meshes -= 1;
        }
    }

    /// Keeps the meshes whose key `keep` accepts, freeing the others' space.
    pub fn retain(&mut self, keep: impl Fn(&ContentKey) -> bool) {
        let gone: Vec<ContentKey> = self.meshes.keys().filter(|k| !keep(k)).copied().collect();
        for key in gone {
            self.remove(&key);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gpu::Gpu;
    use crate::render::targets::map_for_reading;

    /// A mesh of `n` vertices whose every float encodes (mesh, vertex), and `2n` indices.
    fn mesh(id: u32, n: u32) -> (Vec<Vertex>, Vec<u32>) {
        let v = (0..n)
            .map(|j| {
                let x = (id * 100_000 + j) as f32;
                Vertex {
                    position: [x, -x, 1.0],
                    normal: [0.0, 0.0, 1.0],
                    uv: [x, 0.5],
                    color: [1.0; 4],
                    tangent: [0.0; 4],
                    uv1: [0.0; 2],
                }
            })
            .collect();
        let i = (0..2 * n).map(|k| (k * 7 + id) % n).collect();
        (v, i)
    }

    fn read(gpu: &Gpu, buffer: &wgpu::Buffer, bytes: std::ops::Range<u64>) -> Vec<u8> {
        let staging = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: None,
            size: bytes.end - bytes.start,
            usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let mut e = gpu.device.create_command_encoder(&Default::default());
        e.copy_buffer_to_buffer(buffer, bytes.start, &staging, 0, bytes.end - bytes.start);
        gpu.queue.submit([e.finish()]);
        map_for_reading(&gpu.device, &staging).expect("mapping");
        let data = staging
            .slice(..)
            .get_mapped_range()
            .expect("mapped")
            .to_vec();
        staging.unmap();
        data
    }

    /// Meshes put in, freed and put in again, through growths that move them: each one's
    /// vertices and indices read back from the GPU are what was given, and no two overlap.
    #[test]
    fn meshes_survive_growth_and_frees_and_never_overlap() {
        let Ok(gpu) = Gpu::headless() else {
            panic!("no GPU adapter (install mesa-vulkan-drivers)")
        };
        let mut g = Geometry::new(&gpu.device);
        let node = ermes::NodeId(1);
        let key = |id: u32| [u64::from(id), 0];
        let mut live: Vec<u32> = Vec::new();
        // 60 meshes of 1000..4000 vertices: 150 000 vertices, past the first slab's 65 536.
        let put = |g: &mut Geometry, id: u32, n: u32| {
            let (v, i) = mesh(id, n);
            let flags = (false, ermes::Topology::Triangles);
            g.insert(&gpu.device, &gpu.queue, node, key(id), &v, &i, flags)
                .expect("insert");
        };
        for id in 0..60 {
            put(&mut g, id, 1000 + 50 * id);
            live.push(id);
            if id % 3 == 2 {
                let gone = live.remove(live.len() / 2);
                g.remove(&key(gone));
            }
        }
        assert!(g.growths >= 2, "{} growths", g.growths);
        assert_eq!(g.len(), live.len());
        let mut taken: Vec<(u32, u32, u32)> = Vec::new();
        for &id in &live {
            let m = *g.get(&key(id)).expect("resident");
            let (vb, ib) = g.buffers(m.slab).expect("slab");
            let (v, i) = mesh(id, 1000 + 50 * id);
            let stride = size_of::<Vertex>() as u64;
            let vs = u64::from(m.vertices.offset) * stride;
            let got = read(&gpu, vb, vs..vs + u64::from(m.vertices.len) * stride);
            assert_eq!(
                got,
                bytemuck::cast_slice::<Vertex, u8>(&v),
                "mesh {id} vertices"
            );
            let is = u64::from(m.indices.offset) * 4;
            let got = read(&gpu, ib, is..is + u64::from(m.indices.len) * 4);
            assert_eq!(
                got,
                bytemuck::cast_slice::<u32, u8>(&i),
                "mesh {id} indices"
            );
            taken.push((
                m.slab,
                m.vertices.offset,
                m.vertices.offset + m.vertices.len,
            ));
        }
        taken.sort();
        for w in taken.windows(2) {
            assert!(w[0].0 != w[1].0 || w[0].2 <= w[1].1, "overlap {w:?}");
        }
        // Freeing everything and refilling reuses the space: no further growth.
        let growths = g.growths;
        g.retain(|_| false);
        assert_eq!(g.len(), 0);
        for id in 100..110 {
            put(&mut g, id, 3000);
        }
        assert_eq!(g.growths, growths);
        assert_eq!(g.slab_count(), 1);
    }

    #[test]
    fn a_mesh_past_the_buffer_limit_is_refused_with_its_node() {
        let Ok(gpu) = Gpu::headless() else {
            panic!("no GPU adapter (install mesa-vulkan-drivers)")
        };
        let mut g = Geometry::new(&gpu.device);
        g.max_vertices = 1000;
        let (v, i) = mesh(0, 1001);
        let e = g
            .insert(
                &gpu.device,
                &gpu.queue,
                ermes::NodeId(42),
                [1, 2],
                &v,
                &i,
                (false, ermes::Topology::Triangles),
            )
            .expect_err("too large");
        assert!(
            e.to_string().contains("#42") || e.to_string().contains("42"),
            "{e}"
        );
        assert_eq!(g.len(), 0);
        // Empty primitives are nothing to draw, not an error.
        g.insert(
            &gpu.device,
            &gpu.queue,
            ermes::NodeId(43),
            [3, 4],
            &[],
            &[],
            (false, ermes::Topology::Triangles),
        )
        .expect("empty");
        assert_eq!(g.len(), 0);
    }
}
