//! The generator's compact copy of the tree's geometry: what pass 1 reads for every child it scores,
//! laid out as flat arrays (32 bytes per cellula on the hot path) instead of the tree's full
//! [`Cellula`](crate::cellula::Cellula) records, so that a pass over 10^6 cellulae streams through
//! memory instead of chasing it.
//!
//! Fixed frames are answered from the copy; animated ones (moving or spinning) ask the tree, at the
//! pass's simulation time. The copy is refreshed whenever [`CellulaTree::revision`] changes, so it
//! never disagrees with the tree: both paths compute exactly what
//! [`Cellula::from_parent`](crate::cellula::Cellula::from_parent) computes.

use glam::{DQuat, DVec3};

use crate::cellula::{CellulaId, CellulaTree};

/// How a cellula's frame relates to its parent's.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum FrameKind {
    /// At rest, axes aligned with the parent's.
    Translated,
    /// At rest, axes turned.
    Rotated,
    /// Moving or spinning: evaluated by the tree at the pass's time.
    Animated,
}

/// Centres and radii of every cellula, as of one tree revision.
#[derive(Debug, Clone)]
pub(super) struct Geometry {
    pub revision: u64,
    /// Centre in the parent's frame (meaningful for fixed frames).
    pub centre: Vec<DVec3>,
    /// Enclosing radius.
    pub radius: Vec<f64>,
    /// Inverse orientation (meaningful for [`FrameKind::Rotated`]).
    pub rot_inv: Vec<DQuat>,
    pub kind: Vec<FrameKind>,
    /// Its centre moves in its parent's frame.
    pub moving: Vec<bool>,
    /// Its axes turn.
    pub spinning: Vec<bool>,
}

impl Geometry {
    pub fn of(tree: &CellulaTree) -> Geometry {
        Self::of_cellulae(tree, tree.len(), tree.iter().map(|(_, c)| c))
    }

    /// The geometry of cellula `id` alone (arrays of one).
    pub fn of_one(tree: &CellulaTree, id: CellulaId) -> Geometry {
        Self::of_cellulae(tree, 1, std::iter::once(tree.node(id)))
    }

    fn of_cellulae<'a>(
        tree: &CellulaTree,
        n: usize,
        cellulae: impl Iterator<Item = &'a crate::cellula::Cellula>,
    ) -> Geometry {
        let mut g = Geometry {
            revision: tree.revision(),
            centre: Vec::with_capacity(n),
            radius: Vec::with_capacity(n),
            rot_inv: Vec::with_capacity(n),
            kind: Vec::with_capacity(n),
            moving: Vec::with_capacity(n),
            spinning: Vec::with_capacity(n),
        };
        for c in cellulae {
            let kind = if c.is_animated() {
                FrameKind::Animated
            } else if c.orientation(0.0) == DQuat::IDENTITY {
                FrameKind::Translated
            } else {
                FrameKind::Rotated
            };
            g.centre.push(c.centre(0.0));
            g.radius.push(c.radius());
            g.rot_inv.push(c.orientation(0.0).inverse());
            g.kind.push(kind);
            g.moving.push(c.motion().is_moving());
            g.spinning.push(c.spin().is_some());
        }
        g
    }

    /// Maps `p` from the parent's frame into cellula `k`'s at time `t`.
    #[inline]
    pub fn to_child(&self, tree: &CellulaTree, t: f64, k: usize, p: DVec3) -> DVec3 {
        match self.kind[k] {
            FrameKind::Translated => p - self.centre[k],
            FrameKind::Rotated => self.rot_inv[k] * (p - self.centre[k]),
            FrameKind::Animated => tree.node(CellulaId(k as u32)).from_parent(t, p),
        }
    }
}
