//! The generator and its first pass (seed 4.1.7, first pass): from the root with the ultranaut's
//! position, each instanced cellula scores its children by weighted angular size, instances those above
//! their threshold, picks the detail level each wants, and sums the children's cost vectors up to the
//! root.
//!
//! **Scores.** A child of enclosing radius `r` whose centre is at distance `d` from the ultranaut has
//! weighted angular size `score = importance · r / max(d, r)` (at most `importance`, reached when the
//! ultranaut is inside it). It is instanced when `score ≥ content.min_score`; it wants the last level
//! whose `min_score ≤ score`. Its *need* is that level's cost plus its instanced children's needs; its
//! *minimum* is its level 0's cost.
//!
//! **Incremental updates and dirty propagation.** Everything a cellula decides about its children
//! (instanced or not, wanted level, priority order) changes only when some distance crosses a
//! threshold. When a cellula is evaluated it records its *slack*: how far the ultranaut may move before
//! any of those decisions could change — the distance to the nearest threshold of every child
//! (`|max(d, r) − a / threshold|`), and for each pair of neighbours in priority order the displacement
//! `δ = (aᵢ dⱼ − aⱼ dᵢ) / (aᵢ + aⱼ)` at which they could swap. A subtree's slack is the minimum over it,
//! less what the ultranaut has moved since each part was last visited. Frames are rigid, so the
//! ultranaut moves by the same distance in all of them: a subtree whose slack exceeds the distance moved
//! is skipped whole. When time advances, cellulae whose children move or which spin are re-evaluated
//! (their ancestors are visited to reach them). The same code with every check forced is the full pass,
//! so an update computes exactly what a full pass would.

use glam::DVec3;

use super::GenerationError;
use super::budget::Hysteresis;
use super::cost::{Content, CostVector, DetailLevel};
use crate::cellula::{CellulaId, CellulaTree, UltranautPath};

/// "No level": the cellula generates nothing of its own.
pub const NO_LEVEL: u8 = u8::MAX;

/// What one pass touched.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PassStats {
    /// Cellulae whose children were re-scored in pass 1.
    pub evaluated: usize,
    /// Cellulae visited in pass 1 (evaluated or descended through).
    pub visited: usize,
    /// Cellulae whose allocation was recomputed in pass 2.
    pub allocated: usize,
    /// Cellulae instanced after the pass.
    pub instanced: usize,
}

/// The two-pass generator over one [`CellulaTree`]: per-cellula state kept between updates (seed 4.1.7,
/// second pass, step 3: what each cellula received and distributed).
#[derive(Debug, Clone)]
pub struct Generator {
    pub(super) n: usize,
    pub(super) parent: Vec<u32>,
    pub(super) child_start: Vec<u32>,
    /// Per cellula, its children's range in `order`: the first `order_len` are the instanced ones in
    /// priority order, the rest the others.
    pub(super) order: Vec<u32>,
    pub(super) order_len: Vec<u32>,
    pub(super) importance: Vec<f64>,
    pub(super) min_score: Vec<f64>,
    pub(super) level_start: Vec<u32>,
    pub(super) levels: Vec<DetailLevel>,
    /// Children move in this cellula's frame, or it spins: re-evaluate when time changes.
    anim_here: Vec<bool>,
    /// `anim_here` somewhere in the subtree.
    anim_below: Vec<bool>,
    // Pass-1 state.
    pub(super) instanced: Vec<bool>,
    pub(super) desired: Vec<u8>,
    pub(super) need: Vec<CostVector>,
    valid: Vec<bool>,
    eval_pos: Vec<DVec3>,
    visit_pos: Vec<DVec3>,
    own_slack: Vec<f64>,
    sub_slack: Vec<f64>,
    moved: Vec<f64>,
    pub(super) last_t: f64,
    // Pass-2 state.
    pub(super) received: Vec<CostVector>,
    pub(super) spent: Vec<CostVector>,
    pub(super) spare: Vec<CostVector>,
    pub(super) level: Vec<u8>,
    pub(super) pending_target: Vec<u8>,
    pub(super) pending_count: Vec<u8>,
    pub(super) dirty: Vec<bool>,
    pub(super) dirty_below: Vec<bool>,
    pub(super) budget: CostVector,
    pub(super) budget_changed: bool,
    pub(super) hysteresis: Hysteresis,
    pub(super) hysteresis_on: bool,
    pub(super) instanced_count: usize,
    pub(super) gives: Vec<(CostVector, bool)>,
    scratch: Vec<Scored>,
    stack: Vec<Frame>,
}

#[derive(Debug, Clone, Copy)]
struct Scored {
    score: f64,
    weight: f64,
    dist: f64,
    id: u32,
}

#[derive(Debug, Clone, Copy)]
enum Frame {
    Enter(u32, DVec3, u32),
    Exit(u32),
}

const NONE: u32 = u32::MAX;

impl Generator {
    /// A generator for `tree` with `content[i]` for cellula `i`, spending at most `budget` per frame.
    pub fn new(
        tree: &CellulaTree,
        content: &[Content],
        budget: CostVector,
        hysteresis: Hysteresis,
    ) -> Result<Generator, GenerationError> {
        let n = tree.len();
        if content.len() != n {
            return Err(GenerationError::ContentCount {
                cellulae: n,
                content: content.len(),
            });
        }
        let mut parent = vec![NONE; n];
        let mut child_start = Vec::with_capacity(n + 1);
        let mut order = Vec::with_capacity(n);
        let mut anim_here = vec![false; n];
        for (id, c) in tree.iter() {
            child_start.push(order.len() as u32);
            for &k in c.children() {
                parent[k.index()] = id.0;
                order.push(k.0);
                if tree.node(k).motion().is_moving() {
                    anim_here[id.index()] = true;
                }
            }
            if c.spin().is_some() {
                anim_here[id.index()] = true;
            }
        }
        child_start.push(order.len() as u32);
        let mut anim_below = anim_here.clone();
        for i in (1..n).rev() {
            if anim_below[i] {
                anim_below[parent[i] as usize] = true;
            }
        }
        let mut level_start = Vec::with_capacity(n + 1);
        let mut levels = Vec::new();
        for (i, c) in content.iter().enumerate() {
            c.validate()
                .map_err(|what| GenerationError::InvalidContent {
                    cellula: CellulaId(i as u32),
                    what,
                })?;
            level_start.push(levels.len() as u32);
            levels.extend_from_slice(&c.levels);
        }
        level_start.push(levels.len() as u32);
        Ok(Generator {
            n,
            parent,
            child_start,
            order,
            order_len: vec![0; n],
            importance: content.iter().map(|c| c.importance).collect(),
            min_score: content.iter().map(|c| c.min_score).collect(),
            level_start,
            levels,
            anim_here,
            anim_below,
            instanced: vec![false; n],
            desired: vec![NO_LEVEL; n],
            need: vec![CostVector::ZERO; n],
            valid: vec![false; n],
            eval_pos: vec![DVec3::ZERO; n],
            visit_pos: vec![DVec3::ZERO; n],
            own_slack: vec![0.0; n],
            sub_slack: vec![0.0; n],
            moved: vec![0.0; n],
            last_t: f64::NAN,
            received: vec![CostVector::ZERO; n],
            spent: vec![CostVector::ZERO; n],
            spare: vec![CostVector::ZERO; n],
            level: vec![NO_LEVEL; n],
            pending_target: vec![NO_LEVEL; n],
            pending_count: vec![0; n],
            dirty: vec![false; n],
            dirty_below: vec![false; n],
            budget,
            budget_changed: true,
            hysteresis,
            hysteresis_on: false,
            instanced_count: 0,
            gives: Vec::new(),
            scratch: Vec::new(),
            stack: Vec::new(),
        })
    }

    pub(super) fn levels_of(&self, i: usize) -> &[DetailLevel] {
        &self.levels[self.level_start[i] as usize..self.level_start[i + 1] as usize]
    }

    /// The cost of `level` of cellula `i` (zero for [`NO_LEVEL`]).
    pub(super) fn cost_of(&self, i: usize, level: u8) -> CostVector {
        if level == NO_LEVEL {
            CostVector::ZERO
        } else {
            self.levels[self.level_start[i] as usize + usize::from(level)].cost
        }
    }

    /// Marks cellula `i` for reallocation in the next second pass.
    pub(super) fn mark(&mut self, i: usize) {
        self.dirty[i] = true;
        let mut p = self.parent[i];
        while p != NONE && !self.dirty_below[p as usize] {
            self.dirty_below[p as usize] = true;
            p = self.parent[p as usize];
        }
    }

    /// Forgets the state of the instanced subtree under `i` (which is no longer instanced).
    fn clear_subtree(&mut self, i: usize) {
        let mut stack = vec![i as u32];
        while let Some(c) = stack.pop() {
            let c = c as usize;
            let s = self.child_start[c] as usize;
            stack.extend_from_slice(&self.order[s..s + self.order_len[c] as usize]);
            if self.instanced[c] {
                self.instanced_count -= 1;
            }
            self.instanced[c] = false;
            self.desired[c] = NO_LEVEL;
            self.need[c] = CostVector::ZERO;
            self.valid[c] = false;
            self.order_len[c] = 0;
            self.received[c] = CostVector::ZERO;
            self.spent[c] = CostVector::ZERO;
            self.spare[c] = CostVector::ZERO;
            self.level[c] = NO_LEVEL;
            self.pending_count[c] = 0;
            self.pending_target[c] = NO_LEVEL;
            self.dirty[c] = false;
            self.dirty_below[c] = false;
        }
    }

    fn wanted_level(&self, i: usize, score: f64) -> u8 {
        let n = self.levels_of(i).partition_point(|l| l.min_score <= score);
        if n == 0 { NO_LEVEL } else { (n - 1) as u8 }
    }

    /// Distance (in the effective distance `max(d, r)`) to the nearest threshold of cellula `i`.
    fn threshold_slack(&self, i: usize, weight: f64, dist: f64) -> f64 {
        let mut s = f64::INFINITY;
        let mut check = |t: f64| {
            if t > 0.0 {
                s = s.min((dist - weight / t).abs());
            }
        };
        check(self.min_score[i]);
        for l in self.levels_of(i) {
            check(l.min_score);
        }
        s
    }

    /// Pass 1. `force` re-evaluates everything (the full pass).
    pub(super) fn pass1(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        viewer: &UltranautPath,
        force: bool,
        stats: &mut PassStats,
    ) -> Result<(), GenerationError> {
        if tree.len() != self.n {
            return Err(GenerationError::TreeChanged {
                expected: self.n,
                found: tree.len(),
            });
        }
        if !t.is_finite() {
            return Err(GenerationError::NonFiniteTime(t));
        }
        let path_pos = viewer.positions(tree, t)?;
        let path = viewer.cellulae();
        let t_changed = t.to_bits() != self.last_t.to_bits();
        self.last_t = t;

        // The root's own wanted level.
        let root = tree.root().index();
        let rr = tree.node(tree.root()).radius();
        let rw = self.importance[root] * rr;
        let root_score = if rw > 0.0 {
            rw / path_pos[0].length().max(rr)
        } else {
            0.0
        };
        let d = self.wanted_level(root, root_score);
        if !self.instanced[root] || d != self.desired[root] {
            if !self.instanced[root] {
                self.instanced_count += 1;
            }
            self.instanced[root] = true;
            self.desired[root] = d;
            self.mark(root);
        }

        let mut stack = std::mem::take(&mut self.stack);
        let mut scratch = std::mem::take(&mut self.scratch);
        stack.clear();
        stack.push(Frame::Enter(root as u32, path_pos[0], 0));
        while let Some(frame) = stack.pop() {
            match frame {
                Frame::Enter(c, v, depth) => {
                    let ci = c as usize;
                    let eval_moved = (v - self.eval_pos[ci]).length();
                    let visit_moved = (v - self.visit_pos[ci]).length();
                    let reeval = force
                        || !self.valid[ci]
                        || (t_changed && self.anim_here[ci])
                        || eval_moved >= self.own_slack[ci];
                    let descend = reeval
                        || (t_changed && self.anim_below[ci])
                        || visit_moved >= self.sub_slack[ci];
                    if !descend {
                        self.moved[ci] = visit_moved;
                        continue;
                    }
                    stats.visited += 1;
                    self.moved[ci] = 0.0;
                    self.visit_pos[ci] = v;
                    if reeval {
                        stats.evaluated += 1;
                        self.eval_pos[ci] = v;
                        self.valid[ci] = true;
                        self.evaluate(tree, t, ci, v, &mut scratch)?;
                    }
                    stack.push(Frame::Exit(c));
                    let on_path = path.get(depth as usize + 1).copied();
                    let s = self.child_start[ci] as usize;
                    for j in (s..s + self.order_len[ci] as usize).rev() {
                        let k = self.order[j];
                        let vk = if on_path == Some(CellulaId(k)) {
                            path_pos[depth as usize + 1]
                        } else {
                            tree.node(CellulaId(k)).from_parent(t, v)
                        };
                        stack.push(Frame::Enter(k, vk, depth + 1));
                    }
                }
                Frame::Exit(c) => {
                    let ci = c as usize;
                    let own_left =
                        self.own_slack[ci] - (self.visit_pos[ci] - self.eval_pos[ci]).length();
                    let mut sub = own_left;
                    let mut need = self.cost_of(ci, self.desired[ci]);
                    let s = self.child_start[ci] as usize;
                    for j in s..s + self.order_len[ci] as usize {
                        let k = self.order[j] as usize;
                        need.add_assign(&self.need[k]);
                        sub = sub.min(self.sub_slack[k] - self.moved[k]);
                    }
                    self.sub_slack[ci] = sub;
                    if need != self.need[ci] {
                        self.need[ci] = need;
                        let p = self.parent[ci];
                        if p != NONE {
                            self.mark(p as usize);
                        }
                    }
                }
            }
        }
        self.stack = stack;
        self.scratch = scratch;
        stats.instanced = self.instanced_count;
        Ok(())
    }

    /// Re-scores the children of `ci` with the ultranaut at `v` in its frame.
    fn evaluate(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        ci: usize,
        v: DVec3,
        scratch: &mut Vec<Scored>,
    ) -> Result<(), GenerationError> {
        scratch.clear();
        let s = self.child_start[ci] as usize;
        let e = self.child_start[ci + 1] as usize;
        let mut slack = f64::INFINITY;
        let mut changed = false;
        for j in s..e {
            let k = self.order[j];
            let ki = k as usize;
            let child = tree.node(CellulaId(k));
            let r = child.radius();
            let d = (v - child.centre(t)).length();
            if !d.is_finite() {
                return Err(GenerationError::NonFinitePosition(CellulaId(k)));
            }
            let dist = d.max(r);
            let weight = self.importance[ki] * r;
            let score = if weight > 0.0 { weight / dist } else { 0.0 };
            slack = slack.min(self.threshold_slack(ki, weight, dist));
            let inst = weight > 0.0 && score >= self.min_score[ki];
            let want = if inst {
                self.wanted_level(ki, score)
            } else {
                NO_LEVEL
            };
            if inst {
                scratch.push(Scored {
                    score,
                    weight,
                    dist,
                    id: k,
                });
                if !self.instanced[ki] {
                    self.instanced_count += 1;
                    self.instanced[ki] = true;
                    self.valid[ki] = false;
                    self.desired[ki] = want;
                    self.mark(ki);
                    changed = true;
                } else if want != self.desired[ki] {
                    self.desired[ki] = want;
                    // Its need includes its own level: make sure it is visited to recompute it.
                    self.sub_slack[ki] = f64::NEG_INFINITY;
                    self.mark(ki);
                    changed = true;
                }
            } else if self.instanced[ki] {
                self.clear_subtree(ki);
                changed = true;
            }
        }
        scratch.sort_unstable_by(|a, b| b.score.total_cmp(&a.score).then(a.id.cmp(&b.id)));
        for w in scratch.windows(2) {
            let (a, b) = (w[0], w[1]);
            let sum = a.weight + b.weight;
            if sum > 0.0 {
                slack = slack.min((a.weight * b.dist - b.weight * a.dist) / sum);
            }
        }
        // A margin for rounding, so skipping is never less conservative than re-evaluating.
        self.own_slack[ci] = slack - 1e-9 * (1.0 + v.length());
        // Write the new priority order (instanced first), noting whether it changed.
        let len = scratch.len();
        if len != self.order_len[ci] as usize {
            changed = true;
        }
        for (j, sc) in scratch.iter().enumerate() {
            if self.order[s + j] != sc.id {
                changed = true;
            }
        }
        if changed {
            // Rebuild the range: instanced in priority order, then the rest in id order.
            let mut rest: Vec<u32> = self.order[s..e]
                .iter()
                .copied()
                .filter(|k| !self.instanced[*k as usize])
                .collect();
            rest.sort_unstable();
            for (j, sc) in scratch.iter().enumerate() {
                self.order[s + j] = sc.id;
            }
            self.order[s + len..e].copy_from_slice(&rest);
            self.order_len[ci] = len as u32;
            self.mark(ci);
        }
        Ok(())
    }
}
