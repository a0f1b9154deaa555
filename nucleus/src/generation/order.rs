//! The priority order of a cellula's instanced children, and when it matters.
//!
//! The second pass serves children in priority order (highest score first, ties by id). The order
//! changes whenever two neighbours' scores cross — for small siblings at similar distances, on almost
//! every step of the ultranaut — but it changes an allocation only where the cellula *rations*: where
//! what it received does not cover its subtree's need. Elsewhere every order gives every child its
//! whole need (or, when nothing is left after the cellula's own level 0, every order gives the
//! children nothing beyond their zero-cost minima), so the exact order is irrelevant.
//!
//! So a cellula's order is kept exact only while the cellula is *order-sensitive*
//! ([`Generator::order_sensitive`]): then pass 1 counts the pair-swap slack in its slack and re-sorts
//! the children when it runs out. Elsewhere the stored order may go stale; when pass 2 finds a
//! cellula has become order-sensitive it re-sorts the children at the ultranaut's current position
//! (found from the nearest ancestor visited in this pass) before allocating, and makes pass 1 watch
//! the order from then on. Either way the allocation equals the full pass's.

use glam::DVec3;

use super::GenerationError;
use super::pass::{Generator, NO_LEVEL, NONE, PassStats, Scored};
use crate::cellula::{CellulaId, CellulaTree};

impl Generator {
    /// Sorts the scored instanced children of `ci` (scored at `v`) into priority order, records the
    /// pair-swap slack, and writes the order (the whole range when `members_changed`). Returns whether
    /// the priority order differs from the stored one.
    pub(super) fn store_order(
        &mut self,
        ci: usize,
        v: DVec3,
        scratch: &mut [Scored],
        members_changed: bool,
    ) -> bool {
        scratch.sort_unstable_by(|a, b| b.score.total_cmp(&a.score).then(a.id.cmp(&b.id)));
        let mut slack = f64::INFINITY;
        for w in scratch.windows(2) {
            let (a, b) = (w[0], w[1]);
            let sum = a.weight + b.weight;
            if sum > 0.0 {
                slack = slack.min((a.weight * b.dist - b.weight * a.dist) / sum);
            }
        }
        self.order_slack[ci] = slack - 1e-9 * (1.0 + v.length());
        self.order_pos[ci] = v;
        self.order_stamp[ci] = self.pass_no;
        let s = self.child_start[ci] as usize;
        let e = self.child_start[ci + 1] as usize;
        let len = scratch.len();
        let reordered = len != self.order_len[ci] as usize
            || scratch
                .iter()
                .enumerate()
                .any(|(j, sc)| self.order[s + j] != sc.id);
        if members_changed {
            // Instanced in priority order, then the rest in id order.
            let mut rest = std::mem::take(&mut self.ids);
            rest.clear();
            rest.extend(
                self.order[s..e]
                    .iter()
                    .copied()
                    .filter(|k| !self.instanced[*k as usize]),
            );
            rest.sort_unstable();
            self.order[s + len..e].copy_from_slice(&rest);
            self.ids = rest;
        }
        if members_changed || reordered {
            for (j, sc) in scratch.iter().enumerate() {
                self.order[s + j] = sc.id;
            }
            self.order_len[ci] = len as u32;
        }
        reordered
    }

    /// Whether the allocation at `ci` (with what it has just received) could depend on the order of
    /// its children.
    pub(super) fn order_sensitive(&self, ci: usize) -> bool {
        if self.order_len[ci] < 2 {
            return false;
        }
        let r = self.received[ci];
        let want = self.desired[ci];
        let own_min = self.cost_of(ci, if want == NO_LEVEL { NO_LEVEL } else { 0 });
        if !own_min.fits(&r) || r.sub(&own_min).is_zero() {
            // Nothing for the children beyond zero-cost minima, whatever the order.
            return false;
        }
        // Hysteresis may keep a level above the wanted one, spending more than the need counts.
        let above = self.level[ci] != NO_LEVEL && (want == NO_LEVEL || self.level[ci] > want);
        above || !self.need[ci].fits(&r)
    }

    /// Before allocating `ci` in pass 2: makes its order exact if the allocation depends on it, and
    /// has pass 1 watch the order from now on.
    pub(super) fn prepare_order(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        ci: usize,
        stats: &mut PassStats,
    ) -> Result<(), GenerationError> {
        let sensitive = self.order_sensitive(ci);
        if sensitive && self.order_stamp[ci] != self.pass_no {
            let v = self.viewer_in(tree, t, ci);
            if (v - self.order_pos[ci]).length() >= self.order_slack[ci] {
                stats.evaluated += 1;
                self.resort(tree, t, ci, v)?;
            }
        }
        if sensitive && !self.rationed[ci] {
            // Make pass 1 visit this cellula next time, so that its order slack is counted. An
            // ancestor already at -inf has all of its own ancestors at -inf.
            let mut a = ci as u32;
            while a != NONE && self.sub_slack[a as usize] != f64::NEG_INFINITY {
                self.sub_slack[a as usize] = f64::NEG_INFINITY;
                a = self.parent[a as usize];
            }
        }
        self.rationed[ci] = sensitive;
        Ok(())
    }

    /// Re-sorts the instanced children of `ci` with the ultranaut at `v`.
    fn resort(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        ci: usize,
        v: DVec3,
    ) -> Result<(), GenerationError> {
        let mut scratch = std::mem::take(&mut self.scratch);
        scratch.clear();
        let s = self.child_start[ci] as usize;
        let mut result = Ok(());
        for j in s..s + self.order_len[ci] as usize {
            match self.score(tree, t, self.order[j], v) {
                Ok(sc) => scratch.push(sc),
                Err(e) => {
                    result = Err(e);
                    break;
                }
            }
        }
        if result.is_ok() {
            self.store_order(ci, v, &mut scratch, false);
        }
        self.scratch = scratch;
        result
    }

    /// The ultranaut's current position in `ci`'s frame: composed down from the nearest ancestor
    /// visited in this pass (or the root), exactly as pass 1 composes it.
    fn viewer_in(&mut self, tree: &CellulaTree, t: f64, ci: usize) -> DVec3 {
        let mut chain = std::mem::take(&mut self.ids);
        chain.clear();
        let mut a = ci as u32;
        let mut v = loop {
            if self.visit_stamp[a as usize] == self.pass_no {
                break self.visit_pos[a as usize];
            }
            if self.parent[a as usize] == NONE {
                break self.path_pos[0];
            }
            chain.push(a);
            a = self.parent[a as usize];
        };
        for &k in chain.iter().rev() {
            let depth = tree.node(CellulaId(k)).depth() as usize;
            v = if self.path.get(depth) == Some(&CellulaId(k)) {
                self.path_pos[depth]
            } else {
                self.geo.to_child(tree, t, k as usize, v)
            };
        }
        self.ids = chain;
        v
    }
}
