//! The queries: closest hit and any hit, with a fixed stack of [`STACK_SIZE`] entries (the build
//! bounds the depth for it) and no allocation; and a batch of any-hit queries traced together.
//!
//! A node's four boxes are tested at once (four lanes). The entered children are found through a
//! table indexed by the four-bit mask (so that the compiler keeps the box test in vector registers
//! instead of splitting it into lanes): the closest-hit query sorts them and visits the nearest
//! first; the any-hit query takes them in lane order, branch-free. Each query is monomorphised on
//! the ray's dominant axis `kz` (three copies), so that the triangle test's permutation is known at
//! compile time.

use super::bvh::{Bvh, LEAF, Node, STACK_SIZE};
use super::triangle::{F4, Ray, packet_any, packet_closest};
use super::{Hit, Vec3};

/// `2γ₃` (Pharr, Jakob, Humphreys, PBRT 3 §3.9): the relative error bound of `(b - o) · inv` in the
/// slab test, twice, by which the exit distance is enlarged.
const SLAB_SLACK: f32 = 2.0 * (3.0 * f32::EPSILON * 0.5) / (1.0 - 3.0 * f32::EPSILON * 0.5);

/// The conservative exit bound `t + 2γ₃|t|`.
#[inline(always)]
fn slack(t: f32) -> f32 {
    t + t.abs() * SLAB_SLACK
}

/// The mask of the four children entered within `[t_min, t_max]`, and their entry distances.
///
/// Per axis, the near and far planes are chosen by the sign of the direction. A `±0` component has
/// an infinite inverse: a plane on the wrong side gives `±inf` (a miss or no bound), and an origin on
/// the plane gives `0 · inf = NaN`, which the comparisons ignore (the ray lies in the plane: no
/// bound), which is the closed box's answer. An unused lane has the empty box and is never entered.
#[inline(always)]
fn enter(node: &Node, r: &Ray, t_min: f32, t_max: f32) -> (u32, F4) {
    let mut tn = F4::splat(t_min);
    let mut tf = F4::splat(t_max);
    for k in 0..3 {
        let o = F4::splat(r.o[k]);
        let inv = F4::splat(r.inv[k]);
        let a = (F4(node.r[usize::from(r.near[k] & 7)]) - o) * inv;
        let b = (F4(node.r[usize::from(r.far[k] & 7)]) - o) * inv;
        tn = tn.max_ignoring_nan(a);
        tf = tf.min_ignoring_nan(b);
    }
    let exit = tf + tf.abs() * F4::splat(SLAB_SLACK);
    (tn.le_mask(exit), tn)
}

/// [`enter`] for a ray whose origin is that of `rel`: the node's six bound rows less that origin,
/// computed once for all the rays of a packet that share it (the hemisphere of a surface point).
/// The same operations in the same order as [`enter`], so the same answer to the bit.
#[inline(always)]
fn enter_relative(rel: &[F4; 6], r: &Ray, t_min: f32, t_max: f32) -> (u32, F4) {
    let mut tn = F4::splat(t_min);
    let mut tf = F4::splat(t_max);
    for k in 0..3 {
        let inv = F4::splat(r.inv[k]);
        let a = rel[usize::from(r.near[k] % 6)] * inv;
        let b = rel[usize::from(r.far[k] % 6)] * inv;
        tn = tn.max_ignoring_nan(a);
        tf = tf.min_ignoring_nan(b);
    }
    let exit = tf + tf.abs() * F4::splat(SLAB_SLACK);
    (tn.le_mask(exit), tn)
}

/// For each four-bit mask: the number of set lanes, and the set lanes in order (padded with 0).
const COMPRESS: [(u8, [u8; 4]); 16] = {
    let mut t = [(0u8, [0u8; 4]); 16];
    let mut m = 0;
    while m < 16 {
        let mut n = 0;
        let mut l = 0;
        while l < 4 {
            if m & (1 << l) != 0 {
                t[m].1[n] = l as u8;
                n += 1;
            }
            l += 1;
        }
        t[m].0 = n as u8;
        m += 1;
    }
    t
};

/// The entered children of a node, farthest first: `(count, [(t, child)])`.
#[inline(always)]
fn sorted(node: &Node, mask: u32, tn: &F4) -> (usize, [(f32, u32); 4]) {
    let (n, lanes) = COMPRESS[(mask & 15) as usize];
    let n = usize::from(n);
    let mut c: [(f32, u32); 4] = std::array::from_fn(|i| {
        let l = usize::from(lanes[i] & 3);
        (tn.0[l], node.child(l))
    });
    for i in 1..n {
        let mut j = i;
        while j > 0 && c[j - 1].0 < c[j].0 {
            c.swap(j - 1, j);
            j -= 1;
        }
    }
    (n, c)
}

/// Rays traced together by [`Bvh::any_hit_batch`].
pub const BATCH_LANES: usize = 8;

/// Rays traced together by [`Bvh::any_hit_packets`]: one traversal per packet of this many.
pub const PACKET_RAYS: usize = 8;

/// Leaves kept by the shadow cache of [`Bvh::any_hit_packets`].
const RECENT_LEAVES: usize = 2;
/// An empty entry of the shadow cache.
const NO_LEAF: u32 = u32::MAX;

/// For each four-bit mask of entered children, one byte per child lane set to 1 where the lane
/// is entered: shifted by a ray's index in its packet, it adds the ray to the rays of each child.
const SPREAD: [u32; 16] = {
    let mut t = [0u32; 16];
    let mut m = 0;
    while m < 16 {
        let mut l = 0;
        while l < 4 {
            if m & (1 << l) != 0 {
                t[m] |= 1 << (8 * l);
            }
            l += 1;
        }
        m += 1;
    }
    t
};

/// The state of one any-hit traversal: the ray (`usize::MAX`: none), its range, the next child
/// and the stack.
#[derive(Debug, Clone, Copy)]
struct Walk {
    ray: usize,
    t_max: f32,
    cur: u32,
    sp: usize,
    stack: [u32; STACK_SIZE],
}

impl Walk {
    const IDLE: Walk = Walk {
        ray: usize::MAX,
        t_max: 0.0,
        cur: 0,
        sp: 0,
        stack: [0; STACK_SIZE],
    };
}

/// Whether `[t_min, t_max]` can contain a hit (finite, not NaN, not empty).
fn usable(ray: &Ray, t_min: f32, t_max: f32) -> bool {
    ray.is_valid() && t_min <= t_max && t_min < f32::INFINITY && t_max > f32::NEG_INFINITY
}

impl Bvh {
    /// The nearest hit with `t_min <= t <= t_max`, `None` if there is none.
    pub fn closest_hit(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        if !usable(ray, t_min, t_max) {
            return None;
        }
        match ray.kz {
            0 => self.closest::<0>(ray, t_min, t_max),
            1 => self.closest::<1>(ray, t_min, t_max),
            _ => self.closest::<2>(ray, t_min, t_max),
        }
    }

    /// Whether anything is hit with `t_min <= t <= t_max` (stops at the first hit found).
    pub fn any_hit(&self, ray: &Ray, t_min: f32, t_max: f32) -> bool {
        if !usable(ray, t_min, t_max) {
            return false;
        }
        let mut w = Walk::IDLE;
        match self.root {
            Some(root) => w.cur = root,
            None => return false,
        }
        w.t_max = t_max;
        match ray.kz {
            0 => self.walk::<0>(&mut w, ray, t_min),
            1 => self.walk::<1>(&mut w, ray, t_min),
            _ => self.walk::<2>(&mut w, ray, t_min),
        }
    }

    /// [`any_hit`](Self::any_hit) for each ray `i` with `t_min = 0` and `t_max[i]`, into `out[i]`;
    /// as many rays as the shortest of the three slices has entries.
    ///
    /// The rays are traced [`BATCH_LANES`] at a time, one traversal step of each in turn, so that
    /// the processor overlaps their memory accesses and dependency chains (one thread). Rays in a
    /// coherent order (neighbouring pixels, nearby origins) share cached nodes and go faster.
    pub fn any_hit_batch(&self, rays: &[Ray], t_max: &[f32], out: &mut [bool]) {
        let n = rays.len().min(t_max.len()).min(out.len());
        let Some(root) = self.root else {
            out[..n].fill(false);
            return;
        };
        let mut walks = [Walk::IDLE; BATCH_LANES];
        let mut next = 0;
        loop {
            let mut busy = false;
            for w in &mut walks {
                if w.ray == usize::MAX {
                    // Start the next ray that needs a traversal.
                    while next < n && w.ray == usize::MAX {
                        if usable(&rays[next], 0.0, t_max[next]) {
                            (w.ray, w.t_max, w.cur, w.sp) = (next, t_max[next], root, 0);
                        } else {
                            out[next] = false;
                        }
                        next += 1;
                    }
                    if w.ray == usize::MAX {
                        continue;
                    }
                }
                busy = true;
                let r = &rays[w.ray];
                let done = match r.kz {
                    0 => self.step::<0>(w, r, 0.0),
                    1 => self.step::<1>(w, r, 0.0),
                    _ => self.step::<2>(w, r, 0.0),
                };
                if let Some(hit) = done {
                    out[w.ray] = hit;
                    w.ray = usize::MAX;
                }
            }
            if !busy {
                return;
            }
        }
    }

    /// [`any_hit`](Self::any_hit) for each ray `i` with `t_min = 0` and `t_max[i]`, into `out[i]`;
    /// as many rays as the shortest of the three slices has entries. The same answers as
    /// [`any_hit_batch`](Self::any_hit_batch), for rays given in a coherent order.
    ///
    /// Consecutive rays are traced as packets of [`PACKET_RAYS`] (Wald et al., "Interactive
    /// Rendering with Coherent Ray Tracing", 2001, with a mask of active rays per stacked node): a
    /// node is fetched once and tested against each of the packet's rays that entered it, a child is
    /// entered by the rays that hit its box, and a ray that hits something leaves the packet. Rays
    /// that travel together (shadow rays of neighbouring pixels towards one light, the hemisphere
    /// rays of one surface point in neighbouring directions) share most nodes, so memory traffic
    /// per ray falls by up to the packet size; incoherent rays gain nothing and lose a little.
    pub fn any_hit_packets(&self, rays: &[Ray], t_max: &[f32], out: &mut [bool]) {
        let n = rays.len().min(t_max.len()).min(out.len());
        let (rays, t_max, out) = (&rays[..n], &t_max[..n], &mut out[..n]);
        let mut recent = [NO_LEAF; RECENT_LEAVES];
        for ((r, t), o) in rays
            .chunks(PACKET_RAYS)
            .zip(t_max.chunks(PACKET_RAYS))
            .zip(out.chunks_mut(PACKET_RAYS))
        {
            let hits = self.packet_any_hit(r, t, &mut recent);
            for (i, o) in o.iter_mut().enumerate() {
                *o = hits & (1 << i) != 0;
            }
        }
    }

    /// The mask of the rays in `mask` that hit a triangle of leaf packet `p`.
    #[inline(always)]
    fn leaf_hits(&self, p: u32, rays: &[Ray], t_max: &[f32], mask: u32) -> u32 {
        let Some(packet) = self.packets.get(p as usize) else {
            return 0;
        };
        let mut hit = 0;
        let mut m = mask;
        while m != 0 {
            let i = m.trailing_zeros() as usize;
            m &= m - 1;
            let (r, t) = (&rays[i], t_max[i]);
            let h = match r.kz {
                0 => packet_any::<0>(packet, r, 0.0, t),
                1 => packet_any::<1>(packet, r, 0.0, t),
                _ => packet_any::<2>(packet, r, 0.0, t),
            };
            hit |= u32::from(h) << i;
        }
        hit
    }

    /// One packet of at most [`PACKET_RAYS`] rays: the mask of those that hit something.
    ///
    /// `recent` holds the leaves that blocked rays of the previous packets, most recent first (a
    /// shadow cache, Haines and Greenberg 1986): coherent shadow rays are mostly blocked by the
    /// same few triangles, so each ray is tested against those leaves before any traversal, and
    /// only the rays they do not block walk the tree. The answer is the same (an any-hit query
    /// does not depend on the order in which triangles are tested).
    fn packet_any_hit(
        &self,
        rays: &[Ray],
        t_max: &[f32],
        recent: &mut [u32; RECENT_LEAVES],
    ) -> u32 {
        let Some(root) = self.root else {
            return 0;
        };
        let mut alive = 0u32;
        for (i, (r, &t)) in rays.iter().zip(t_max).take(PACKET_RAYS).enumerate() {
            alive |= u32::from(usable(r, 0.0, t)) << i;
        }
        let mut hit = 0u32;
        for &p in recent.iter() {
            if p != NO_LEAF && hit != alive {
                hit |= self.leaf_hits(p, rays, t_max, alive & !hit);
            }
        }
        if hit == alive {
            return hit;
        }
        // Rays from one point (a hemisphere of shadow rays) share each node's bounds less it.
        let origin = rays.first().map(|r| r.o);
        let shared = origin.filter(|o| rays.iter().all(|r| r.o == *o));
        // (child reference, rays that entered it)
        let mut stack = [(0u32, 0u32); STACK_SIZE];
        let mut sp = 0;
        let (mut cur, mut mask) = (root, alive & !hit);
        loop {
            if cur & LEAF != 0 {
                let p = cur & !LEAF;
                let h = self.leaf_hits(p, rays, t_max, mask);
                if h != 0 {
                    hit |= h;
                    if !recent.contains(&p) {
                        recent.rotate_right(1);
                        recent[0] = p;
                    }
                    if hit == alive {
                        return hit;
                    }
                }
            } else if let Some(node) = self.nodes.get(cur as usize) {
                // Per child lane, a byte of the rays that enter it.
                let mut lanes = 0u32;
                let mut m = mask;
                if let Some(o) = shared {
                    let rel: [F4; 6] =
                        std::array::from_fn(|row| F4(node.r[row]) - F4::splat(o[row % 3]));
                    while m != 0 {
                        let i = m.trailing_zeros() as usize;
                        m &= m - 1;
                        let (entered, _) = enter_relative(&rel, &rays[i], 0.0, t_max[i]);
                        lanes |= SPREAD[(entered & 15) as usize] << i;
                    }
                } else {
                    while m != 0 {
                        let i = m.trailing_zeros() as usize;
                        m &= m - 1;
                        let (entered, _) = enter(node, &rays[i], 0.0, t_max[i]);
                        lanes |= SPREAD[(entered & 15) as usize] << i;
                    }
                }
                let mut next = None;
                for l in 0..4 {
                    let m = (lanes >> (8 * l)) & 0xff;
                    if m != 0
                        && let Some(prev) = next.replace((node.child(l), m))
                        && let Some(slot) = stack.get_mut(sp)
                    {
                        *slot = prev;
                        sp += 1;
                    }
                }
                if let Some((child, m)) = next {
                    (cur, mask) = (child, m);
                    continue;
                }
            }
            // Pop the next node that a ray still without a hit entered.
            loop {
                if sp == 0 {
                    return hit;
                }
                sp -= 1;
                let (child, m) = stack[sp];
                if m & !hit != 0 {
                    (cur, mask) = (child, m & !hit);
                    break;
                }
            }
        }
    }

    /// Shadow-ray visibility: whether the segment from `from` to `to` is unobstructed, ignoring hits
    /// closer than `eps` (a fraction of the segment) to either end.
    pub fn visible(&self, from: Vec3, to: Vec3, eps: f32) -> bool {
        let ray = Ray::new(from, to - from);
        !self.any_hit(&ray, eps, 1.0 - eps)
    }

    /// An any-hit traversal to its end.
    fn walk<const KZ: usize>(&self, w: &mut Walk, r: &Ray, t_min: f32) -> bool {
        loop {
            if let Some(hit) = self.step::<KZ>(w, r, t_min) {
                return hit;
            }
        }
    }

    /// One step of an any-hit traversal (a node or a leaf): `Some(hit)` when it is over.
    #[inline(always)]
    fn step<const KZ: usize>(&self, w: &mut Walk, r: &Ray, t_min: f32) -> Option<bool> {
        let cur = w.cur;
        if cur & LEAF != 0 {
            if let Some(packet) = self.packets.get((cur & !LEAF) as usize)
                && packet_any::<KZ>(packet, r, t_min, w.t_max)
            {
                return Some(true);
            }
        } else if let Some(node) = self.nodes.get(cur as usize) {
            let (mask, _) = enter(node, r, t_min, w.t_max);
            // Continue with the last entered child and push the others, branch-free (the order
            // matters little for an any-hit query).
            let (n, lanes) = COMPRESS[(mask & 15) as usize];
            if n > 0 {
                if let Some(top) = w.stack.get_mut(w.sp..w.sp + 4) {
                    for (slot, &l) in top.iter_mut().zip(&lanes) {
                        *slot = node.child(usize::from(l & 3));
                    }
                }
                let n = usize::from(n);
                w.sp += n - 1;
                w.cur = node.child(usize::from(lanes[(n - 1) & 3] & 3));
                return None;
            }
        }
        if w.sp == 0 {
            return Some(false);
        }
        w.sp -= 1;
        w.cur = w.stack[w.sp];
        None
    }

    fn closest<const KZ: usize>(&self, r: &Ray, t_min: f32, mut t_max: f32) -> Option<Hit> {
        let mut cur = self.root?;
        // (packet, lane, [t, u, v])
        let mut best: Option<(usize, usize, [f32; 3])> = None;
        let mut stack = [(0u32, 0.0f32); STACK_SIZE];
        let mut sp = 0;
        loop {
            if cur & LEAF != 0 {
                let p = (cur & !LEAF) as usize;
                if let Some(packet) = self.packets.get(p)
                    && let Some((lane, h)) = packet_closest::<KZ>(packet, r, t_min, t_max)
                    && (best.is_none() || h[0] < t_max)
                {
                    t_max = h[0];
                    best = Some((p, lane, h));
                }
            } else if let Some(node) = self.nodes.get(cur as usize) {
                let (mask, tn) = enter(node, r, t_min, t_max);
                let (n, c) = sorted(node, mask, &tn);
                if n > 0 {
                    if let Some(top) = stack.get_mut(sp..sp + 4) {
                        for (slot, &(t, child)) in top.iter_mut().zip(&c) {
                            *slot = (child, t);
                        }
                    }
                    sp += n - 1;
                    cur = c[(n - 1) & 3].1;
                    continue;
                }
            }
            // Pop the next child that may still hold a nearer hit.
            loop {
                if sp == 0 {
                    return best.map(|(p, lane, [t, u, v])| Hit {
                        t,
                        triangle: self.ids[p][lane] as usize,
                        u,
                        v,
                    });
                }
                sp -= 1;
                let (child, t) = stack[sp];
                if t <= slack(t_max) {
                    cur = child;
                    break;
                }
            }
        }
    }
}
