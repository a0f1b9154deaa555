//! Shadows (seed ch. 6): what a frame derives from its shadowers before any pass draws.
//!
//! For each extracted shadower ([`crate::scene::ExtractedShadower`]) the frame resolves the light it
//! shadows, fits that light's frustum to the visible receivers and the casters of its subtree
//! ([`fit`]; a sun's map may be warped by [`lispsm`], a point light's is a [`cube`]), culls the casters against it (the light-side culler), and fills the shader's
//! [`ShadowerGpu`]. The passes that use the result live in [`super::passes`]: the shadow depth
//! pass, the shadow mask and its blur, and the main pass that samples them.

mod cube;
pub(crate) mod fit;
mod gpu;
mod lispsm;
mod pcf;
mod plan;

pub(crate) use gpu::{ShadowerGpu, gaussian_weights};
pub(crate) use plan::{ShadowLayer, plan_shadows};
