//! Two-pass generation driven by the Nucleus: the cellula tree of the live tabula instances, the
//! content they declare, the ultranaut from the camera, and the budget adapted from the time base's
//! statistics.
//!
//! - **Cellulae.** Every tabula instance has a cellula in a [`CellulaTree`], placed relative to its
//!   parent instance's. Cellula frames here keep the root's axes: a child's centre is its origin
//!   relative to its parent's, composed in f64 from the instancing transforms (rotation and scale act
//!   on the content inside a frame, not on the frame), so nothing is ever expressed in absolute root
//!   coordinates.
//! - **Content.** A tabula declares in `_new_` its own radius, importance and threshold
//!   (`ALI_CellulaContent`) and its detail levels with their costs (`ALI_CellulaLevel`). One that
//!   declares nothing is a grouping frame: importance 1, threshold 0, no levels of its own.
//! - **The ultranaut** is the camera: the instance that last set one, and the eye in its cellula's
//!   frame, as an [`UltranautPath`] (seed C5). With no camera nothing is generated.
//! - **Budget.** The machine's maximum resource vector (from [`MachineProbe`], or fixed by
//!   [`crate::NucleusLimits`]) scaled by the time base's [`BudgetController`], which reads each
//!   period's Ermes `Stats` (see [`crate::timebase`] for the strategy).
//! - **Each tick** the generator updates incrementally (rebuilt with a full pass when instances or
//!   content were added); every instance with levels whose affordable level changed is reported, and
//!   the Nucleus calls its `_detail_(level)` (−1: nothing) — event–action: a cellula whose level holds
//!   runs no code.

use ermes::FrameStats;
use glam::DVec3;

use crate::ali::HostState;
use crate::cellula::{CellulaError, CellulaId, CellulaSpec, CellulaTree, UltranautPath};
use crate::cellula_frame::CellulaFrame;
use crate::generation::{Content, CostVector, GenerationError, Generator, Hysteresis};
use crate::timebase::BudgetController;

/// The Nucleus' generation state.
#[derive(Debug)]
pub struct Detail {
    tree: Option<CellulaTree>,
    /// The cellula of each instance, by instance index.
    cellula: Vec<CellulaId>,
    /// The world frame of each instance's cellula (for placing its children).
    frames: Vec<CellulaFrame>,
    content: Vec<Content>,
    generator: Option<Generator>,
    base_budget: CostVector,
    controller: BudgetController,
    period_s: f64,
    /// The level last reported to each instance: `None` before the first report.
    reported: Vec<Option<i32>>,
    last_budget: CostVector,
    /// Every period boundary (start time, instance), sorted by time.
    boundaries: Vec<(f64, usize)>,
}

fn grouping() -> Content {
    Content {
        importance: 1.0,
        min_score: 0.0,
        levels: Vec::new(),
    }
}

impl Detail {
    pub fn new(base_budget: CostVector, period_s: f64) -> Detail {
        Detail {
            tree: None,
            cellula: Vec::new(),
            frames: Vec::new(),
            content: Vec::new(),
            generator: None,
            base_budget,
            controller: BudgetController::default(),
            period_s,
            reported: Vec::new(),
            last_budget: base_budget,
            boundaries: Vec::new(),
        }
    }

    /// Adds the cellula of instance `instance` (the next index), child of instance `parent` (`None`
    /// for the root), with `frame` its world frame and `offset` its origin relative to its parent's
    /// in the root's axes (the instancing translation through the parent frame's linear part: never
    /// a difference of root coordinates, which far from the root would lose the offset).
    pub fn add(
        &mut self,
        parent: Option<usize>,
        (frame, offset): (CellulaFrame, [f64; 3]),
        name: &str,
    ) -> Result<(), CellulaError> {
        let id = match (
            &mut self.tree,
            parent.and_then(|p| self.cellula.get(p).copied()),
        ) {
            (Some(tree), Some(pc)) => {
                let at = DVec3::from_array(offset);
                tree.add_child(pc, CellulaSpec::fixed(name, at, 0.0))?
            }
            (tree, _) => {
                if tree.is_some() {
                    // A second root cannot happen: every instance but the first has a parent.
                    return Err(CellulaError::UnknownCellula(CellulaId(u32::MAX)));
                }
                *tree = Some(CellulaTree::new(CellulaSpec::fixed(
                    name,
                    DVec3::ZERO,
                    0.0,
                ))?);
                CellulaId::ROOT
            }
        };
        self.cellula.push(id);
        self.frames.push(frame);
        self.content.push(grouping());
        self.reported.push(None);
        self.generator = None;
        Ok(())
    }

    /// Sets the motion of instance `i`'s cellula relative to its parent's (an orbit); the parent's
    /// frame must keep the root's axes and scale, since cellula frames here do.
    pub fn set_motion(
        &mut self,
        i: usize,
        motion: crate::cellula::Motion,
    ) -> Result<(), CellulaError> {
        let (Some(tree), Some(&id)) = (&mut self.tree, self.cellula.get(i)) else {
            return Ok(());
        };
        let parent = tree.node(id).parent();
        if let Some(p) = parent
            && self.frames[p.index()].vector([1.0, 2.0, 3.0]) != [1.0, 2.0, 3.0]
        {
            return Err(CellulaError::Invalid {
                cellula: id,
                name: tree.node(id).name.clone(),
                what: "an orbiting cellula's parent must be neither rotated nor scaled".into(),
            });
        }
        tree.move_cellula(id, motion, 0.0)
    }

    /// Adds a time period to instance `i`'s cellula: from `start` its content is `tag`. Starts must
    /// increase per cellula (checked by the tree).
    pub fn add_period(&mut self, i: usize, start: f64, tag: u32) -> Result<(), CellulaError> {
        let (Some(tree), Some(&id)) = (&mut self.tree, self.cellula.get(i)) else {
            return Ok(());
        };
        let mut periods = tree.node(id).periods().to_vec();
        periods.push((start, crate::cellula::ContentTag(u64::from(tag))));
        tree.set_periods(id, periods)?;
        let at = self.boundaries.partition_point(|&(s, _)| s <= start);
        self.boundaries.insert(at, (start, i));
        Ok(())
    }

    /// The instances whose content changed between times `t0` and `t1` (either order), each once
    /// in instance order, with the tag current at `t1` (0 before the first period).
    pub fn period_changes(&self, t0: f64, t1: f64) -> Vec<(usize, u32)> {
        let (a, b) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
        let lo = self.boundaries.partition_point(|&(s, _)| s <= a);
        let hi = self.boundaries.partition_point(|&(s, _)| s <= b);
        let mut who: Vec<usize> = self.boundaries[lo..hi].iter().map(|&(_, i)| i).collect();
        who.sort_unstable();
        who.dedup();
        let Some(tree) = &self.tree else {
            return Vec::new();
        };
        who.into_iter()
            .filter_map(|i| {
                let id = *self.cellula.get(i)?;
                let tag = tree.node(id).content_at(t1).map_or(0, |c| c.0 as u32);
                Some((i, tag))
            })
            .collect()
    }

    /// Records instance `i`'s current world frame (after its cellula moved).
    pub fn set_frame(&mut self, i: usize, frame: CellulaFrame) {
        if let Some(f) = self.frames.get_mut(i) {
            *f = frame;
        }
    }

    /// Adapts the budget scale to one period's statistics (an Ermes `Stats` message).
    pub fn observe(&mut self, stats: &FrameStats) {
        self.controller.update(stats, self.period_s);
    }

    /// The budget the next pass distributes.
    pub fn budget(&self) -> CostVector {
        let s = self.controller.scale();
        let mut b = self.base_budget;
        for v in &mut b.0 {
            *v = (*v as f64 * s).floor() as u64;
        }
        b
    }

    /// The budget scale in `[min_scale, 1]`.
    pub fn scale(&self) -> f64 {
        self.controller.scale()
    }

    /// The budget of the last pass and what was spent of it.
    pub fn spent(&self) -> (CostVector, CostVector) {
        let spent = self
            .generator
            .as_ref()
            .map(Generator::total_spent)
            .unwrap_or_default();
        (self.last_budget, spent)
    }

    /// The level instance `i` generates, if it has levels (`-1`: nothing).
    pub fn level_of(&self, i: usize) -> Option<i32> {
        self.reported.get(i).copied().flatten()
    }

    /// Runs generation at simulation time `t`; returns `(instance, level)` for each instance with
    /// levels whose level changed (or was never reported).
    pub fn run(
        &mut self,
        t: f64,
        state: &mut HostState,
    ) -> Result<Vec<(usize, i32)>, GenerationError> {
        let budget = self.budget();
        let Some(tree) = &mut self.tree else {
            return Ok(Vec::new());
        };
        if state.content_changed {
            state.content_changed = false;
            for (&i, c) in &state.content {
                if let Some(slot) = self.content.get_mut(i) {
                    *slot = c.clone();
                }
            }
            for (&i, &r) in &state.radius {
                if let Some(&id) = self.cellula.get(i) {
                    tree.set_own_radius(id, r)?;
                }
            }
            tree.update_radii(t)?;
            self.generator = None;
        }
        let Some((who, eye)) = state.ultranaut else {
            return Ok(Vec::new());
        };
        let Some(&leaf) = self.cellula.get(who) else {
            return Ok(Vec::new());
        };
        let off = self.frames[leaf.index()].vector(eye);
        let me = UltranautPath::to_leaf(tree, leaf, DVec3::from_array(off))?;
        self.last_budget = budget;
        let generator = match &mut self.generator {
            Some(g) => {
                g.set_budget(budget);
                // Levels change only where the second pass reallocates: an update that
                // reallocated nothing changed no level, and the instances need not be scanned.
                if g.update(tree, t, &me)?.allocated == 0 {
                    return Ok(Vec::new());
                }
                g
            }
            None => {
                let mut g = Generator::new(tree, &self.content, budget, Hysteresis::default())?;
                g.full(tree, t, &me)?;
                self.generator.insert(g)
            }
        };
        let mut changed = Vec::new();
        for (i, &id) in self.cellula.iter().enumerate() {
            if self.content[id.index()].levels.is_empty() {
                continue;
            }
            let level = generator.level(id).map_or(-1, i32::from);
            if self.reported[i] != Some(level) {
                self.reported[i] = Some(level);
                changed.push((i, level));
            }
        }
        Ok(changed)
    }
}
