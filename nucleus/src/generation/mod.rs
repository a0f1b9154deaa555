//! Two-pass, resource-budgeted generation (seed 4.1.7): "model only what a scene needs".
//!
//! - [`cost`]: the cost/resource vector ([`CostVector`] indexed by [`Resource`]: triangles, texture
//!   bytes, Carmina instructions, audio channels) and what an author says about a cellula's content
//!   ([`Content`]: importance, instancing threshold, [`DetailLevel`]s with their costs).
//! - [`pass`]: the [`Generator`] and pass 1 — from the root with the ultranaut's position, parents
//!   instance children by weighted angular size (importance × radius / distance), each wants a level,
//!   costs are summed back to the root; incremental re-runs skip subtrees whose slack shows nothing can
//!   have changed (dirty propagation).
//! - [`budget`]: pass 2 — the maximum resource vector is distributed from the root down to the leaves,
//!   each cellula storing what it received and picking the level it can afford; hysteresis
//!   ([`Hysteresis`]) keeps detail from flickering.
//! - [`probe`]: the maximum resource vector from plain numbers about the machine ([`MachineProbe`];
//!   the renderer fills [`GpuLimits`] from its adapter — the Nucleus does not depend on wgpu).
//!
//! # Using it
//!
//! ```
//! use glam::DVec3;
//! use nucleus::cellula::{CellulaSpec, CellulaTree, UltranautPath};
//! use nucleus::generation::{Content, CostVector, DetailLevel, Generator, Hysteresis, MachineProbe};
//! let mut tree = CellulaTree::new(CellulaSpec::fixed("world", DVec3::ZERO, 1000.0)).unwrap();
//! let house = tree.add_child(tree.root(), CellulaSpec::fixed("house", DVec3::new(50.0, 0.0, 0.0), 5.0)).unwrap();
//! tree.update_radii(0.0).unwrap();
//! let level = |min_score, triangles| DetailLevel { min_score, cost: CostVector::new(triangles, 0, 0, 0) };
//! let content = vec![
//!     Content { importance: 1.0, min_score: 0.0, levels: vec![] },
//!     Content { importance: 1.0, min_score: 0.01, levels: vec![level(0.01, 100), level(0.05, 10_000)] },
//! ];
//! let budget = MachineProbe::host().budget();
//! let mut generator = Generator::new(&tree, &content, budget, Hysteresis::default()).unwrap();
//! let me = UltranautPath::to_leaf(&tree, tree.root(), DVec3::ZERO).unwrap();
//! generator.full(&tree, 0.0, &me).unwrap();            // at start
//! assert_eq!(generator.level(house), Some(1));          // 5 m at 50 m: score 0.1
//! generator.update(&tree, 0.02, &me).unwrap();          // every time-base tick (seed R1)
//! ```
//!
//! The frame loop calls [`Generator::full`] once when a world starts (or after the tree changes shape:
//! a generator is built for a tree of a given size and refuses another with
//! [`GenerationError::TreeChanged`]), then [`Generator::update`] on every tick with the simulation time
//! and the ultranaut's [`UltranautPath`]; [`Generator::state`] then says, per cellula, whether it is
//! instanced, the level it generates and what it received. The budget can be changed at any time
//! ([`Generator::set_budget`], e.g. from the time base's statistics, seed R2).

pub mod budget;
pub mod cost;
mod geometry;
mod order;
pub mod pass;
pub mod probe;

pub use budget::{CellulaState, Hysteresis};
pub use cost::{Content, CostVector, DetailLevel, Resource};
pub use pass::{Generator, NO_LEVEL, PassStats};
pub use probe::{GpuLimits, MachineProbe};

use crate::cellula::{CellulaError, CellulaId};

/// What can go wrong in generation.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum GenerationError {
    #[error("{content} content entries for {cellulae} cellulae")]
    ContentCount { cellulae: usize, content: usize },
    #[error("content of cellula {cellula}: {what}")]
    InvalidContent {
        cellula: CellulaId,
        what: &'static str,
    },
    #[error("the generator was built for {expected} cellulae, the tree has {found}")]
    TreeChanged { expected: usize, found: usize },
    #[error("no cellula {0}")]
    UnknownCellula(CellulaId),
    #[error("simulation time {0} is not finite")]
    NonFiniteTime(f64),
    #[error("position of cellula {0} relative to the ultranaut is not finite")]
    NonFinitePosition(CellulaId),
    #[error(transparent)]
    Cellula(#[from] CellulaError),
}
