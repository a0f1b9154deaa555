//! Cellulae (seed C1–C5): the space-time frames a world is made of.
//!
//! A [`CellulaTree`] is an arena of frames addressed by [`CellulaId`]. Each cellula has a centre
//! relative to its parent in f64 metres given by an equation of motion ([`Motion`]: fixed, linear,
//! circular or Keplerian elliptical) evaluated at simulation time `t` (seconds since the channel's
//! epoch, f64), a full 3-axis orientation (`DQuat`, optionally spinning), a radius enclosing its own
//! content and its children ([`CellulaTree::update_radii`]), and time periods: a sorted list of
//! `(start_time, ContentTag)` saying what it holds in each epoch, so the tree can answer which cellulae
//! differ between two times and where ([`CellulaTree::period_changes`]).
//!
//! The ultranaut's position is an [`UltranautPath`] (root → … → leaf plus an offset). Transforms
//! between cellulae are composed through their lowest common ancestor ([`relative_transform`]) and cast
//! to f32 only at the end, relative to the camera ([`view_transform`]): this is what keeps a 1 cm brick
//! on an orbiting planet steady on screen in a galaxy-sized world (`nucleus/tests/nucleus/precision.rs`).
//!
//! ```
//! use glam::DVec3;
//! use nucleus::cellula::{CellulaSpec, CellulaTree, Motion, UltranautPath, relative_transform};
//! let mut tree = CellulaTree::new(CellulaSpec::fixed("sun", DVec3::ZERO, 7e8)).unwrap();
//! let earth = tree
//!     .add_child(tree.root(), CellulaSpec {
//!         motion: Motion::Circular { radius: 1.496e11, period: 3.156e7, phase: 0.0, axis: DVec3::Z },
//!         ..CellulaSpec::fixed("earth", DVec3::ZERO, 6.371e6)
//!     })
//!     .unwrap();
//! tree.update_radii(0.0).unwrap();
//! let m = relative_transform(&tree, 0.0, earth, tree.root()).unwrap();
//! assert!((m.translation.length() - 1.496e11).abs() < 1e-3); // the sun seen from the earth
//! let me = UltranautPath::to_leaf(&tree, earth, DVec3::new(0.0, 0.0, 6.371e6)).unwrap();
//! assert_eq!(me.cellulae().len(), 2);
//! ```
//!
//! Errors are [`CellulaError`]s naming the cellula involved; non-finite input (NaN or infinite
//! positions, times, radii) is rejected, never propagated.

pub mod keyframes;
pub mod motion;
pub mod path;
pub mod tree;

/// The vector and quaternion types of the API, for crates that do not depend on glam themselves.
pub use glam;

pub use keyframes::{Keyframed, Pose};
pub use motion::{Motion, Spin, solve_kepler};
pub use path::{UltranautPath, common_ancestor, relative_transform, to_f32, view_transform};
pub use tree::{Cellula, CellulaId, CellulaSpec, CellulaTree, ContentTag, PeriodChange};

/// What can go wrong with cellulae.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CellulaError {
    #[error("cellula {cellula} ({name}): {what}")]
    Invalid {
        cellula: CellulaId,
        name: String,
        what: String,
    },
    #[error("no cellula {0} in the tree")]
    UnknownCellula(CellulaId),
    #[error("cellula {cellula} ({name}): enclosing radius is not finite")]
    RadiusOverflow { cellula: CellulaId, name: String },
    #[error("position in cellula {0} is not finite")]
    NonFinitePosition(CellulaId),
    #[error("simulation time {0} is not finite")]
    NonFiniteTime(f64),
    #[error("ultranaut path: {0}")]
    BadPath(String),
    #[error("the cellula tree is full")]
    Full,
}
