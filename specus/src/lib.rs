//! Specus: the scene graph of the Ultraport 3D runtime, fed only by typed Ermes scene-graph
//! messages, and its headless off-screen wgpu renderer.
//!
//! - [`scene`]: the scene graph (pure data): [`SceneGraph::apply`] runs the message lifecycle
//!   Create → Set → Initialize → Attach with validation; extraction of drawables, camera and lights.
//! - [`gpu`]: [`Gpu::headless`], a device without a surface.
//! - [`render`]: [`Renderer`], which renders a [`SceneGraph`] into an RGBA8 [`FrameImage`].
//! - [`raycast`]: the CPU ray caster (BVH); [`sh`]: real spherical harmonics (basis, projection,
//!   rotation) for SH lighting.

pub mod gpu;
pub mod raycast;
pub mod render;
pub mod scene;
pub mod sh;

pub use gpu::{AdapterSummary, Gpu, GpuError};
pub use render::{
    DebugInset, DebugViews, FrameImage, RenderError, RenderSettings, Renderer, ShadowOverride,
    ShadowTechnique, ViewOverrides,
};
pub use scene::{SceneError, SceneGraph};
