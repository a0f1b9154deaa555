//! The cellula tree: an arena of frames addressed by [`CellulaId`], each with its motion relative to its
//! parent, orientation, enclosing radius and time periods (seed C1–C3).
//!
//! Ids are indices into the arena and stay valid for the tree's lifetime (cellulae are never removed;
//! a world that drops content changes a cellula's period tag instead). The root is id 0.

use glam::{DAffine3, DQuat, DVec3};

use super::CellulaError;
use super::motion::{Motion, Spin};

/// Index of a cellula in its [`CellulaTree`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct CellulaId(pub u32);

impl CellulaId {
    pub const ROOT: CellulaId = CellulaId(0);

    pub fn index(self) -> usize {
        self.0 as usize
    }
}

impl std::fmt::Display for CellulaId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "#{}", self.0)
    }
}

/// What a cellula holds during one time period: an opaque tag (e.g. a tabula serial or an era number).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct ContentTag(pub u64);

/// What describes a new cellula.
#[derive(Debug, Clone, PartialEq)]
pub struct CellulaSpec {
    pub name: String,
    pub motion: Motion,
    /// Base orientation of the cellula's axes in its parent's frame.
    pub orientation: DQuat,
    pub spin: Option<Spin>,
    /// Radius of the cellula's own content (metres); the enclosing radius also covers the children.
    pub own_radius: f64,
}

impl CellulaSpec {
    /// A cellula at rest at `position`, axes aligned with its parent's, of `own_radius`.
    pub fn fixed(name: &str, position: DVec3, own_radius: f64) -> CellulaSpec {
        CellulaSpec {
            name: name.to_string(),
            motion: Motion::Fixed { position },
            orientation: DQuat::IDENTITY,
            spin: None,
            own_radius,
        }
    }
}

/// One cellula of the arena.
#[derive(Debug, Clone)]
pub struct Cellula {
    pub name: String,
    parent: Option<CellulaId>,
    children: Vec<CellulaId>,
    depth: u32,
    motion: Motion,
    orientation: DQuat,
    spin: Option<Spin>,
    own_radius: f64,
    radius: f64,
    /// Sorted by start time; content before the first start is `None`.
    periods: Vec<(f64, ContentTag)>,
}

impl Cellula {
    pub fn parent(&self) -> Option<CellulaId> {
        self.parent
    }
    pub fn children(&self) -> &[CellulaId] {
        &self.children
    }
    /// Number of edges from the root.
    pub fn depth(&self) -> u32 {
        self.depth
    }
    pub fn motion(&self) -> &Motion {
        &self.motion
    }
    pub fn spin(&self) -> Option<&Spin> {
        self.spin.as_ref()
    }
    pub fn own_radius(&self) -> f64 {
        self.own_radius
    }
    /// Radius enclosing the cellula's own content and all its children (as of the last radius update).
    pub fn radius(&self) -> f64 {
        self.radius
    }
    pub fn periods(&self) -> &[(f64, ContentTag)] {
        &self.periods
    }

    /// Centre in the parent's frame at time `t`.
    pub fn centre(&self, t: f64) -> DVec3 {
        self.motion.position(t)
    }

    /// Orientation in the parent's frame at time `t`.
    pub fn orientation(&self, t: f64) -> DQuat {
        match &self.spin {
            None => self.orientation,
            Some(s) => self.orientation * s.rotation(t),
        }
    }

    /// The transform from this cellula's frame to its parent's at time `t`.
    pub fn local_transform(&self, t: f64) -> DAffine3 {
        DAffine3::from_rotation_translation(self.orientation(t), self.centre(t))
    }

    /// Maps a point of the parent's frame into this cellula's frame at time `t`.
    pub fn from_parent(&self, t: f64, p: DVec3) -> DVec3 {
        self.orientation(t).inverse() * (p - self.centre(t))
    }

    /// Maps a point of this cellula's frame into its parent's frame at time `t`.
    pub fn to_parent(&self, t: f64, p: DVec3) -> DVec3 {
        self.orientation(t) * p + self.centre(t)
    }

    /// Whether the cellula's frame moves or turns relative to its parent.
    pub fn is_animated(&self) -> bool {
        self.motion.is_moving() || self.spin.is_some()
    }

    /// The content during the period containing `t`, `None` before the first period.
    pub fn content_at(&self, t: f64) -> Option<ContentTag> {
        let n = self.periods.partition_point(|(start, _)| *start <= t);
        n.checked_sub(1).map(|i| self.periods[i].1)
    }
}

/// Where a cellula's content changes between two times (seed C3: "which periods it differs in, and
/// where").
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodChange {
    pub cellula: CellulaId,
    /// Content at the earlier and the later time.
    pub before: Option<ContentTag>,
    pub after: Option<ContentTag>,
    /// Period starts crossed, in time order, with the content that starts there.
    pub boundaries: Vec<(f64, ContentTag)>,
    /// The cellula's centre in the query root's frame at the later time (path-relative).
    pub centre: DVec3,
    pub radius: f64,
}

/// The arena of cellulae.
#[derive(Debug, Clone)]
pub struct CellulaTree {
    nodes: Vec<Cellula>,
    /// Bumped by every change of shape or geometry (see [`CellulaTree::revision`]).
    revision: u64,
    /// Whether some enclosing radius may be out of date (a child added, an own radius set, a
    /// motion set, since the last [`CellulaTree::update_radii`]).
    radii_stale: bool,
    /// The cellulae whose motion or radius [`CellulaTree::move_cellula`] changed, each with the
    /// revision after the change; they hold every change since revision `log_from` (see
    /// [`CellulaTree::changes_since`]).
    log: std::collections::VecDeque<(u64, CellulaId)>,
    log_from: u64,
    /// Inside [`CellulaTree::move_cellula`]: its changes are logged, not forgotten.
    logging: bool,
}

/// How many changes [`CellulaTree::changes_since`] remembers.
const CHANGE_LOG: usize = 1 << 16;

fn check_spec(id: CellulaId, spec: &CellulaSpec) -> Result<(), CellulaError> {
    let bad = |what: &str| CellulaError::Invalid {
        cellula: id,
        name: spec.name.clone(),
        what: what.to_string(),
    };
    spec.motion.validate().map_err(bad)?;
    if let Some(s) = &spec.spin {
        s.validate().map_err(bad)?;
    }
    if !(spec.orientation.is_finite() && spec.orientation.length_squared() > 1e-12) {
        return Err(bad("orientation must be a finite non-zero quaternion"));
    }
    if !(spec.own_radius.is_finite() && spec.own_radius >= 0.0) {
        return Err(bad("own radius must be finite and >= 0"));
    }
    Ok(())
}

impl CellulaTree {
    /// A tree holding only the root.
    pub fn new(root: CellulaSpec) -> Result<CellulaTree, CellulaError> {
        check_spec(CellulaId::ROOT, &root)?;
        let mut tree = CellulaTree {
            nodes: Vec::new(),
            revision: 0,
            radii_stale: false,
            log: std::collections::VecDeque::new(),
            log_from: 0,
            logging: false,
        };
        tree.push(None, 0, root);
        Ok(tree)
    }

    fn push(&mut self, parent: Option<CellulaId>, depth: u32, spec: CellulaSpec) -> CellulaId {
        let id = CellulaId(self.nodes.len() as u32);
        self.nodes.push(Cellula {
            name: spec.name,
            parent,
            children: Vec::new(),
            depth,
            motion: spec.motion,
            orientation: spec.orientation.normalize(),
            spin: spec.spin,
            own_radius: spec.own_radius,
            radius: spec.own_radius,
            periods: Vec::new(),
        });
        id
    }

    /// Adds a child of `parent`. The parent's radius is not updated until [`Self::update_radii`] or
    /// [`Self::update_radius`].
    pub fn add_child(
        &mut self,
        parent: CellulaId,
        spec: CellulaSpec,
    ) -> Result<CellulaId, CellulaError> {
        let depth = self.get(parent)?.depth + 1;
        let next = CellulaId(u32::try_from(self.nodes.len()).map_err(|_| CellulaError::Full)?);
        if next.0 == u32::MAX {
            return Err(CellulaError::Full);
        }
        check_spec(next, &spec)?;
        let id = self.push(Some(parent), depth, spec);
        self.nodes[parent.index()].children.push(id);
        self.revision += 1;
        self.radii_stale = true;
        self.forget_changes();
        Ok(id)
    }

    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// A number that changes whenever a cellula is added, moves differently or changes radius (not
    /// when only time periods change), so that caches of the tree's geometry (the generator's) know
    /// when to refresh.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    pub fn root(&self) -> CellulaId {
        CellulaId::ROOT
    }

    pub fn get(&self, id: CellulaId) -> Result<&Cellula, CellulaError> {
        self.nodes
            .get(id.index())
            .ok_or(CellulaError::UnknownCellula(id))
    }

    /// The cellula `id`; panics on an id not from this tree (use [`Self::get`] for untrusted ids).
    pub fn node(&self, id: CellulaId) -> &Cellula {
        &self.nodes[id.index()]
    }

    /// All cellulae in id order (parents before children).
    pub fn iter(&self) -> impl Iterator<Item = (CellulaId, &Cellula)> {
        self.nodes
            .iter()
            .enumerate()
            .map(|(i, c)| (CellulaId(i as u32), c))
    }

    /// Replaces the motion of `id`.
    pub fn set_motion(&mut self, id: CellulaId, motion: Motion) -> Result<(), CellulaError> {
        let c = self.get(id)?;
        motion.validate().map_err(|what| CellulaError::Invalid {
            cellula: id,
            name: c.name.clone(),
            what: what.to_string(),
        })?;
        self.nodes[id.index()].motion = motion;
        self.revision += 1;
        self.radii_stale = true;
        self.forget_changes();
        Ok(())
    }

    /// Replaces the radius of `id`'s own content (finite, >= 0). Enclosing radii are not updated until
    /// [`Self::update_radii`].
    pub fn set_own_radius(&mut self, id: CellulaId, own_radius: f64) -> Result<(), CellulaError> {
        let c = self.get(id)?;
        if !(own_radius.is_finite() && own_radius >= 0.0) {
            return Err(CellulaError::Invalid {
                cellula: id,
                name: c.name.clone(),
                what: "own radius must be finite and >= 0".into(),
            });
        }
        self.nodes[id.index()].own_radius = own_radius;
        self.revision += 1;
        self.radii_stale = true;
        self.forget_changes();
        Ok(())
    }

    /// Sets the time periods of `id`: `(start_time, content)` pairs, sorted by strictly increasing
    /// start time, all finite.
    pub fn set_periods(
        &mut self,
        id: CellulaId,
        periods: Vec<(f64, ContentTag)>,
    ) -> Result<(), CellulaError> {
        let c = self.get(id)?;
        let bad = |what: &str| CellulaError::Invalid {
            cellula: id,
            name: c.name.clone(),
            what: what.to_string(),
        };
        if periods.iter().any(|(s, _)| !s.is_finite()) {
            return Err(bad("period start time is not finite"));
        }
        if periods.windows(2).any(|w| w[0].0 >= w[1].0) {
            return Err(bad("period start times must be strictly increasing"));
        }
        self.nodes[id.index()].periods = periods;
        Ok(())
    }

    /// Recomputes the enclosing radius of `id` from its own radius and its children's reach and radii
    /// (as of time `t`, which matters only for linear motion). Fails, naming the cellula, when the
    /// result is not finite.
    pub fn update_radius(&mut self, id: CellulaId, t: f64) -> Result<f64, CellulaError> {
        let c = self.get(id)?;
        if !t.is_finite() {
            return Err(CellulaError::NonFiniteTime(t));
        }
        let mut r = c.own_radius;
        for &k in &c.children {
            let child = &self.nodes[k.index()];
            r = r.max(child.motion.reach(t) + child.radius);
        }
        if !r.is_finite() {
            return Err(CellulaError::RadiusOverflow {
                cellula: id,
                name: c.name.clone(),
            });
        }
        if r.to_bits() != self.nodes[id.index()].radius.to_bits() {
            self.nodes[id.index()].radius = r;
            self.revision += 1;
            self.forget_changes();
        }
        Ok(r)
    }

    /// The log no longer holds every change: changes since now only (unless the change is being
    /// logged).
    fn forget_changes(&mut self) {
        if !self.logging {
            self.log.clear();
            self.log_from = self.revision;
        }
    }

    /// Logs that `id`'s motion or radius changed (the revision already bumped).
    fn log_change(&mut self, id: CellulaId) {
        if self.log.len() == CHANGE_LOG
            && let Some((r, _)) = self.log.pop_front()
        {
            self.log_from = r;
        }
        self.log.push_back((self.revision, id));
    }

    /// The cellulae whose motion or radius alone changed since revision `revision` (repeats
    /// included, no other change in between), or `None` when something else changed since (a
    /// child added, an own radius or motion set other than by [`Self::move_cellula`]) or the log
    /// no longer reaches back that far.
    pub fn changes_since(&self, revision: u64) -> Option<impl Iterator<Item = CellulaId> + '_> {
        (revision >= self.log_from && revision <= self.revision).then(|| {
            self.log
                .iter()
                .filter(move |(r, _)| *r > revision)
                .map(|&(_, id)| id)
        })
    }

    /// Recomputes every enclosing radius, leaves first.
    pub fn update_radii(&mut self, t: f64) -> Result<(), CellulaError> {
        // Children have larger ids than their parents, so reverse id order visits leaves first.
        for i in (0..self.nodes.len()).rev() {
            self.update_radius(CellulaId(i as u32), t)?;
        }
        self.radii_stale = false;
        Ok(())
    }

    /// Sets the motion of `id` and brings the enclosing radii up to date: only its ancestors' when
    /// every other radius was (up the chain, stopping where one does not change), else all of
    /// them. The radii come out the same, bit for bit, as `set_motion` then `update_radii` (a
    /// radius depends only on its own content and its children's), for a moved car's one chain
    /// instead of the whole city.
    pub fn move_cellula(
        &mut self,
        id: CellulaId,
        motion: Motion,
        t: f64,
    ) -> Result<(), CellulaError> {
        if self.radii_stale {
            self.set_motion(id, motion)?;
            return self.update_radii(t);
        }
        // A move and the radii it changes, logged instead of forgetting the log.
        self.logging = true;
        let moved = self.move_logged(id, motion, t);
        self.logging = false;
        moved
    }

    fn move_logged(&mut self, id: CellulaId, motion: Motion, t: f64) -> Result<(), CellulaError> {
        self.set_motion(id, motion)?;
        self.log_change(id);
        let mut cur = self.nodes[id.index()].parent;
        while let Some(p) = cur {
            let before = self.nodes[p.index()].radius;
            if self.update_radius(p, t)?.to_bits() == before.to_bits() {
                break;
            }
            self.log_change(p);
            cur = self.nodes[p.index()].parent;
        }
        self.radii_stale = false;
        Ok(())
    }

    /// The cellulae of the subtree under `top` (itself included) whose content differs between `t0`
    /// and `t1`: those with a period boundary in between. Each is reported with its centre in `top`'s
    /// frame at the later time, composed down the tree from `top` (never through the root).
    pub fn period_changes(
        &self,
        top: CellulaId,
        t0: f64,
        t1: f64,
    ) -> Result<Vec<PeriodChange>, CellulaError> {
        self.get(top)?;
        if !t0.is_finite() {
            return Err(CellulaError::NonFiniteTime(t0));
        }
        if !t1.is_finite() {
            return Err(CellulaError::NonFiniteTime(t1));
        }
        let (a, b) = if t0 <= t1 { (t0, t1) } else { (t1, t0) };
        let mut out = Vec::new();
        // (cellula, transform from its frame to top's frame at time b).
        let mut stack = vec![(top, DAffine3::IDENTITY)];
        while let Some((id, to_top)) = stack.pop() {
            let c = &self.nodes[id.index()];
            let lo = c.periods.partition_point(|(s, _)| *s <= a);
            let hi = c.periods.partition_point(|(s, _)| *s <= b);
            if hi > lo {
                out.push(PeriodChange {
                    cellula: id,
                    before: c.content_at(t0),
                    after: c.content_at(t1),
                    boundaries: c.periods[lo..hi].to_vec(),
                    centre: to_top.translation,
                    radius: c.radius,
                });
            }
            for &k in c.children.iter().rev() {
                let local = self.nodes[k.index()].local_transform(b);
                stack.push((k, to_top * local));
            }
        }
        out.sort_by_key(|p| p.cellula);
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn same_radii(a: &CellulaTree, b: &CellulaTree, what: &str) {
        for i in 0..a.len() {
            let c = CellulaId(i as u32);
            assert_eq!(
                a.node(c).radius.to_bits(),
                b.node(c).radius.to_bits(),
                "{what}: cellula {i}"
            );
        }
    }

    /// Moving cellulae one at a time updates the same radii, bit for bit, as recomputing them all.
    #[test]
    fn a_move_updates_the_radii_as_a_full_update_does() {
        let mut tree =
            CellulaTree::new(CellulaSpec::fixed("root", DVec3::ZERO, 1.0)).expect("root");
        let mut s = 0x9e37_79b9_u64;
        let mut next = move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        for i in 1..400u32 {
            let parent = CellulaId((next() * f64::from(i)) as u32);
            let at = DVec3::new(next() * 100.0, next() * 100.0, 0.0);
            let spec = CellulaSpec::fixed(&format!("c{i}"), at, next() * 5.0);
            tree.add_child(parent, spec).expect("child");
        }
        tree.update_radii(0.0).expect("radii");
        let mut full = tree.clone();
        let mut shrank = false;
        for k in 0..500 {
            let id = CellulaId(1 + (next() * 398.0) as u32);
            // Mostly nearby, now and then far out and back (radii grow and shrink).
            let r = if k % 50 == 0 { 5000.0 } else { 100.0 };
            let motion = Motion::Fixed {
                position: DVec3::new(next() * r, next() * r, next() * 10.0),
            };
            let before = tree.node(CellulaId::ROOT).radius;
            tree.move_cellula(id, motion, 0.0).expect("move");
            shrank |= tree.node(CellulaId::ROOT).radius < before;
            full.set_motion(id, motion).expect("motion");
            full.update_radii(0.0).expect("radii");
            same_radii(&tree, &full, &format!("move {k} of cellula {}", id.0));
        }
        assert!(shrank, "some move shrank the root's radius");
        // The log holds the moves and the radii they changed; anything else forgets it.
        let before = tree.revision();
        let motion = Motion::Fixed {
            position: DVec3::splat(2.0),
        };
        tree.move_cellula(CellulaId(150), motion, 0.0)
            .expect("move");
        let logged: Vec<CellulaId> = tree.changes_since(before).expect("logged").collect();
        assert_eq!(logged.first(), Some(&CellulaId(150)));
        assert!(
            logged[1..].iter().all(|&c| c.0 < 150),
            "then ancestors: {logged:?}"
        );
        assert!(
            tree.changes_since(tree.revision())
                .expect("now")
                .next()
                .is_none()
        );
        tree.set_own_radius(CellulaId(150), 3.0).expect("radius");
        assert!(
            tree.changes_since(before).is_none(),
            "an own radius set is not logged"
        );
        full.set_motion(CellulaId(150), motion).expect("motion");
        full.update_radii(0.0).expect("radii");
        full.set_own_radius(CellulaId(150), 3.0).expect("radius");
        // A child added since the last update: the next move updates everything.
        tree.add_child(
            CellulaId(3),
            CellulaSpec::fixed("late", DVec3::new(9e3, 0.0, 0.0), 1.0),
        )
        .expect("child");
        full.add_child(
            CellulaId(3),
            CellulaSpec::fixed("late", DVec3::new(9e3, 0.0, 0.0), 1.0),
        )
        .expect("child");
        let motion = Motion::Fixed {
            position: DVec3::ONE,
        };
        tree.move_cellula(CellulaId(200), motion, 0.0)
            .expect("move");
        full.set_motion(CellulaId(200), motion).expect("motion");
        full.update_radii(0.0).expect("radii");
        same_radii(&tree, &full, "after a child was added");
    }
}
