//! The BVH and its build: binned SAH on centroid bounds, one thread, O(n log n).
//!
//! The build works on 32-byte primitive references (bounds, with the triangle index in the fourth
//! lane of the minimum) that are partitioned in place, so every level is a sequential pass:
//! binning (each reference grows one bin per axis) and partition (which also accumulates the
//! children's bounds and centroid bounds, so no other pass is needed). The split cost counts packets
//! of four triangles (`ceil(n / 4)`), the unit a leaf is tested in. Below the depth
//! `STACK_SIZE - 2 - ceil(log2 n)` splits are at the object median, which bounds the depth (and the
//! traversal stack) whatever the input.

use glam::Vec3;

use super::RaycastError;
use super::triangle::Packet;

/// The most triangles in a leaf (one packet).
pub const MAX_LEAF: usize = 4;
/// The traversal stack's size; the build keeps the tree shallower than this.
pub const STACK_SIZE: usize = 64;

/// Bins per axis for large and small nodes.
const BINS: usize = 16;
const BINS_SMALL: usize = 8;
const SMALL_NODE: usize = 64;
/// SAH costs: a traversal step (two box tests) and a packet test, relative.
const COST_TRAVERSE: f32 = 1.0;
const COST_PACKET: f32 = 1.0;
/// Every node box is grown by this fraction of the scene's largest extent (and one ulp).
const BOX_MARGIN: f32 = 1.0 / (1 << 20) as f32;

/// A node: `f = [min.x, min.y, min.z, a, max.x, max.y, max.z, n]` with `a` and `n` stored as bits.
/// `n == 0`: an interior node whose children are the pair `a`, `a + 1`. `n > 0`: a leaf of `n`
/// triangles in the packets from `a` on.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct Node {
    pub(crate) f: [f32; 8],
}

impl Node {
    const EMPTY: Node = Node { f: [0.0; 8] };

    fn new(lo: [f32; 4], hi: [f32; 4], margin: f32, a: u32, n: u32) -> Node {
        let down = |x: f32| (x - margin).next_down();
        let up = |x: f32| (x + margin).next_up();
        Node {
            f: [
                down(lo[0]),
                down(lo[1]),
                down(lo[2]),
                f32::from_bits(a),
                up(hi[0]),
                up(hi[1]),
                up(hi[2]),
                f32::from_bits(n),
            ],
        }
    }

    #[inline(always)]
    pub(crate) fn first(&self) -> usize {
        self.f[3].to_bits() as usize
    }

    /// Triangles in a leaf; 0 for an interior node.
    #[inline(always)]
    pub(crate) fn count(&self) -> usize {
        self.f[7].to_bits() as usize
    }
}

/// A bounding-volume hierarchy over triangles (see the [module doc](super)).
#[derive(Debug, Clone)]
pub struct Bvh {
    /// Root at 0; index 1 is padding so that sibling pairs share a 64-byte line.
    pub(crate) nodes: Vec<Node>,
    pub(crate) packets: Vec<Packet>,
    /// Original triangle index per packet lane.
    pub(crate) ids: Vec<[u32; 4]>,
    triangles: usize,
    degenerate: usize,
    depth: usize,
}

/// A triangle's bounds; `lo[3]` holds the triangle index's bits, `hi[3]` is 0.
#[derive(Debug, Clone, Copy)]
struct PrimRef {
    lo: [f32; 4],
    hi: [f32; 4],
}

impl PrimRef {
    fn index(&self) -> usize {
        self.lo[3].to_bits() as usize
    }

    /// Twice the box centre (the centroid space of the build).
    #[inline(always)]
    fn centroid(&self) -> [f32; 4] {
        std::array::from_fn(|k| self.lo[k] + self.hi[k])
    }
}

#[inline(always)]
fn min4(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|k| if a[k] < b[k] { a[k] } else { b[k] })
}

#[inline(always)]
fn max4(a: [f32; 4], b: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|k| if a[k] > b[k] { a[k] } else { b[k] })
}

/// An axis-aligned box (lanes 0..3 used), empty when `lo > hi`.
#[derive(Debug, Clone, Copy)]
struct Aabb {
    lo: [f32; 4],
    hi: [f32; 4],
}

impl Aabb {
    const EMPTY: Aabb = Aabb {
        lo: [f32::INFINITY; 4],
        hi: [f32::NEG_INFINITY; 4],
    };

    #[inline(always)]
    fn grow(&mut self, lo: [f32; 4], hi: [f32; 4]) {
        self.lo = min4(self.lo, lo);
        self.hi = max4(self.hi, hi);
    }

    #[inline(always)]
    fn grow_point(&mut self, p: [f32; 4]) {
        self.grow(p, p);
    }

    /// Half the surface area.
    fn half_area(&self) -> f32 {
        let e: [f32; 3] = std::array::from_fn(|k| self.hi[k] - self.lo[k]);
        e[0] * e[1] + e[1] * e[2] + e[2] * e[0]
    }

    fn extent(&self, k: usize) -> f32 {
        self.hi[k] - self.lo[k]
    }
}

#[derive(Debug, Clone, Copy)]
struct Bin {
    b: Aabb,
    n: u32,
}

/// A node still to be built: its slot, its range of references, bounds and centroid bounds.
#[derive(Debug, Clone, Copy)]
struct Task {
    node: usize,
    start: usize,
    end: usize,
    bounds: Aabb,
    centroids: Aabb,
    depth: usize,
}

/// A chosen split: references whose bin on `axis` is `<= bin` go left.
#[derive(Debug, Clone, Copy)]
struct Split {
    axis: usize,
    bin: usize,
    cost: f32,
}

/// Packets a leaf of `n` triangles takes.
#[inline(always)]
fn packets_for(n: usize) -> f32 {
    n.div_ceil(4) as f32
}

fn ceil_log2(n: usize) -> usize {
    n.next_power_of_two().trailing_zeros() as usize
}

/// Whether a triangle is degenerate (zero area), and so left out of a [`Bvh`] and never hit: its
/// cross product computed in `f64` is exactly zero. That is exact for repeated or collinear vertices
/// whenever the `f64` edge vectors are exact (coordinates within a factor of 2^29 of each other,
/// practically always); otherwise it also catches triangles whose area is below the `f64` rounding of
/// the cross product.
pub fn is_degenerate(t: &[Vec3; 3]) -> bool {
    let [a, b, c] = t.map(|p| p.to_array().map(f64::from));
    let e1 = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let e2 = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        e1[1] * e2[2] - e1[2] * e2[1],
        e1[2] * e2[0] - e1[0] * e2[2],
        e1[0] * e2[1] - e1[1] * e2[0],
    ];
    n == [0.0; 3]
}

/// The bin of centroid coordinate `c` (see [`Binning`]).
#[inline(always)]
fn bin_of(c: f32, lo: f32, scale: f32, bins: usize) -> usize {
    // `as` saturates (and maps NaN to 0).
    (((c - lo) * scale) as usize).min(bins - 1)
}

/// Bin geometry of one node: per axis the centroid minimum and `bins / extent` (0 for a flat axis).
#[derive(Debug, Clone, Copy)]
struct Binning {
    lo: [f32; 3],
    scale: [f32; 3],
}

impl Binning {
    fn new(c: &Aabb, bins: usize) -> Binning {
        let scale = std::array::from_fn(|k| {
            let e = c.extent(k);
            if e > 0.0 {
                bins as f32 * (1.0 - 1.0 / 4096.0) / e
            } else {
                0.0
            }
        });
        Binning {
            lo: [c.lo[0], c.lo[1], c.lo[2]],
            scale,
        }
    }
}

/// The best SAH split of `refs` into `B` bins per axis, if any axis has a centroid extent.
#[inline(never)]
fn sah_split<const B: usize>(refs: &[PrimRef], g: &Binning) -> Option<Split> {
    let mut bins = [[Bin {
        b: Aabb::EMPTY,
        n: 0,
    }; B]; 3];
    for r in refs {
        let c = r.centroid();
        for k in 0..3 {
            let bin = &mut bins[k][bin_of(c[k], g.lo[k], g.scale[k], B)];
            bin.b.grow(r.lo, r.hi);
            bin.n += 1;
        }
    }
    let mut best: Option<Split> = None;
    for (axis, bins) in bins.iter().enumerate() {
        if g.scale[axis] == 0.0 {
            continue;
        }
        let mut left_cost = [0.0f32; B];
        let mut left_n = [0u32; B];
        let (mut acc, mut n) = (Aabb::EMPTY, 0);
        for i in 0..B - 1 {
            acc.grow(bins[i].b.lo, bins[i].b.hi);
            n += bins[i].n;
            left_n[i] = n;
            left_cost[i] = if n > 0 {
                acc.half_area() * packets_for(n as usize)
            } else {
                0.0
            };
        }
        let (mut acc, mut n) = (Aabb::EMPTY, 0);
        for i in (1..B).rev() {
            acc.grow(bins[i].b.lo, bins[i].b.hi);
            n += bins[i].n;
            if n == 0 || left_n[i - 1] == 0 {
                continue;
            }
            let cost = left_cost[i - 1] + acc.half_area() * packets_for(n as usize);
            if best.is_none_or(|b| cost < b.cost) {
                best = Some(Split {
                    axis,
                    bin: i - 1,
                    cost,
                });
            }
        }
    }
    best
}

/// The two children of a split: their bounds and centroid bounds.
#[derive(Debug, Clone, Copy)]
struct Halves {
    mid: usize,
    bounds: [Aabb; 2],
    centroids: [Aabb; 2],
}

/// Partitions `refs` by `split` (in place), accumulating the halves' bounds.
#[inline(never)]
fn partition(refs: &mut [PrimRef], g: &Binning, split: Split, bins: usize) -> Halves {
    let k = split.axis;
    let (lo, scale) = (g.lo[k], g.scale[k]);
    let mut bounds = [Aabb::EMPTY; 2];
    let mut centroids = [Aabb::EMPTY; 2];
    let (mut i, mut j) = (0, refs.len());
    while i < j {
        let r = refs[i];
        let c = r.centroid();
        if bin_of(c[k], lo, scale, bins) <= split.bin {
            bounds[0].grow(r.lo, r.hi);
            centroids[0].grow_point(c);
            i += 1;
        } else {
            bounds[1].grow(r.lo, r.hi);
            centroids[1].grow_point(c);
            j -= 1;
            refs.swap(i, j);
        }
    }
    Halves {
        mid: i,
        bounds,
        centroids,
    }
}

/// Splits `refs` at the object median of the centroids' widest axis (any order when all centroids
/// coincide).
#[inline(never)]
fn median_split(refs: &mut [PrimRef], centroids: &Aabb) -> Halves {
    let axis = (0..3)
        .max_by(|&a, &b| centroids.extent(a).total_cmp(&centroids.extent(b)))
        .unwrap_or(0);
    let mid = refs.len() / 2;
    if centroids.extent(axis) > 0.0 {
        refs.select_nth_unstable_by(mid, |a, b| {
            a.centroid()[axis].total_cmp(&b.centroid()[axis])
        });
    }
    let mut bounds = [Aabb::EMPTY; 2];
    let mut cbounds = [Aabb::EMPTY; 2];
    for (i, r) in refs.iter().enumerate() {
        let side = usize::from(i >= mid);
        bounds[side].grow(r.lo, r.hi);
        cbounds[side].grow_point(r.centroid());
    }
    Halves {
        mid,
        bounds,
        centroids: cbounds,
    }
}

impl Bvh {
    /// Builds the BVH of `triangles` (see the [module doc](super)). Degenerate triangles are
    /// accepted and never hit; a non-finite coordinate is an error naming the triangle.
    pub fn build(triangles: &[[Vec3; 3]]) -> Result<Bvh, RaycastError> {
        let max = u32::MAX as usize;
        if triangles.len() > max {
            return Err(RaycastError::TooManyTriangles {
                count: triangles.len(),
                max,
            });
        }
        let mut refs = Vec::with_capacity(triangles.len());
        let mut degenerates = 0;
        for (i, t) in triangles.iter().enumerate() {
            if !t.iter().all(|p| p.is_finite()) {
                return Err(RaycastError::NonFiniteVertex { triangle: i });
            }
            if is_degenerate(t) {
                degenerates += 1;
                continue;
            }
            let lo = t[0].min(t[1]).min(t[2]);
            let hi = t[0].max(t[1]).max(t[2]);
            refs.push(PrimRef {
                lo: [lo.x, lo.y, lo.z, f32::from_bits(i as u32)],
                hi: [hi.x, hi.y, hi.z, 0.0],
            });
        }
        let mut bvh = Bvh {
            nodes: Vec::new(),
            packets: Vec::new(),
            ids: Vec::new(),
            triangles: triangles.len(),
            degenerate: degenerates,
            depth: 0,
        };
        bvh.build_refs(&mut refs, triangles);
        Ok(bvh)
    }

    /// Builds the BVH of an indexed triangle list: triangle `i` is `positions[indices[3i..3i+3]]`.
    /// Errors name the position in `indices` of an out-of-range index, or the triangle number of a
    /// non-finite vertex.
    pub fn from_indexed(positions: &[[f32; 3]], indices: &[u32]) -> Result<Bvh, RaycastError> {
        if !indices.len().is_multiple_of(3) {
            return Err(RaycastError::IndexCountNotMultipleOf3 { len: indices.len() });
        }
        let mut tris = Vec::with_capacity(indices.len() / 3);
        for (t, idx) in indices.chunks_exact(3).enumerate() {
            let mut tri = [Vec3::ZERO; 3];
            for (j, &index) in idx.iter().enumerate() {
                let p = positions
                    .get(index as usize)
                    .ok_or(RaycastError::IndexOutOfRange {
                        position: 3 * t + j,
                        index,
                        vertex_count: positions.len(),
                    })?;
                tri[j] = Vec3::from_array(*p);
            }
            tris.push(tri);
        }
        Bvh::build(&tris)
    }

    fn build_refs(&mut self, refs: &mut [PrimRef], triangles: &[[Vec3; 3]]) {
        if refs.is_empty() {
            return;
        }
        let mut bounds = Aabb::EMPTY;
        let mut centroids = Aabb::EMPTY;
        for r in refs.iter() {
            bounds.grow(r.lo, r.hi);
            centroids.grow_point(r.centroid());
        }
        let margin = (0..3).map(|k| bounds.extent(k)).fold(0.0, f32::max) * BOX_MARGIN;
        let median_depth = (STACK_SIZE - 2).saturating_sub(ceil_log2(refs.len()));
        let leaves_estimate = refs.len().div_ceil(2);
        self.nodes.reserve(2 * leaves_estimate + 2);
        self.packets.reserve(leaves_estimate);
        self.ids.reserve(leaves_estimate);
        self.nodes.push(Node::EMPTY);
        self.nodes.push(Node::EMPTY);
        let mut stack = vec![Task {
            node: 0,
            start: 0,
            end: refs.len(),
            bounds,
            centroids,
            depth: 0,
        }];
        while let Some(task) = stack.pop() {
            self.depth = self.depth.max(task.depth);
            let range = &mut refs[task.start..task.end];
            let n = range.len();
            let halves = if task.depth >= median_depth {
                (n > MAX_LEAF).then(|| median_split(range, &task.centroids))
            } else {
                let bins = if n >= SMALL_NODE { BINS } else { BINS_SMALL };
                let g = Binning::new(&task.centroids, bins);
                let split = if n >= SMALL_NODE {
                    sah_split::<BINS>(range, &g)
                } else {
                    sah_split::<BINS_SMALL>(range, &g)
                };
                match split {
                    Some(s) => {
                        let area = task.bounds.half_area();
                        let split_cost = COST_TRAVERSE + COST_PACKET * s.cost / area;
                        let leaf_cost = COST_PACKET * packets_for(n);
                        // A flat or zero-area box (area 0) gives NaN or inf: split when forced.
                        let leaf = n <= MAX_LEAF
                            && !matches!(
                                split_cost.partial_cmp(&leaf_cost),
                                Some(std::cmp::Ordering::Less)
                            );
                        (!leaf).then(|| partition(range, &g, s, bins))
                    }
                    None => (n > MAX_LEAF).then(|| median_split(range, &task.centroids)),
                }
            };
            let Some(h) = halves else {
                self.leaf(task, refs, triangles, margin);
                continue;
            };
            let child = self.nodes.len();
            let b = &task.bounds;
            self.nodes[task.node] = Node::new(b.lo, b.hi, margin, child as u32, 0);
            self.nodes.push(Node::EMPTY);
            self.nodes.push(Node::EMPTY);
            let mid = task.start + h.mid;
            // Right first, so that the left child is built (and laid out) next.
            for (side, start, end) in [(1, mid, task.end), (0, task.start, mid)] {
                stack.push(Task {
                    node: child + side,
                    start,
                    end,
                    bounds: h.bounds[side],
                    centroids: h.centroids[side],
                    depth: task.depth + 1,
                });
            }
        }
    }

    #[inline(never)]
    fn leaf(&mut self, task: Task, refs: &[PrimRef], triangles: &[[Vec3; 3]], margin: f32) {
        let first = self.packets.len();
        let range = &refs[task.start..task.end];
        for chunk in range.chunks(4) {
            let mut packet = Packet::EMPTY;
            let mut ids = [u32::MAX; 4];
            for (lane, r) in chunk.iter().enumerate() {
                let i = r.index();
                if let Some(t) = triangles.get(i) {
                    packet.set(lane, t);
                    ids[lane] = i as u32;
                }
            }
            self.packets.push(packet);
            self.ids.push(ids);
        }
        let b = &task.bounds;
        self.nodes[task.node] = Node::new(b.lo, b.hi, margin, first as u32, range.len() as u32);
    }

    /// Triangles given to the build (degenerate ones included).
    pub fn triangle_count(&self) -> usize {
        self.triangles
    }

    /// Degenerate (zero-area) triangles, left out of the tree.
    pub fn degenerate_count(&self) -> usize {
        self.degenerate
    }

    /// Nodes, the padding slot included.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Leaf packets of four triangle slots.
    pub fn packet_count(&self) -> usize {
        self.packets.len()
    }

    /// The depth of the deepest leaf (the root's depth is 0); always below [`STACK_SIZE`].
    pub fn depth(&self) -> usize {
        self.depth
    }

    /// The scene's bounds (grown by the robustness margin), `None` when nothing can be hit.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        let f = &self.nodes.first()?.f;
        Some((Vec3::new(f[0], f[1], f[2]), Vec3::new(f[4], f[5], f[6])))
    }

    /// Bytes of the tree, packets and ids.
    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * size_of::<Node>()
            + self.packets.len() * size_of::<Packet>()
            + self.ids.len() * size_of::<[u32; 4]>()
    }
}
