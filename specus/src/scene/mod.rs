//! The scene graph (pure data, no GPU): nodes built by Ermes [`SgMessage`](ermes::SgMessage)s,
//! validated, with per-node change generations, f64 world transforms, drawable extraction with
//! render state (lights, fog), bounding spheres and frustum culling, and a deterministic content hash.

mod bounds;
mod cache;
mod cull;
mod error;
mod extract;
mod graph;
mod hash;
mod node;
mod pick;
mod snapshot;
mod validate;

#[cfg(test)]
mod desc_tests;
#[cfg(test)]
mod render_state_tests;
#[cfg(test)]
mod tests;

pub use bounds::BoundingSphere;
pub use cache::ExtractCache;
pub use cull::{Containment, CullError, Frustum, visible_set};
pub use error::{PrimitivesFault, SceneError, TextureFault};
pub(crate) use extract::world_camera;
pub use extract::{
    Anchoring, Drawable, Extracted, ExtractedCamera, ExtractedLight, ExtractedLighter,
    ExtractedProjector, ExtractedShadower, transform_matrix,
};
pub use graph::{MOVE_LOG, Move, SceneGraph};
pub use hash::{ContentKey, Fnv1a, content_key, keys_digest};
pub use node::Node;
pub use pick::{Pick, PickError, pixel_ray};
