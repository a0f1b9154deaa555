//! The second pass (seed 4.1.7, second pass) and hysteresis: the maximum resource vector is distributed
//! from the root down; each cellula stores what it received and picks the detail level it can afford
//! (what it spent on its own content and what it kept follow from those and its children's shares).
//!
//! **Distribution at one cellula** with `R` received (all arithmetic per resource, exact integers):
//! 1. if its level 0 does not fit in `R`, it generates nothing and hands on nothing;
//! 2. it reserves its level 0; then, in priority order (highest weighted angular size first, ties by
//!    id), each instanced child whose *minimum* (its level 0) fits in what is left gets it — so everything
//!    worth seeing appears at low detail before anything gets high detail;
//! 3. it picks its own level: the highest up to the wanted one that fits;
//! 4. again in priority order, each child that got its minimum is topped up towards its *need*
//!    (its wanted level plus its subtree's needs) with what is left;
//! 5. what is left over is its `spare`.
//!
//! A cellula never hands on more than it received minus what it spent, so the sum over the whole tree
//! never exceeds the root's budget. Of two children with the same costs, the one with the higher
//! priority (nearer, larger or more important) is served first in both rounds, so it never receives
//! less in any resource.
//!
//! **Hysteresis.** In real-time updates, a cellula keeps its current level until the affordable level
//! has differed from it by more than `margin` levels for `updates` consecutive updates (in the same
//! direction). The only exception is the budget: a current level that no longer fits is dropped at once.
//! Since a parent reserves for each child only what the child wants (pass 1 is free of hysteresis, so
//! that incremental and full passes agree exactly), a cellula whose wanted level falls drops at once and
//! rises again only after `updates` updates: an ultranaut oscillating across a level boundary makes the
//! level change at most once, never flicker. A full pass resets hysteresis (levels jump straight to what
//! is affordable).
//!
//! Pass 2 is incremental too: it recomputes a cellula only if what it received changed or pass 1 marked
//! it (its wanted level, its children's needs or their priority order changed, or a hysteresis count is
//! running), and descends only into marked subtrees.

use super::GenerationError;
use super::cost::CostVector;
use super::pass::{Generator, NO_LEVEL, PassStats};
use crate::cellula::{CellulaId, CellulaTree, UltranautPath};

/// Hysteresis of detail-level changes (see the module doc).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Hysteresis {
    /// A difference of at most this many levels is ignored.
    pub margin: u8,
    /// Consecutive updates the difference must last (0 or 1: change at once).
    pub updates: u8,
}

impl Default for Hysteresis {
    fn default() -> Self {
        Hysteresis {
            margin: 0,
            updates: 4,
        }
    }
}

/// The generation state of one cellula after a pass.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CellulaState {
    pub instanced: bool,
    /// The level it wants (from its score), `None` for none.
    pub wanted: Option<u8>,
    /// The level it generates, `None` for nothing.
    pub level: Option<u8>,
    /// What its subtree needs (pass 1).
    pub need: CostVector,
    /// What it received (pass 2).
    pub received: CostVector,
    /// What it spends on its own content.
    pub spent: CostVector,
    /// What it kept unused.
    pub spare: CostVector,
}

fn opt(level: u8) -> Option<u8> {
    (level != NO_LEVEL).then_some(level)
}

/// Levels as signed numbers, "none" below level 0.
fn rank(level: u8) -> i32 {
    if level == NO_LEVEL {
        -1
    } else {
        i32::from(level)
    }
}

impl Generator {
    /// Runs both passes from scratch at time `t` with the ultranaut at `viewer`, with no hysteresis.
    pub fn full(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        viewer: &UltranautPath,
    ) -> Result<PassStats, GenerationError> {
        let mut stats = PassStats::default();
        self.pass1(tree, t, viewer, true, &mut stats)?;
        self.hysteresis_on = false;
        self.budget_changed = true;
        self.pass2(tree, t, true, &mut stats)?;
        Ok(stats)
    }

    /// The real-time update: both passes touching only what changed since the last pass, with
    /// hysteresis. The first call on a fresh generator is a full pass.
    pub fn update(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        viewer: &UltranautPath,
    ) -> Result<PassStats, GenerationError> {
        if self.last_t.is_nan() {
            return self.full(tree, t, viewer);
        }
        let mut stats = PassStats::default();
        self.pass1(tree, t, viewer, false, &mut stats)?;
        self.hysteresis_on = true;
        self.pass2(tree, t, false, &mut stats)?;
        Ok(stats)
    }

    /// Changes the maximum resource vector (takes effect at the next pass).
    pub fn set_budget(&mut self, budget: CostVector) {
        if budget != self.budget {
            self.budget = budget;
            self.budget_changed = true;
        }
    }

    pub fn budget(&self) -> CostVector {
        self.budget
    }

    pub fn len(&self) -> usize {
        self.n
    }

    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The state of cellula `id`.
    pub fn state(&self, id: CellulaId) -> Result<CellulaState, GenerationError> {
        let i = id.index();
        if i >= self.n {
            return Err(GenerationError::UnknownCellula(id));
        }
        Ok(CellulaState {
            instanced: self.instanced[i],
            wanted: opt(self.desired[i]),
            level: opt(self.level[i]),
            need: self.need[i],
            received: self.received[i],
            spent: self.spent(i),
            spare: self.spare(i),
        })
    }

    /// The level cellula `id` generates, `None` for nothing (or an unknown id).
    pub fn level(&self, id: CellulaId) -> Option<u8> {
        self.level.get(id.index()).copied().and_then(opt)
    }

    /// Every cellula's state, in id order.
    pub fn states(&self) -> Vec<CellulaState> {
        (0..self.n)
            .filter_map(|i| self.state(CellulaId(i as u32)).ok())
            .collect()
    }

    /// The sum of what all cellulae spend on their own content.
    pub fn total_spent(&self) -> CostVector {
        let mut s = CostVector::ZERO;
        for i in 0..self.n {
            if self.instanced[i] {
                s.add_assign(&self.spent(i));
            }
        }
        s
    }

    /// Cellulae whose hysteresis count is running (a level change is pending).
    pub fn pending(&self) -> usize {
        self.pending_count.iter().filter(|&&c| c > 0).count()
    }

    /// Pass 2 from the root.
    fn pass2(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        force: bool,
        stats: &mut PassStats,
    ) -> Result<(), GenerationError> {
        if force {
            return self.sweep2(tree, t, stats);
        }
        let root = 0usize;
        let mut stack: Vec<(u32, CostVector)> = Vec::new();
        if force || self.budget_changed || self.dirty[root] || self.dirty_below[root] {
            stack.push((root as u32, self.budget));
        }
        self.budget_changed = false;
        let mut gives = std::mem::take(&mut self.gives);
        while let Some((c, r)) = stack.pop() {
            let ci = c as usize;
            let s = self.child_start[ci] as usize;
            let len = self.order_len[ci] as usize;
            let recompute = force || r != self.received[ci] || self.dirty[ci];
            self.dirty[ci] = false;
            self.dirty_below[ci] = false;
            if recompute {
                stats.allocated += 1;
                self.received[ci] = r;
                if let Err(e) = self.prepare_order(tree, t, ci, stats) {
                    self.gives = gives;
                    return Err(e);
                }
                self.allocate(ci, &mut gives);
                for j in (0..len).rev() {
                    let k = self.order[s + j] as usize;
                    let g = gives[j].0;
                    if force || g != self.received[k] || self.dirty[k] || self.dirty_below[k] {
                        stack.push((k as u32, g));
                    }
                }
            } else {
                for j in (s..s + len).rev() {
                    let k = self.order[j] as usize;
                    if self.dirty[k] || self.dirty_below[k] {
                        stack.push((k as u32, self.received[k]));
                    }
                }
            }
        }
        self.gives = gives;
        Ok(())
    }

    /// The forced pass 2 as one sweep in id order (parents before children), computing what the
    /// walk computes with every cellula recomputed.
    fn sweep2(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        stats: &mut PassStats,
    ) -> Result<(), GenerationError> {
        self.budget_changed = false;
        let mut gives = std::mem::take(&mut self.gives);
        let mut result = Ok(());
        for ci in 0..self.n {
            if !self.instanced[ci] {
                continue;
            }
            if ci == 0 {
                self.received[0] = self.budget;
            }
            self.dirty[ci] = false;
            self.dirty_below[ci] = false;
            stats.allocated += 1;
            if let Err(e) = self.prepare_order(tree, t, ci, stats) {
                result = Err(e);
                break;
            }
            self.allocate(ci, &mut gives);
            let s = self.child_start[ci] as usize;
            for (j, g) in gives.iter().enumerate() {
                self.received[self.order[s + j] as usize] = g.0;
            }
        }
        self.gives = gives;
        result
    }

    /// Distributes `received[ci]` (module doc); writes the children's shares, in priority order, to
    /// `gives`.
    fn allocate(&mut self, ci: usize, gives: &mut Vec<(CostVector, bool)>) {
        let s = self.child_start[ci] as usize;
        let len = self.order_len[ci] as usize;
        gives.clear();
        gives.resize(len, (CostVector::ZERO, false));
        let mut avail = self.received[ci];
        let want = self.desired[ci];
        let own_min = self.cost_of(ci, if want == NO_LEVEL { NO_LEVEL } else { 0 });
        if !own_min.fits(&avail) {
            self.pending_count[ci] = 0;
            self.set_level(ci, NO_LEVEL);
            return;
        }
        avail = avail.sub(&own_min);
        // Round 1: minima in priority order.
        for (j, g) in gives.iter_mut().enumerate() {
            let k = self.order[s + j] as usize;
            let m = self.cost_of(
                k,
                if self.desired[k] == NO_LEVEL {
                    NO_LEVEL
                } else {
                    0
                },
            );
            if m.fits(&avail) {
                avail = avail.sub(&m);
                *g = (m, true);
            }
        }
        // Own level: the highest affordable up to the wanted one.
        let mut affordable = NO_LEVEL;
        if want != NO_LEVEL {
            affordable = 0;
            for l in (0..=want).rev() {
                if self.cost_of(ci, l).sub(&own_min).fits(&avail) {
                    affordable = l;
                    break;
                }
            }
        }
        let chosen = self.hysteretic(ci, affordable, &avail, &own_min);
        let own = self.cost_of(ci, chosen);
        avail = avail.sub(&own.sub(&own_min));
        // What was reserved for level 0 but not used (chosen none) goes back.
        if chosen == NO_LEVEL {
            avail.add_assign(&own_min);
        }
        self.set_level(ci, chosen);
        // Round 2: top up towards the needs, in priority order.
        for (j, g) in gives.iter_mut().enumerate() {
            if !g.1 {
                continue;
            }
            let k = self.order[s + j] as usize;
            let extra = self.need[k].sub(&g.0).min(&avail);
            avail = avail.sub(&extra);
            g.0.add_assign(&extra);
        }
    }

    /// The level to show given the affordable one and the hysteresis state.
    fn hysteretic(
        &mut self,
        ci: usize,
        affordable: u8,
        avail: &CostVector,
        own_min: &CostVector,
    ) -> u8 {
        let cur = self.level[ci];
        let h = self.hysteresis;
        if !self.hysteresis_on || h.updates <= 1 || cur == affordable {
            self.pending_count[ci] = 0;
            return affordable;
        }
        // The current level must still be wanted-compatible and fit the budget.
        let fits = cur != NO_LEVEL
            && usize::from(cur) < self.level_count(ci)
            && self.cost_of(ci, cur).sub(own_min).fits(avail);
        if cur != NO_LEVEL && !fits {
            self.pending_count[ci] = 0;
            return affordable;
        }
        if (rank(affordable) - rank(cur)).unsigned_abs() <= u32::from(h.margin) {
            self.pending_count[ci] = 0;
            return cur;
        }
        if self.pending_target[ci] == affordable && self.pending_count[ci] > 0 {
            self.pending_count[ci] = self.pending_count[ci].saturating_add(1);
        } else {
            self.pending_target[ci] = affordable;
            self.pending_count[ci] = 1;
        }
        if self.pending_count[ci] >= h.updates {
            self.pending_count[ci] = 0;
            affordable
        } else {
            // Look again at the next update even if nothing else changes.
            self.mark(ci);
            cur
        }
    }

    fn set_level(&mut self, ci: usize, level: u8) {
        self.level[ci] = level;
    }

    /// What cellula `i` spends on its own content: its level's cost.
    fn spent(&self, i: usize) -> CostVector {
        self.cost_of(i, self.level[i])
    }

    /// What cellula `i` kept unused: what it received less its own level and what it handed on
    /// (its instanced children received exactly their shares).
    fn spare(&self, i: usize) -> CostVector {
        let s = self.child_start[i] as usize;
        let mut out = self.spent(i);
        for j in s..s + self.order_len[i] as usize {
            out.add_assign(&self.received[self.order[j] as usize]);
        }
        self.received[i].sub(&out)
    }
}
