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
//! **Incremental updates and dirty propagation.** What a cellula decides about its children (instanced
//! or not, wanted level) changes only when some distance crosses a threshold. When a cellula is
//! evaluated it records its *slack*: how far the ultranaut may move before any of those decisions could
//! change — the distance to the nearest threshold of every child (`|max(d, r) − a / threshold|`, with
//! `a = importance · r`). The priority order of its children matters only where the second pass
//! rations them (see [`order`](super::order)); there the slack also covers, for each pair of neighbours
//! in priority order, the displacement `δ = (aᵢ dⱼ − aⱼ dᵢ) / (aᵢ + aⱼ)` at which they could swap. A
//! subtree's slack is the minimum over it, less what the ultranaut has moved since each part was last
//! visited. Frames are rigid, so the ultranaut moves by the same distance in all of them: a subtree whose
//! slack exceeds the distance moved is skipped whole. When time advances, cellulae whose children move
//! or which spin are re-evaluated (their ancestors are visited to reach them). The full pass evaluates
//! every instanced cellula with the same functions, in linear sweeps instead of the walk; an update
//! computes exactly what a full pass would (tested bit for bit on random worlds).
//!
//! **Layout.** Everything per cellula is a flat array indexed by id (structure of arrays); the tree's
//! geometry is read from a compact copy ([`Geometry`]) refreshed when the tree's revision changes.

use glam::DVec3;

use super::GenerationError;
use super::budget::Hysteresis;
use super::cost::{Content, CostVector};
use super::geometry::Geometry;
use crate::cellula::{CellulaId, CellulaTree, UltranautPath};

/// "No level": the cellula generates nothing of its own.
pub const NO_LEVEL: u8 = u8::MAX;

/// What one pass touched.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PassStats {
    /// Cellulae whose children were re-scored in pass 1 (or re-sorted in pass 2).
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
    /// Every cellula's levels' thresholds and costs, flat, at `level_start[i]..level_start[i + 1]`
    /// (split so that scoring reads only thresholds).
    pub(super) level_ms: Vec<f64>,
    pub(super) level_cost: Vec<CostVector>,
    pub(super) geo: Geometry,
    /// `importance · radius`.
    pub(super) weight: Vec<f64>,
    /// What scoring a child reads, packed in one cache line per cellula (see [`Hot`]).
    hot: Vec<Hot>,
    /// Per cellula `i`, at `level_start[i] + i ..= level_start[i + 1] + i`: the effective distances
    /// `weight / min_score` of its instancing threshold and of each level's (infinite for a zero
    /// threshold).
    thresh: Vec<f64>,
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
    pub(super) visit_pos: Vec<DVec3>,
    /// The pass that last set `visit_pos` (it is the ultranaut's current position when equal to
    /// `pass_no`).
    pub(super) visit_stamp: Vec<u32>,
    own_slack: Vec<f64>,
    pub(super) sub_slack: Vec<f64>,
    moved: Vec<f64>,
    pub(super) last_t: f64,
    pub(super) pass_no: u32,
    /// The ultranaut's path and its positions in the path's frames, as of the last pass 1.
    pub(super) path: Vec<CellulaId>,
    pub(super) path_pos: Vec<DVec3>,
    // Priority-order state (see `order.rs`).
    pub(super) order_pos: Vec<DVec3>,
    pub(super) order_slack: Vec<f64>,
    pub(super) order_stamp: Vec<u32>,
    /// Whether the last allocation of the cellula depended on its children's order.
    pub(super) rationed: Vec<bool>,
    // Pass-2 state.
    pub(super) received: Vec<CostVector>,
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
    pub(super) scratch: Vec<Scored>,
    pub(super) ids: Vec<u32>,
    stack: Vec<Step>,
}

/// What scoring a cellula as a child reads, packed so that one cache line holds it: its centre and
/// enclosing radius (from the geometry copy), weight, instancing threshold, where its threshold
/// distances and level thresholds start, and whether its frame is animated.
#[derive(Debug, Clone, Copy)]
struct Hot {
    centre: DVec3,
    radius: f64,
    weight: f64,
    min_score: f64,
    /// Index of its instancing threshold distance in `thresh` (its level thresholds follow).
    thresh_start: u32,
    /// Index of its first level in `level_ms`.
    level_start: u32,
    levels: u8,
    animated: bool,
}

/// A child's score at one ultranaut position.
#[derive(Debug, Clone, Copy)]
pub(super) struct Scored {
    pub score: f64,
    pub weight: f64,
    pub dist: f64,
    pub id: u32,
}

/// One step of the depth-first walk: entering cellula `id` at its position with its depth, or
/// leaving it.
#[derive(Debug, Clone, Copy)]
enum Step {
    Enter(u32, DVec3, u32),
    Exit(u32),
}

pub(super) const NONE: u32 = u32::MAX;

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
        for (id, c) in tree.iter() {
            child_start.push(order.len() as u32);
            for &k in c.children() {
                parent[k.index()] = id.0;
                order.push(k.0);
            }
        }
        child_start.push(order.len() as u32);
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
        let mut g = Generator {
            n,
            parent,
            child_start,
            order,
            order_len: vec![0; n],
            importance: content.iter().map(|c| c.importance).collect(),
            min_score: content.iter().map(|c| c.min_score).collect(),
            level_start,
            level_ms: levels.iter().map(|l| l.min_score).collect(),
            level_cost: levels.iter().map(|l| l.cost).collect(),
            geo: Geometry::of(tree),
            weight: Vec::new(),
            hot: Vec::new(),
            thresh: Vec::new(),
            anim_here: Vec::new(),
            anim_below: Vec::new(),
            instanced: vec![false; n],
            desired: vec![NO_LEVEL; n],
            need: vec![CostVector::ZERO; n],
            valid: vec![false; n],
            eval_pos: vec![DVec3::ZERO; n],
            visit_pos: vec![DVec3::ZERO; n],
            visit_stamp: vec![0; n],
            own_slack: vec![0.0; n],
            sub_slack: vec![0.0; n],
            moved: vec![0.0; n],
            last_t: f64::NAN,
            pass_no: 0,
            path: Vec::new(),
            path_pos: Vec::new(),
            order_pos: vec![DVec3::ZERO; n],
            order_slack: vec![0.0; n],
            order_stamp: vec![0; n],
            rationed: vec![false; n],
            received: vec![CostVector::ZERO; n],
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
            ids: Vec::new(),
            stack: Vec::new(),
        };
        g.derive_from_geometry();
        Ok(g)
    }

    /// Recomputes what depends on the geometry copy: weights, threshold distances, animation flags.
    fn derive_from_geometry(&mut self) {
        let n = self.n;
        self.weight = (0..n)
            .map(|i| self.importance[i] * self.geo.radius[i])
            .collect();
        self.thresh.clear();
        let dist = |w: f64, ms: f64| if ms > 0.0 { w / ms } else { f64::INFINITY };
        for i in 0..n {
            let w = self.weight[i];
            self.thresh.push(dist(w, self.min_score[i]));
            let (a, b) = (
                self.level_start[i] as usize,
                self.level_start[i + 1] as usize,
            );
            for &ms in &self.level_ms[a..b] {
                self.thresh.push(dist(w, ms));
            }
        }
        self.hot = (0..n)
            .map(|i| Hot {
                centre: self.geo.centre[i],
                radius: self.geo.radius[i],
                weight: self.weight[i],
                min_score: self.min_score[i],
                thresh_start: self.level_start[i] + i as u32,
                level_start: self.level_start[i],
                levels: (self.level_start[i + 1] - self.level_start[i]) as u8,
                animated: self.geo.kind[i] == super::geometry::FrameKind::Animated,
            })
            .collect();
        let mut here = vec![false; n];
        for k in 1..n {
            if self.geo.moving[k] {
                here[self.parent[k] as usize] = true;
            }
        }
        for (i, h) in here.iter_mut().enumerate() {
            if self.geo.spinning[i] {
                *h = true;
            }
        }
        let mut below = here.clone();
        for i in (1..n).rev() {
            if below[i] {
                below[self.parent[i] as usize] = true;
            }
        }
        self.anim_here = here;
        self.anim_below = below;
    }

    /// Takes the cellulae that only moved or changed radius since the geometry's revision
    /// ([`CellulaTree::changes_since`]) into the geometry and what is derived from it, and marks
    /// them and their ancestors for re-evaluation, so that the next walk re-scores what a move
    /// changed and no more; false (nothing done) where the tree changed otherwise, or a cellula's
    /// kind of frame or motion changed with it.
    fn patch_geometry(&mut self, tree: &CellulaTree) -> bool {
        let Some(changes) = tree.changes_since(self.geo.revision) else {
            return false;
        };
        let mut ids: Vec<CellulaId> = changes.collect();
        ids.sort_unstable_by_key(|c| c.0);
        ids.dedup();
        let fresh: Vec<(usize, Geometry)> = ids
            .iter()
            .map(|&c| (c.index(), Geometry::of_one(tree, c)))
            .collect();
        if fresh.iter().any(|(i, g)| {
            *i >= self.n
                || g.kind[0] != self.geo.kind[*i]
                || g.moving[0] != self.geo.moving[*i]
                || g.spinning[0] != self.geo.spinning[*i]
        }) {
            return false;
        }
        for (i, g) in fresh {
            self.geo.centre[i] = g.centre[0];
            self.geo.radius[i] = g.radius[0];
            self.geo.rot_inv[i] = g.rot_inv[0];
            let w = self.importance[i] * self.geo.radius[i];
            self.weight[i] = w;
            let dist = |ms: f64| if ms > 0.0 { w / ms } else { f64::INFINITY };
            let at = self.level_start[i] as usize + i;
            self.thresh[at] = dist(self.min_score[i]);
            let (a, b) = (
                self.level_start[i] as usize,
                self.level_start[i + 1] as usize,
            );
            for (k, j) in (a..b).enumerate() {
                self.thresh[at + 1 + k] = dist(self.level_ms[j]);
            }
            let h = &mut self.hot[i];
            h.centre = self.geo.centre[i];
            h.radius = self.geo.radius[i];
            h.weight = w;
            // It and its ancestors are evaluated again (their scores and their children's changed).
            let mut k = i;
            loop {
                self.valid[k] = false;
                if k == 0 {
                    break;
                }
                k = self.parent[k] as usize;
            }
        }
        self.geo.revision = tree.revision();
        true
    }

    /// How many levels cellula `i` has.
    pub(super) fn level_count(&self, i: usize) -> usize {
        (self.level_start[i + 1] - self.level_start[i]) as usize
    }

    /// The cost of `level` of cellula `i` (zero for [`NO_LEVEL`]).
    pub(super) fn cost_of(&self, i: usize, level: u8) -> CostVector {
        if level == NO_LEVEL {
            CostVector::ZERO
        } else {
            self.level_cost[self.level_start[i] as usize + usize::from(level)]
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
        let mut stack = std::mem::take(&mut self.ids);
        stack.clear();
        stack.push(i as u32);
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
            self.rationed[c] = false;
            self.received[c] = CostVector::ZERO;
            self.level[c] = NO_LEVEL;
            self.pending_count[c] = 0;
            self.pending_target[c] = NO_LEVEL;
            self.dirty[c] = false;
            self.dirty_below[c] = false;
        }
        self.ids = stack;
    }

    fn wanted_level(&self, i: usize, score: f64) -> u8 {
        let h = &self.hot[i];
        let a = h.level_start as usize;
        let ms = &self.level_ms[a..a + usize::from(h.levels)];
        let n = ms.partition_point(|&m| m <= score);
        if n == 0 { NO_LEVEL } else { (n - 1) as u8 }
    }

    /// Distance (in the effective distance `max(d, r)`) to the nearest threshold of cellula `i`.
    #[inline]
    fn threshold_slack(&self, i: usize, dist: f64) -> f64 {
        let h = &self.hot[i];
        let a = h.thresh_start as usize;
        self.thresh[a..a + usize::from(h.levels) + 1]
            .iter()
            .fold(f64::INFINITY, |s, &t| s.min((dist - t).abs()))
    }

    /// Child `k`'s score with the ultranaut at `v` in its parent's frame.
    #[inline]
    pub(super) fn score(
        &self,
        tree: &CellulaTree,
        t: f64,
        k: u32,
        v: DVec3,
    ) -> Result<Scored, GenerationError> {
        let ki = k as usize;
        let h = &self.hot[ki];
        let centre = if h.animated {
            tree.node(CellulaId(k)).centre(t)
        } else {
            h.centre
        };
        let r = h.radius;
        let d = (v - centre).length();
        if !d.is_finite() {
            return Err(GenerationError::NonFinitePosition(CellulaId(k)));
        }
        let dist = d.max(r);
        let weight = h.weight;
        let score = if weight > 0.0 { weight / dist } else { 0.0 };
        Ok(Scored {
            score,
            weight,
            dist,
            id: k,
        })
    }

    /// Pass 1. `force` re-evaluates everything (the full pass).
    pub(super) fn pass1(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        viewer: &UltranautPath,
        mut force: bool,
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
        if tree.revision() != self.geo.revision && !self.patch_geometry(tree) {
            self.geo = Geometry::of(tree);
            self.derive_from_geometry();
            force = true;
        }
        let path_pos = viewer.positions(tree, t)?;
        self.path.clear();
        self.path.extend_from_slice(viewer.cellulae());
        let t_changed = t.to_bits() != self.last_t.to_bits();
        self.last_t = t;
        self.pass_no = self.pass_no.wrapping_add(1);

        // The root's own wanted level.
        let root = tree.root().index();
        let rr = self.geo.radius[root];
        let rw = self.weight[root];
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

        let result = if force {
            self.sweep(tree, t, &path_pos, stats)
        } else {
            let mut stack = std::mem::take(&mut self.stack);
            stack.clear();
            stack.push(Step::Enter(root as u32, path_pos[0], 0));
            let r = self.walk(tree, t, &path_pos, t_changed, &mut stack, stats);
            self.stack = stack;
            r
        };
        self.path_pos = path_pos;
        stats.instanced = self.instanced_count;
        result
    }

    /// The forced pass 1 as two linear sweeps over the arrays: evaluation in id order (parents have
    /// smaller ids than their children, so each cellula's parent is done first), then needs and slack
    /// in reverse id order. It computes exactly what [`Self::walk`] computes with every check forced,
    /// but streams through memory instead of following the tree.
    fn sweep(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        path_pos: &[DVec3],
        stats: &mut PassStats,
    ) -> Result<(), GenerationError> {
        for ci in 0..self.n {
            if !self.instanced[ci] {
                continue;
            }
            let v = match self.path.iter().position(|p| p.index() == ci) {
                Some(d) => path_pos[d],
                None => {
                    let p = self.parent[ci] as usize;
                    self.geo.to_child(tree, t, ci, self.visit_pos[p])
                }
            };
            stats.visited += 1;
            stats.evaluated += 1;
            self.moved[ci] = 0.0;
            self.visit_pos[ci] = v;
            self.visit_stamp[ci] = self.pass_no;
            self.eval_pos[ci] = v;
            self.valid[ci] = true;
            self.evaluate(tree, t, ci, v)?;
        }
        for ci in (0..self.n).rev() {
            if self.instanced[ci] {
                self.exit(ci);
            }
        }
        Ok(())
    }

    /// Pass 1 as an update: a depth-first walk that skips subtrees whose slack covers the move.
    fn walk(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        path_pos: &[DVec3],
        t_changed: bool,
        stack: &mut Vec<Step>,
        stats: &mut PassStats,
    ) -> Result<(), GenerationError> {
        while let Some(frame) = stack.pop() {
            match frame {
                Step::Enter(c, v, depth) => {
                    let ci = c as usize;
                    let eval_moved = (v - self.eval_pos[ci]).length();
                    let visit_moved = (v - self.visit_pos[ci]).length();
                    let reeval = !self.valid[ci]
                        || (t_changed && self.anim_here[ci])
                        || eval_moved >= self.own_slack[ci]
                        || (self.rationed[ci]
                            && (v - self.order_pos[ci]).length() >= self.order_slack[ci]);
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
                    self.visit_stamp[ci] = self.pass_no;
                    if reeval {
                        stats.evaluated += 1;
                        self.eval_pos[ci] = v;
                        self.valid[ci] = true;
                        self.evaluate(tree, t, ci, v)?;
                    }
                    stack.push(Step::Exit(c));
                    let next = depth as usize + 1;
                    let on_path = self.path.get(next).map(|p| p.0);
                    let s = self.child_start[ci] as usize;
                    for j in (s..s + self.order_len[ci] as usize).rev() {
                        let k = self.order[j];
                        let vk = if on_path == Some(k) {
                            path_pos[next]
                        } else {
                            self.geo.to_child(tree, t, k as usize, v)
                        };
                        stack.push(Step::Enter(k, vk, depth + 1));
                    }
                }
                Step::Exit(c) => self.exit(c as usize),
            }
        }
        Ok(())
    }

    /// After a cellula's subtree: its need and its subtree's slack.
    fn exit(&mut self, ci: usize) {
        let v = self.visit_pos[ci];
        let mut sub = self.own_slack[ci] - (v - self.eval_pos[ci]).length();
        if self.rationed[ci] {
            sub = sub.min(self.order_slack[ci] - (v - self.order_pos[ci]).length());
        }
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

    /// Re-scores the children of `ci` with the ultranaut at `v` in its frame.
    fn evaluate(
        &mut self,
        tree: &CellulaTree,
        t: f64,
        ci: usize,
        v: DVec3,
    ) -> Result<(), GenerationError> {
        let mut scratch = std::mem::take(&mut self.scratch);
        scratch.clear();
        let s = self.child_start[ci] as usize;
        let e = self.child_start[ci + 1] as usize;
        let mut slack = f64::INFINITY;
        let mut changed = false;
        for j in s..e {
            let k = self.order[j];
            let ki = k as usize;
            let sc = match self.score(tree, t, k, v) {
                Ok(sc) => sc,
                Err(err) => {
                    self.scratch = scratch;
                    return Err(err);
                }
            };
            slack = slack.min(self.threshold_slack(ki, sc.dist));
            let inst = sc.weight > 0.0 && sc.score >= self.hot[ki].min_score;
            if inst {
                let want = self.wanted_level(ki, sc.score);
                scratch.push(sc);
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
        // A margin for rounding, so skipping is never less conservative than re-evaluating.
        self.own_slack[ci] = slack - 1e-9 * (1.0 + v.length());
        let reordered = self.store_order(ci, v, &mut scratch, changed);
        self.scratch = scratch;
        if changed || (reordered && self.rationed[ci]) {
            self.mark(ci);
        }
        Ok(())
    }
}
