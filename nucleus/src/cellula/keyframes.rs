//! Keyframed cellula motion (seed C2): the motion items of tabulae (`ALI_CellulaAnimate`), sampled
//! each tick at simulation time. The sampling is the motion format's own
//! (`tabularium::import::keyframes`), so the importer bounds an animation with the same poses the
//! Nucleus plays.

pub use tabularium::import::keyframes::{Keyframed, Pose};
