//! The queries: closest hit and any hit, near child first, with a fixed stack of
//! [`STACK_SIZE`] entries (the build bounds the depth below it) and no allocation.
//!
//! Each query is monomorphised on the ray's dominant axis `kz` (three copies), so that the
//! triangle test's permutation is known at compile time.

use super::bvh::{Bvh, Node, STACK_SIZE};
use super::triangle::{Ray, packet_any, packet_closest};
use super::{Hit, Vec3};

/// `2γ₃` (Pharr, Jakob, Humphreys, PBRT 3 §3.9): the relative error bound of `(b - o) · inv` in the
/// slab test, twice, by which the exit distance is enlarged.
const SLAB_SLACK: f32 = 2.0 * (3.0 * f32::EPSILON * 0.5) / (1.0 - 3.0 * f32::EPSILON * 0.5);

/// The conservative exit bound `t + 2γ₃|t|`.
#[inline(always)]
fn slack(t: f32) -> f32 {
    t + t.abs() * SLAB_SLACK
}

/// The entry distance of `ray` into `node` within `[t_min, t_max]`, or `+inf` for a miss.
///
/// Per axis, the near and far planes are chosen by the sign of the direction. A `±0` component has
/// an infinite inverse: a plane on the wrong side gives `±inf` (a miss or no bound), and an origin on
/// the plane gives `0 · inf = NaN`, which the comparisons ignore (the ray lies in the plane: no
/// bound), which is the closed box's answer.
#[inline(always)]
fn enter(node: &Node, r: &Ray, t_min: f32, t_max: f32) -> f32 {
    let f = &node.f;
    let mut tn = t_min;
    let mut tf = t_max;
    for k in 0..3 {
        let a = (f[usize::from(r.near[k] & 7)] - r.o[k]) * r.inv[k];
        let b = (f[usize::from(r.far[k] & 7)] - r.o[k]) * r.inv[k];
        tn = if a > tn { a } else { tn };
        tf = if b < tf { b } else { tf };
    }
    if tn <= slack(tf) { tn } else { f32::INFINITY }
}

/// Whether `[t_min, t_max]` can contain a hit (finite, not NaN, not empty).
fn usable(ray: &Ray, t_min: f32, t_max: f32) -> bool {
    ray.is_valid() && t_min <= t_max && t_min < f32::INFINITY && t_max > f32::NEG_INFINITY
}

impl Bvh {
    /// The nearest hit with `t_min <= t <= t_max`, `None` if there is none.
    pub fn closest_hit(&self, ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
        if !usable(ray, t_min, t_max) || self.nodes.is_empty() {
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
        if !usable(ray, t_min, t_max) || self.nodes.is_empty() {
            return false;
        }
        match ray.kz {
            0 => self.any::<0>(ray, t_min, t_max),
            1 => self.any::<1>(ray, t_min, t_max),
            _ => self.any::<2>(ray, t_min, t_max),
        }
    }

    /// [`any_hit`](Self::any_hit) for each ray `i` with `t_min = 0` and `t_max[i]`, into `out[i]`.
    /// Processes as many rays as the shortest of the three slices has entries.
    pub fn any_hit_batch(&self, rays: &[Ray], t_max: &[f32], out: &mut [bool]) {
        for ((ray, &t_max), out) in rays.iter().zip(t_max).zip(out) {
            *out = self.any_hit(ray, 0.0, t_max);
        }
    }

    /// Shadow-ray visibility: whether the segment from `from` to `to` is unobstructed, ignoring hits
    /// closer than `eps` (a fraction of the segment) at either end.
    pub fn visible(&self, from: Vec3, to: Vec3, eps: f32) -> bool {
        let ray = Ray::new(from, to - from);
        !self.any_hit(&ray, eps, 1.0 - eps)
    }

    fn closest<const KZ: usize>(&self, r: &Ray, t_min: f32, mut t_max: f32) -> Option<Hit> {
        let nodes = &self.nodes[..];
        let root = nodes.first()?;
        if enter(root, r, t_min, t_max) == f32::INFINITY {
            return None;
        }
        // (packet, lane, [t, u, v])
        let mut best: Option<(usize, usize, [f32; 3])> = None;
        let mut stack = [(0u32, 0.0f32); STACK_SIZE];
        let mut sp = 0;
        let mut node = root;
        loop {
            let count = node.count();
            if count == 0 {
                let c = node.first();
                if let Some([left, right]) = nodes.get(c..c + 2) {
                    let tl = enter(left, r, t_min, t_max);
                    let tr = enter(right, r, t_min, t_max);
                    if tl < f32::INFINITY {
                        if tr < f32::INFINITY {
                            let (near, far, t_far) = if tl <= tr {
                                (left, c + 1, tr)
                            } else {
                                (right, c, tl)
                            };
                            stack[sp] = (far as u32, t_far);
                            sp += 1;
                            node = near;
                        } else {
                            node = left;
                        }
                        continue;
                    } else if tr < f32::INFINITY {
                        node = right;
                        continue;
                    }
                }
            } else {
                let first = node.first();
                let packets = first..first + count.div_ceil(4);
                for (p, packet) in self.packets[packets.clone()].iter().enumerate() {
                    if let Some((lane, h)) = packet_closest::<KZ>(packet, r, t_min, t_max)
                        && (best.is_none() || h[0] < t_max)
                    {
                        t_max = h[0];
                        best = Some((packets.start + p, lane, h));
                    }
                }
            }
            // Pop the next node that may still hold a nearer hit.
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
                let (n, t) = stack[sp];
                if t <= slack(t_max) {
                    node = &nodes[n as usize];
                    break;
                }
            }
        }
    }

    fn any<const KZ: usize>(&self, r: &Ray, t_min: f32, t_max: f32) -> bool {
        let nodes = &self.nodes[..];
        let Some(root) = nodes.first() else {
            return false;
        };
        if enter(root, r, t_min, t_max) == f32::INFINITY {
            return false;
        }
        let mut stack = [0u32; STACK_SIZE];
        let mut sp = 0;
        let mut node = root;
        loop {
            let count = node.count();
            if count == 0 {
                let c = node.first();
                if let Some([left, right]) = nodes.get(c..c + 2) {
                    let tl = enter(left, r, t_min, t_max);
                    let tr = enter(right, r, t_min, t_max);
                    if tl < f32::INFINITY {
                        if tr < f32::INFINITY {
                            let (near, far) = if tl <= tr { (left, c + 1) } else { (right, c) };
                            stack[sp] = far as u32;
                            sp += 1;
                            node = near;
                        } else {
                            node = left;
                        }
                        continue;
                    } else if tr < f32::INFINITY {
                        node = right;
                        continue;
                    }
                }
            } else {
                let first = node.first();
                for packet in &self.packets[first..first + count.div_ceil(4)] {
                    if packet_any::<KZ>(packet, r, t_min, t_max) {
                        return true;
                    }
                }
            }
            if sp == 0 {
                return false;
            }
            sp -= 1;
            node = &nodes[stack[sp] as usize];
        }
    }
}

// TEMP-STATS
impl Bvh {
    #[doc(hidden)]
    pub fn temp_stats(&self, r: &Ray, t_min: f32, t_max: f32) -> (usize, usize, bool) {
        let nodes = &self.nodes[..];
        let mut visited = 0;
        let mut packets = 0;
        let Some(root) = nodes.first() else {
            return (0, 0, false);
        };
        if enter(root, r, t_min, t_max) == f32::INFINITY {
            return (1, 0, false);
        }
        let mut stack = vec![root];
        while let Some(node) = stack.pop() {
            visited += 1;
            if node.count() == 0 {
                let c = node.first();
                let (l, rr) = (&nodes[c], &nodes[c + 1]);
                let tl = enter(l, r, t_min, t_max);
                let tr = enter(rr, r, t_min, t_max);
                if tl < f32::INFINITY && tr < f32::INFINITY {
                    if tl <= tr {
                        stack.push(rr);
                        stack.push(l);
                    } else {
                        stack.push(l);
                        stack.push(rr);
                    }
                } else if tl < f32::INFINITY {
                    stack.push(l);
                } else if tr < f32::INFINITY {
                    stack.push(rr);
                }
            } else {
                let first = node.first();
                for p in &self.packets[first..first + node.count().div_ceil(4)] {
                    packets += 1;
                    if packet_any::<2>(p, r, t_min, t_max) && r.kz == 2 {
                        return (visited, packets, true);
                    }
                    if r.kz != 2
                        && match r.kz {
                            0 => packet_any::<0>(p, r, t_min, t_max),
                            _ => packet_any::<1>(p, r, t_min, t_max),
                        }
                    {
                        return (visited, packets, true);
                    }
                }
            }
        }
        (visited, packets, false)
    }
}
