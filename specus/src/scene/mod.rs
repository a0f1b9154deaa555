//! The scene graph (pure data, no GPU): nodes built by Ermes [`SgMessage`](ermes::SgMessage)s,
//! validated, with per-node change generations, f64 world transforms, drawable extraction and a
//! deterministic content hash.

mod error;
mod extract;
mod graph;
mod hash;
mod node;
mod pick;
mod validate;

#[cfg(test)]
mod tests;

pub use error::{PrimitivesFault, SceneError, TextureFault};
pub use extract::{Drawable, Extracted, ExtractedCamera, ExtractedLight, transform_matrix};
pub use graph::SceneGraph;
pub use hash::Fnv1a;
pub use node::Node;
pub use pick::{Pick, PickError, pixel_ray};
