//! Path-relative transforms (seed C5): the ultranaut's position is a path of cellulae from the root down
//! to the one it is in, plus a local offset; transforms between cellulae are composed along the tree
//! path through their lowest common ancestor, never through absolute root coordinates, and are cast to
//! f32 only at the very end, relative to the camera.
//!
//! Why: a galaxy is 1e21 m across, so a position in galactic coordinates has an f64 spacing of ~1e5 m
//! and an f32 spacing of ~1e14 m. Composing from the common ancestor down keeps every intermediate
//! number at the scale of the frames actually involved: a brick and a camera on the same planet meet in
//! the planet's frame, and the orbit never enters their relative transform.

use glam::{Affine3A, DAffine3, DVec3, Mat3, Vec3};

use super::CellulaError;
use super::tree::{CellulaId, CellulaTree};

/// The ultranaut's position: the cellulae from the root to the one it is in, and its offset (metres) in
/// that last cellula's frame.
#[derive(Debug, Clone, PartialEq)]
pub struct UltranautPath {
    cellulae: Vec<CellulaId>,
    offset: DVec3,
}

impl UltranautPath {
    /// The path from the root down to `leaf`, at `offset` in `leaf`'s frame.
    pub fn to_leaf(
        tree: &CellulaTree,
        leaf: CellulaId,
        offset: DVec3,
    ) -> Result<UltranautPath, CellulaError> {
        check_offset(leaf, offset)?;
        let mut cellulae = vec![leaf];
        let mut at = tree.get(leaf)?;
        while let Some(p) = at.parent() {
            cellulae.push(p);
            at = tree.node(p);
        }
        cellulae.reverse();
        Ok(UltranautPath { cellulae, offset })
    }

    /// A path given explicitly; every cellula must be the parent of the next, starting at the root.
    pub fn new(
        tree: &CellulaTree,
        cellulae: Vec<CellulaId>,
        offset: DVec3,
    ) -> Result<UltranautPath, CellulaError> {
        let Some(&leaf) = cellulae.last() else {
            return Err(CellulaError::BadPath("empty path".into()));
        };
        check_offset(leaf, offset)?;
        if cellulae[0] != tree.root() {
            return Err(CellulaError::BadPath(format!(
                "path starts at {}, not at the root",
                cellulae[0]
            )));
        }
        for w in cellulae.windows(2) {
            if tree.get(w[1])?.parent() != Some(w[0]) {
                return Err(CellulaError::BadPath(format!(
                    "{} is not a child of {}",
                    w[1], w[0]
                )));
            }
        }
        Ok(UltranautPath { cellulae, offset })
    }

    pub fn cellulae(&self) -> &[CellulaId] {
        &self.cellulae
    }

    /// The cellula the ultranaut is in.
    pub fn leaf(&self) -> CellulaId {
        self.cellulae[self.cellulae.len() - 1]
    }

    pub fn offset(&self) -> DVec3 {
        self.offset
    }

    /// Moves the ultranaut within its leaf cellula.
    pub fn set_offset(&mut self, offset: DVec3) -> Result<(), CellulaError> {
        check_offset(self.leaf(), offset)?;
        self.offset = offset;
        Ok(())
    }

    /// The ultranaut's position in the frame of each cellula of the path at time `t`, leaf first
    /// composed upwards (so each value is exact to the precision of its own frame's scale). Index `i`
    /// is the position in `cellulae()[i]`'s frame.
    pub fn positions(&self, tree: &CellulaTree, t: f64) -> Result<Vec<DVec3>, CellulaError> {
        let mut out = vec![DVec3::ZERO; self.cellulae.len()];
        let mut p = self.offset;
        for (i, &id) in self.cellulae.iter().enumerate().rev() {
            out[i] = p;
            p = tree.get(id)?.to_parent(t, p);
        }
        if let Some(i) = out.iter().position(|v| !v.is_finite()) {
            return Err(CellulaError::NonFinitePosition(self.cellulae[i]));
        }
        Ok(out)
    }
}

fn check_offset(leaf: CellulaId, offset: DVec3) -> Result<(), CellulaError> {
    if offset.is_finite() {
        Ok(())
    } else {
        Err(CellulaError::NonFinitePosition(leaf))
    }
}

/// The lowest common ancestor of `a` and `b`.
pub fn common_ancestor(
    tree: &CellulaTree,
    a: CellulaId,
    b: CellulaId,
) -> Result<CellulaId, CellulaError> {
    let (mut a, mut b) = (a, b);
    let (mut da, mut db) = (tree.get(a)?.depth(), tree.get(b)?.depth());
    while da > db {
        a = tree
            .node(a)
            .parent()
            .ok_or(CellulaError::UnknownCellula(a))?;
        da -= 1;
    }
    while db > da {
        b = tree
            .node(b)
            .parent()
            .ok_or(CellulaError::UnknownCellula(b))?;
        db -= 1;
    }
    while a != b {
        a = tree
            .node(a)
            .parent()
            .ok_or(CellulaError::UnknownCellula(a))?;
        b = tree
            .node(b)
            .parent()
            .ok_or(CellulaError::UnknownCellula(b))?;
    }
    Ok(a)
}

/// The transform from `id`'s frame into `ancestor`'s frame at time `t`, composed upwards.
fn up_to(
    tree: &CellulaTree,
    t: f64,
    id: CellulaId,
    ancestor: CellulaId,
) -> Result<DAffine3, CellulaError> {
    let mut m = DAffine3::IDENTITY;
    let mut at = id;
    while at != ancestor {
        let c = tree.get(at)?;
        m = c.local_transform(t) * m;
        at = c.parent().ok_or(CellulaError::UnknownCellula(ancestor))?;
    }
    Ok(m)
}

/// The transform that maps points of `to`'s frame into `from`'s frame at time `t` ("`to` as seen from
/// `from`"), composed along the tree path through the lowest common ancestor.
pub fn relative_transform(
    tree: &CellulaTree,
    t: f64,
    from: CellulaId,
    to: CellulaId,
) -> Result<DAffine3, CellulaError> {
    if !t.is_finite() {
        return Err(CellulaError::NonFiniteTime(t));
    }
    let lca = common_ancestor(tree, from, to)?;
    let up = up_to(tree, t, to, lca)?;
    let down = up_to(tree, t, from, lca)?;
    // Rigid transforms: the inverse is exact up to rounding (transpose and rotate back).
    let m = down.inverse() * up;
    if !(m.matrix3.is_finite() && m.translation.is_finite()) {
        return Err(CellulaError::NonFinitePosition(to));
    }
    Ok(m)
}

/// The transform from `target`'s frame into the ultranaut's eye space: the ultranaut at the origin,
/// axes of its leaf cellula rotated by `eye_rotation` (the camera's orientation in the leaf frame).
/// Computed in f64 along the tree path and cast to f32 only at the end, as a renderer's model-view
/// matrix.
pub fn view_transform(
    tree: &CellulaTree,
    t: f64,
    viewer: &UltranautPath,
    eye_rotation: glam::DQuat,
    target: CellulaId,
) -> Result<Affine3A, CellulaError> {
    let rel = relative_transform(tree, t, viewer.leaf(), target)?;
    let eye = DAffine3::from_rotation_translation(eye_rotation, viewer.offset()).inverse();
    Ok(to_f32(&(eye * rel)))
}

/// Casts an f64 affine transform to f32 (the last step before the GPU).
pub fn to_f32(m: &DAffine3) -> Affine3A {
    Affine3A::from_mat3_translation(
        Mat3::from_cols(
            m.matrix3.x_axis.as_vec3(),
            m.matrix3.y_axis.as_vec3(),
            m.matrix3.z_axis.as_vec3(),
        ),
        Vec3::new(
            m.translation.x as f32,
            m.translation.y as f32,
            m.translation.z as f32,
        ),
    )
}
