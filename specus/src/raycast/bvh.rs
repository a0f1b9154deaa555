//! The BVH and its build: binned SAH on centroid bounds, one thread, O(n log n), straight into a
//! four-wide tree.
//!
//! The build splits top-down with binary binned-SAH splits and gathers them four at a time: a node's
//! children are the two halves of its range, then the child of largest surface area is split again
//! until there are four (or no child wants a split). Work happens on 32-byte primitive references
//! (bounds, the triangle index in the fourth lane of the minimum), two sequential passes per level:
//! binning along the widest centroid axis (each bin keeps the bounds and the centroid bounds of its
//! references; interleaved sets of bins for large ranges, so that consecutive references do not wait
//! on the same bin), and a branch-free partition in place (blocks of offsets of the references on
//! the wrong side, as in Edelkamp and Weiß's BlockQuicksort). The split axis is a const generic
//! parameter, so every coordinate the passes read sits at a fixed offset. The bins give the
//! children's bounds, their centroid bounds and the partition's threshold, so there is no other
//! pass. Ranges of at most [`SWEEP_RANGE`] references (most of the calls, few of the references)
//! are instead sorted along the axis by a sorting network and every boundary costed exactly:
//! cheaper than setting up bins for them, and the exact SAH split (8 gives a lower
//! [`Bvh::sah_cost`] than 16 or 32 on the benchmark scene, and fewer instructions and mispredicted
//! branches). The leaves' packets are gathered in one pass at the end, in leaf order, into the
//! final arrays. The split cost
//! counts packets of four triangles (`ceil(n / 4)`), the unit a leaf is tested in, so ranges of at
//! most [`MAX_LEAF`] triangles are always leaves. From a level of `41 - ceil(log2(n) / 2)` on,
//! splits are at the object median (which divides a range by four per level), which bounds the depth
//! below 41 levels, three stack entries each, whatever the input.

use glam::{Vec3, Vec4};

use super::RaycastError;
use super::sort_network::sort16;
use super::triangle::Packet;

/// The most triangles in a leaf (one packet).
pub const MAX_LEAF: usize = 4;
/// The traversal stack's size; the build keeps the tree shallow enough for it.
pub const STACK_SIZE: usize = 128;
/// The deepest level a node may have (the root is level 0).
const MAX_DEPTH: usize = 41;

/// Bins per axis for large and small ranges.
const BINS: usize = 16;
const BINS_SMALL: usize = 8;
const SMALL_RANGE: usize = 64;
/// Ranges of at most this many references are split by an exact sweep instead of bins.
const SWEEP_RANGE: usize = 8;
const _: () = assert!(SWEEP_RANGE <= 16, "the sweep's sort network takes 16 keys");
/// Every box is grown by this fraction of the scene's largest extent (and one ulp).
const BOX_MARGIN: f32 = 1.0 / (1 << 20) as f32;

/// The bit of a child reference that marks a leaf (a packet index); without it, a node index.
pub(crate) const LEAF: u32 = 1 << 31;

/// A node of four children in structure-of-arrays form: rows 0..3 the minima x, y, z; rows 3..6
/// the maxima; row 6 the child references (bits); row 7 the triangle count of leaf children (bits).
/// An unused lane has the empty box (`+inf` minima, `-inf` maxima), which no ray enters.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C, align(64))]
pub(crate) struct Node {
    pub(crate) r: [[f32; 4]; 8],
}

impl Node {
    /// Four unused lanes: empty boxes, and (should one be entered all the same) a leaf reference
    /// to no packet.
    const EMPTY: Node = {
        let (i, n) = (f32::INFINITY, f32::NEG_INFINITY);
        let (none, z) = (f32::from_bits(u32::MAX), f32::from_bits(0));
        Node {
            r: [
                [i; 4], [i; 4], [i; 4], [n; 4], [n; 4], [n; 4], [none; 4], [z; 4],
            ],
        }
    };

    fn set(&mut self, lane: usize, b: &Aabb, margin: f32, child: u32, count: u32) {
        for k in 0..3 {
            self.r[k][lane] = (b.lo[k] - margin).next_down();
            self.r[k + 3][lane] = (b.hi[k] + margin).next_up();
        }
        self.r[6][lane] = f32::from_bits(child);
        self.r[7][lane] = f32::from_bits(count);
    }

    #[inline(always)]
    pub(crate) fn child(&self, lane: usize) -> u32 {
        self.r[6][lane].to_bits()
    }

    /// Triangles of a leaf child (0 for a node child or an unused lane).
    #[cfg(test)]
    pub(crate) fn leaf_count(&self, lane: usize) -> usize {
        self.r[7][lane].to_bits() as usize
    }
}

/// A bounding-volume hierarchy over triangles (see the [module doc](super)). The default is the
/// empty one.
#[derive(Debug, Clone, Default)]
pub struct Bvh {
    pub(crate) nodes: Vec<Node>,
    pub(crate) packets: Vec<Packet>,
    /// Original triangle index per packet lane (`u32::MAX` for an unused lane).
    pub(crate) ids: Vec<[u32; 4]>,
    /// The root reference (a node, or a leaf for at most [`MAX_LEAF`] triangles); `None` when
    /// there is nothing to hit.
    pub(crate) root: Option<u32>,
    bounds: Option<(Vec3, Vec3)>,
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
    const ZERO: PrimRef = PrimRef {
        lo: [0.0; 4],
        hi: [0.0; 4],
    };

    fn index(&self) -> usize {
        self.lo[3].to_bits() as usize
    }

    /// Twice the box centre (the centroid space of the build).
    #[inline(always)]
    fn centroid(&self) -> [f32; 4] {
        (Vec4::from_array(self.lo) + Vec4::from_array(self.hi)).to_array()
    }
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
        // `minps`/`maxps`: coordinates are finite, so NaN never enters.
        self.lo = Vec4::from_array(self.lo)
            .min(Vec4::from_array(lo))
            .to_array();
        self.hi = Vec4::from_array(self.hi)
            .max(Vec4::from_array(hi))
            .to_array();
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

/// A range of references, with its bounds and centroid bounds.
#[derive(Debug, Clone, Copy)]
struct Span {
    start: usize,
    end: usize,
    bounds: Aabb,
    centroids: Aabb,
}

impl Span {
    fn len(&self) -> usize {
        self.end - self.start
    }
}

/// A node still to be built: its slot, the two halves of its range, its level.
#[derive(Debug, Clone, Copy)]
struct Task {
    slot: usize,
    halves: [Span; 2],
    depth: usize,
}

/// Bin geometry of one range: per axis the centroid minimum and `(bins - 1) / extent` (0 for a
/// flat axis).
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
                (bins - 1) as f32 * (1.0 - 1.0 / 4096.0) / e
            } else {
                0.0
            }
        });
        Binning {
            lo: [c.lo[0], c.lo[1], c.lo[2]],
            scale,
        }
    }

    /// The bin of centroid coordinate `c` on axis `k`, of `bins` (a power of two): the nearest
    /// integer to `(c - lo) · scale`, in `0..bins`, read from the mantissa after adding 2^23. The
    /// mapping does not decrease with `c`, and is in range whatever the input (the mask).
    #[inline(always)]
    fn bin(&self, c: f32, k: usize, bins: usize) -> usize {
        let x = (c - self.lo[k]) * self.scale[k];
        ((x + 8_388_608.0).to_bits() as usize) & (bins - 1)
    }
}

/// A chosen split: references whose centroid on `axis` is `<= threshold` go left. (The bin of a
/// centroid does not decrease with it, so the largest centroid of the left bins is below every
/// centroid of the right ones: the threshold reproduces the binning exactly.)
#[derive(Debug, Clone, Copy)]
struct Split {
    threshold: f32,
    /// References that go left.
    left: usize,
    bounds: [Aabb; 2],
    centroids: [Aabb; 2],
}

/// A bin: the bounds and the centroid bounds of its references.
#[derive(Debug, Clone, Copy)]
struct Bin {
    b: Aabb,
    c: Aabb,
}

impl Bin {
    const EMPTY: Bin = Bin {
        b: Aabb::EMPTY,
        c: Aabb::EMPTY,
    };

    #[inline(always)]
    fn grow(&mut self, r: &PrimRef, c: [f32; 4]) {
        self.b.grow(r.lo, r.hi);
        self.c.grow(c, c);
    }

    fn merge(&mut self, o: &Bin) {
        self.b.grow(o.b.lo, o.b.hi);
        self.c.grow(o.c.lo, o.c.hi);
    }
}

/// The bits of `f` as an integer that orders like the floats (`-0.0` just below `+0.0`).
#[inline(always)]
fn ordered_bits(f: f32) -> u32 {
    let b = f.to_bits();
    if b >> 31 == 1 { !b } else { b | 1 << 31 }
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
    // First in `f32`: a component of the cross product far above its rounding error (and above
    // the subnormals) proves the area non-zero, and the `f64` one non-zero too.
    let (e1, e2) = (t[1] - t[0], t[2] - t[0]);
    let p = [e1.y * e2.z, e1.z * e2.x, e1.x * e2.y];
    let q = [e1.z * e2.y, e1.x * e2.z, e1.y * e2.x];
    let clear = (0..3).any(|k| {
        let n = (p[k] - q[k]).abs();
        n > 8.0 * f32::EPSILON * (p[k].abs() + q[k].abs()) && n > 1e-30
    });
    if clear {
        return false;
    }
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

/// The best SAH split of `refs` into `B` bins along axis `K` (`SETS` interleaved sets of bins),
/// if the axis has a centroid extent. The axis is a constant so that every coordinate is read from
/// a fixed offset (a variable lane of a vector register costs a round trip through memory).
fn sah<const B: usize, const SETS: usize, const K: usize>(
    refs: &[PrimRef],
    g: &Binning,
) -> Option<Split> {
    if g.scale[K] == 0.0 {
        return None;
    }
    let mut bins = [[Bin::EMPTY; B]; SETS];
    let mut counts = [[0u32; B]; SETS];
    let mut chunks = refs.chunks_exact(SETS);
    for chunk in &mut chunks {
        for (set, r) in chunk.iter().enumerate() {
            let i = g.bin(r.lo[K] + r.hi[K], K, B);
            bins[set][i].grow(r, r.centroid());
            counts[set][i] += 1;
        }
    }
    for r in chunks.remainder() {
        let i = g.bin(r.lo[K] + r.hi[K], K, B);
        bins[0][i].grow(r, r.centroid());
        counts[0][i] += 1;
    }
    for set in 1..SETS {
        for i in 0..B {
            let b = bins[set][i];
            bins[0][i].merge(&b);
            counts[0][i] += counts[set][i];
        }
    }
    let (bins, counts) = (&bins[0], &counts[0]);
    let mut best: Option<(usize, f32)> = None;
    let mut left_cost = [0.0f32; B];
    let mut left_n = [0u32; B];
    let (mut acc, mut n) = (Aabb::EMPTY, 0);
    for i in 0..B - 1 {
        acc.grow(bins[i].b.lo, bins[i].b.hi);
        n += counts[i];
        left_n[i] = n;
        left_cost[i] = acc.half_area() * packets_for(n as usize);
    }
    let (mut acc, mut n) = (Aabb::EMPTY, 0);
    for i in (1..B).rev() {
        acc.grow(bins[i].b.lo, bins[i].b.hi);
        n += counts[i];
        if n == 0 || left_n[i - 1] == 0 {
            continue;
        }
        let cost = left_cost[i - 1] + acc.half_area() * packets_for(n as usize);
        if best.is_none_or(|b| cost < b.1) {
            best = Some((i - 1, cost));
        }
    }
    let (bin, _) = best?;
    let mut halves = [Bin::EMPTY; 2];
    for (i, b) in bins.iter().enumerate() {
        halves[usize::from(i > bin)].merge(b);
    }
    Some(Split {
        threshold: halves[0].c.hi[K],
        left: counts[..=bin].iter().sum::<u32>() as usize,
        bounds: [halves[0].b, halves[1].b],
        centroids: [halves[0].c, halves[1].c],
    })
}

/// The state of a build.
struct Builder<'a> {
    triangles: &'a [[Vec3; 3]],
    /// References, partitioned in place.
    refs: Vec<PrimRef>,
    margin: f32,
    median_depth: usize,
    nodes: Vec<Node>,
    /// Per leaf, its first reference and its triangle count.
    leaves: Vec<(u32, u8)>,
    depth: usize,
}

impl Builder<'_> {
    /// Whether `s` is split, and into which halves (`None`: a leaf).
    fn decide(&mut self, s: &Span, median: bool) -> Option<[Span; 2]> {
        let n = s.len();
        if n <= MAX_LEAF {
            // A split costs a step and at least two packets instead of one.
            return None;
        }
        let c = &s.centroids;
        let widest = (0..3)
            .max_by(|&a, &b| c.extent(a).total_cmp(&c.extent(b)))
            .unwrap_or(0);
        let halves = match widest {
            0 => self.split_along::<0>(s, median),
            1 => self.split_along::<1>(s, median),
            _ => self.split_along::<2>(s, median),
        };
        Some(halves.unwrap_or_else(|| self.median(s)))
    }

    /// The split of `s` along its widest centroid axis `K` (exact for small ranges, binned for
    /// larger ones); `None` where the median must do.
    fn split_along<const K: usize>(&mut self, s: &Span, median: bool) -> Option<[Span; 2]> {
        if median {
            return None;
        }
        let n = s.len();
        if n <= SWEEP_RANGE {
            return self.sweep::<K>(s);
        }
        let refs = &self.refs[s.start..s.end];
        let c = &s.centroids;
        let split = if n >= SMALL_RANGE {
            sah::<BINS, 4, K>(refs, &Binning::new(c, BINS))
        } else {
            sah::<BINS_SMALL, 1, K>(refs, &Binning::new(c, BINS_SMALL))
        }?;
        self.partition::<K>(s, &split)
    }

    /// The exact SAH split of a small range along `axis`: the references sorted by centroid, every
    /// boundary between two of them costed with prefix and suffix bounds. `None` when all centroids
    /// coincide on the axis (no boundary separates them). The sort moves 8-byte keys (the
    /// centroid's ordered bits, then the offset) through a branch-free network, and the references
    /// are permuted once, at the end; only the areas of the suffixes are kept, and
    /// the two halves' bounds are gathered during the permutation.
    fn sweep<const K: usize>(&mut self, s: &Span) -> Option<[Span; 2]> {
        let refs = &mut self.refs[s.start..s.end];
        let n = refs.len();
        if s.centroids.extent(K) <= 0.0 || n > SWEEP_RANGE {
            return None;
        }
        // Sort keys: the centroid's order-preserving integer image above the offset, so that one
        // integer comparison orders by centroid and keeps equal centroids in range order.
        let mut order = [0u64; 16];
        for (i, r) in refs.iter().enumerate() {
            order[i] = u64::from(ordered_bits(r.lo[K] + r.hi[K])) << 32 | i as u64;
        }
        sort16(&mut order, n);
        let at = |i: usize| (order[i] & 0xff) as usize;
        let key = |i: usize| order[i] >> 32;
        // `right_area[i]`: half the surface area of the bounds of the sorted `i..`.
        let mut right_area = [0.0f32; SWEEP_RANGE];
        let mut acc = Aabb::EMPTY;
        for i in (1..n).rev() {
            let r = &refs[at(i)];
            acc.grow(r.lo, r.hi);
            right_area[i] = acc.half_area();
        }
        let mut left = Aabb::EMPTY;
        let mut best: Option<(usize, f32)> = None;
        for i in 1..n {
            let r = &refs[at(i - 1)];
            left.grow(r.lo, r.hi);
            // Equal centroids stay on one side, as the binned split keeps them.
            if key(i - 1) == key(i) {
                continue;
            }
            let cost = left.half_area() * packets_for(i) + right_area[i] * packets_for(n - i);
            if best.is_none_or(|b| cost < b.1) {
                best = Some((i, cost));
            }
        }
        let (split, _) = best?;
        let mut sorted = [PrimRef::ZERO; SWEEP_RANGE];
        let mut halves = [Bin::EMPTY; 2];
        for i in 0..n {
            let r = refs[at(i)];
            halves[usize::from(i >= split)].grow(&r, r.centroid());
            sorted[i] = r;
        }
        refs.copy_from_slice(&sorted[..n]);
        let mid = s.start + split;
        let half = |start, end, h: &Bin| Span {
            start,
            end,
            bounds: h.b,
            centroids: h.c,
        };
        Some([half(s.start, mid, &halves[0]), half(mid, s.end, &halves[1])])
    }

    /// Partitions `s` by `sp` in place, branch-free: a block of references on each side of the
    /// boundary `sp.left` is scanned into a list of offsets of those on the wrong side, and the two
    /// lists are swapped pairwise. `None` if the counts do not match (which the threshold rules out;
    /// the references are then still a permutation of the range).
    fn partition<const K: usize>(&mut self, s: &Span, sp: &Split) -> Option<[Span; 2]> {
        const BLOCK: usize = 128;
        let refs = &mut self.refs[s.start..s.end];
        let (n, split) = (refs.len(), sp.left);
        if split == 0 || split >= n {
            return None;
        }
        let left = |p: &PrimRef| p.lo[K] + p.hi[K] <= sp.threshold;
        // Wrong-side offsets of the current block on the left (right) of the boundary.
        let (mut lo, mut lo_base, mut lo_n, mut lo_next) = ([0u8; BLOCK], 0, 0, 0);
        let (mut hi, mut hi_base, mut hi_n, mut hi_next) = ([0u8; BLOCK], 0, 0, 0);
        let (mut i, mut j) = (0, split);
        let (mut wrong_lo, mut wrong_hi) = (0, 0);
        loop {
            if lo_next == lo_n {
                if i == split {
                    break;
                }
                let len = BLOCK.min(split - i);
                (lo_base, lo_n, lo_next) = (i, 0, 0);
                for (t, p) in refs[i..i + len].iter().enumerate() {
                    lo[lo_n] = t as u8;
                    lo_n += usize::from(!left(p));
                }
                i += len;
                wrong_lo += lo_n;
                continue;
            }
            if hi_next == hi_n {
                if j == n {
                    break;
                }
                let len = BLOCK.min(n - j);
                (hi_base, hi_n, hi_next) = (j, 0, 0);
                for (t, p) in refs[j..j + len].iter().enumerate() {
                    hi[hi_n] = t as u8;
                    hi_n += usize::from(left(p));
                }
                j += len;
                wrong_hi += hi_n;
                continue;
            }
            let m = (lo_n - lo_next).min(hi_n - hi_next);
            for q in 0..m {
                let a = lo_base + usize::from(lo[lo_next + q]);
                let b = hi_base + usize::from(hi[hi_next + q]);
                refs.swap(a, b);
            }
            lo_next += m;
            hi_next += m;
        }
        // Every wrong-side reference was found and swapped: the rest of both sides is in place.
        if wrong_lo != wrong_hi || lo_next != lo_n || hi_next != hi_n || i != split {
            return None;
        }
        debug_assert!(refs.iter().enumerate().all(|(i, p)| left(p) == (i < split)));
        let mid = s.start + split;
        let half = |start, end, side: usize| Span {
            start,
            end,
            bounds: sp.bounds[side],
            centroids: sp.centroids[side],
        };
        Some([half(s.start, mid, 0), half(mid, s.end, 1)])
    }

    /// Splits `s` at the object median of the centroids' widest axis (in place; any order when all
    /// centroids coincide).
    fn median(&mut self, s: &Span) -> [Span; 2] {
        let c = &s.centroids;
        let axis = (0..3)
            .max_by(|&a, &b| c.extent(a).total_cmp(&c.extent(b)))
            .unwrap_or(0);
        let refs = &mut self.refs[s.start..s.end];
        let mid = refs.len() / 2;
        if c.extent(axis) > 0.0 {
            refs.select_nth_unstable_by(mid, |a, b| {
                a.centroid()[axis].total_cmp(&b.centroid()[axis])
            });
        }
        let mut halves = [Bin::EMPTY; 2];
        for (i, r) in refs.iter().enumerate() {
            halves[usize::from(i >= mid)].grow(r, r.centroid());
        }
        let half = |start, end, h: &Bin| Span {
            start,
            end,
            bounds: h.b,
            centroids: h.c,
        };
        [
            half(s.start, s.start + mid, &halves[0]),
            half(s.start + mid, s.end, &halves[1]),
        ]
    }

    /// Records a leaf; returns its reference. Its packet is made by [`Builder::packets`] once the
    /// tree stands (the range of references no longer moves by then).
    fn leaf(&mut self, s: &Span) -> u32 {
        let index = self.leaves.len() as u32;
        self.leaves
            .push((s.start as u32, s.len().min(MAX_LEAF) as u8));
        LEAF | index
    }

    /// The packets and triangle ids of the leaves, in one pass in leaf order: the triangles are
    /// gathered by index (random reads), and with nothing else in between the reads of
    /// consecutive leaves overlap.
    fn packets(&self) -> (Vec<Packet>, Vec<[u32; 4]>) {
        // Filled in place (a packet built on the stack and pushed is copied by `memcpy`).
        let mut packets = vec![Packet::EMPTY; self.leaves.len()];
        let mut ids = vec![[u32::MAX; 4]; self.leaves.len()];
        for ((&(start, len), packet), lane_ids) in
            self.leaves.iter().zip(&mut packets).zip(&mut ids)
        {
            let start = start as usize;
            for (lane, r) in self.refs[start..start + usize::from(len)]
                .iter()
                .enumerate()
            {
                let i = r.index();
                if let Some(t) = self.triangles.get(i) {
                    packet.set(lane, t);
                    lane_ids[lane] = i as u32;
                }
            }
        }
        (packets, ids)
    }

    /// Builds the node in `task.slot` and queues its node children.
    fn node(&mut self, task: Task, stack: &mut Vec<Task>) {
        self.depth = self.depth.max(task.depth);
        let median = task.depth >= self.median_depth;
        // Children: a span, and whether it is known to be a leaf.
        let mut kids = [(task.halves[0], false); 4];
        kids[1].0 = task.halves[1];
        let mut len = 2;
        let key = |s: &Span| {
            if median {
                s.len() as f32
            } else {
                s.bounds.half_area()
            }
        };
        while len < 4 {
            // Open the largest child not known to be a leaf (by area, or by count for medians).
            let pick = (0..len)
                .filter(|&i| !kids[i].1)
                .max_by(|&a, &b| key(&kids[a].0).total_cmp(&key(&kids[b].0)));
            let Some(i) = pick else { break };
            match self.decide(&kids[i].0, median) {
                Some([l, r]) => {
                    kids[i] = (l, false);
                    kids[len] = (r, false);
                    len += 1;
                }
                None => kids[i].1 = true,
            }
        }
        let first_child = self.nodes.len();
        let mut node = Node::EMPTY;
        let mut queued = [None; 4];
        let mut count = 0;
        for (lane, &(span, leaf)) in kids[..len].iter().enumerate() {
            let halves = if leaf {
                None
            } else {
                self.decide(&span, median)
            };
            let (child, n) = match halves {
                Some(halves) => {
                    let slot = first_child + count;
                    queued[count] = Some(Task {
                        slot,
                        halves,
                        depth: task.depth + 1,
                    });
                    count += 1;
                    (slot as u32, 0)
                }
                None => (self.leaf(&span), span.len() as u32),
            };
            node.set(lane, &span.bounds, self.margin, child, n);
        }
        self.nodes[task.slot] = node;
        self.nodes.resize(first_child + count, Node::EMPTY);
        // The first child is built next, so that its own children follow it in memory.
        stack.extend(queued[..count].iter().rev().flatten());
    }
}

impl Bvh {
    /// Builds the BVH of `triangles` (see the [module doc](super)). Degenerate triangles are
    /// accepted and never hit; a non-finite coordinate is an error naming the triangle.
    pub fn build(triangles: &[[Vec3; 3]]) -> Result<Bvh, RaycastError> {
        let max = (LEAF - 1) as usize;
        if triangles.len() > max {
            return Err(RaycastError::TooManyTriangles {
                count: triangles.len(),
                max,
            });
        }
        let mut refs = Vec::with_capacity(triangles.len());
        let mut degenerate = 0;
        let mut all = Bin::EMPTY;
        for (i, t) in triangles.iter().enumerate() {
            if !(t[0].is_finite() & t[1].is_finite() & t[2].is_finite()) {
                return Err(RaycastError::NonFiniteVertex { triangle: i });
            }
            if is_degenerate(t) {
                degenerate += 1;
                continue;
            }
            let lo = t[0].min(t[1]).min(t[2]);
            let hi = t[0].max(t[1]).max(t[2]);
            let r = PrimRef {
                lo: [lo.x, lo.y, lo.z, f32::from_bits(i as u32)],
                hi: [hi.x, hi.y, hi.z, 0.0],
            };
            all.grow(&r, r.centroid());
            refs.push(r);
        }
        let n = refs.len();
        let bounds = all.b;
        let margin = (0..3).map(|k| bounds.extent(k)).fold(0.0, f32::max) * BOX_MARGIN;
        let mut b = Builder {
            triangles,
            refs,
            margin,
            median_depth: MAX_DEPTH.saturating_sub(ceil_log2(n).div_ceil(2)),
            nodes: Vec::with_capacity(n / 6 + 1),
            leaves: Vec::with_capacity(n / 2 + 1),
            depth: 0,
        };
        let all = Span {
            start: 0,
            end: n,
            bounds,
            centroids: all.c,
        };
        let root = if n == 0 {
            None
        } else if let Some(halves) = b.decide(&all, b.median_depth == 0) {
            b.nodes.push(Node::EMPTY);
            let mut stack = vec![Task {
                slot: 0,
                halves,
                depth: 0,
            }];
            while let Some(task) = stack.pop() {
                b.node(task, &mut stack);
            }
            Some(0)
        } else {
            Some(b.leaf(&all))
        };
        let grow = |x: f32, s: f32| x + s * margin;
        let (packets, ids) = b.packets();
        Ok(Bvh {
            nodes: b.nodes,
            packets,
            ids,
            root,
            bounds: root.map(|_| {
                let lo = Vec3::from_slice(&bounds.lo[..3]).map(|x| grow(x, -1.0).next_down());
                let hi = Vec3::from_slice(&bounds.hi[..3]).map(|x| grow(x, 1.0).next_up());
                (lo, hi)
            }),
            triangles: triangles.len(),
            degenerate,
            depth: b.depth,
        })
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

    /// Triangles given to the build (degenerate ones included).
    pub fn triangle_count(&self) -> usize {
        self.triangles
    }

    /// Degenerate (zero-area) triangles, left out of the tree.
    pub fn degenerate_count(&self) -> usize {
        self.degenerate
    }

    /// Nodes (of four children each).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Leaves, one packet of up to four triangles each.
    pub fn leaf_count(&self) -> usize {
        self.packets.len()
    }

    /// The level of the deepest node (the root's is 0).
    pub fn depth(&self) -> usize {
        self.depth
    }

    /// The scene's bounds (grown by the robustness margin), `None` when nothing can be hit.
    pub fn bounds(&self) -> Option<(Vec3, Vec3)> {
        self.bounds
    }

    /// The tree's expected cost of a random ray by the surface-area heuristic: the sum over the
    /// boxes of the tree of their area relative to the root's, times one for a node's four-box test
    /// and one for a leaf's packet test (the root's own box test counts one). A lower cost means a
    /// better tree for the same triangles; 0 for an empty tree.
    pub fn sah_cost(&self) -> f64 {
        let Some((lo, hi)) = self.bounds else {
            return 0.0;
        };
        let area = |lo: [f32; 3], hi: [f32; 3]| {
            let e: [f64; 3] = std::array::from_fn(|k| f64::from(hi[k]) - f64::from(lo[k]));
            e[0] * e[1] + e[1] * e[2] + e[2] * e[0]
        };
        let root = area(lo.to_array(), hi.to_array());
        if root <= 0.0 || self.nodes.is_empty() {
            return 1.0;
        }
        let mut sum = root;
        for node in &self.nodes {
            for lane in 0..4 {
                if node.r[0][lane] > node.r[3][lane] {
                    continue;
                }
                let lo = [node.r[0][lane], node.r[1][lane], node.r[2][lane]];
                let hi = [node.r[3][lane], node.r[4][lane], node.r[5][lane]];
                sum += area(lo, hi);
            }
        }
        sum / root
    }

    /// Bytes of the nodes, packets and ids.
    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * size_of::<Node>()
            + self.packets.len() * size_of::<Packet>()
            + self.ids.len() * size_of::<[u32; 4]>()
    }
}
