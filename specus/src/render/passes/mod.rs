//! The passes of a frame, each a module with its own targets and pipelines. A frame runs them in
//! this order ([`super::Renderer`]'s `encode_and_submit`):
//!
//! 1. [`shadow_depth`]: each shadower's depth map from its light (seed D3, D7 pass 1), one
//!    submission, so that the view textures can sample the maps too;
//! 2. [`views`]: the live view textures through their cameras (render to texture, seed G4), each
//!    in its own submission with its own uniforms and instances;
//! 3. [`shadow_mask`]: the viewer's gradient shadow visibility into the window-sized mask (seed D7
//!    pass 2), only when a gradient shadower has a map this frame;
//! 4. [`blur`]: the mask's separable Gaussian blur, horizontal then vertical (D7 pass 3);
//! 5. [`main_pass`]: the frame itself, lit, textured, shadowed (D7 pass 4), then the in-pass debug
//!    overlays (wireframe, bounding spheres);
//! 6. [`overlays`]: a debug inset of a shadow map or the mask over the resolved frame, which is
//!    then copied out.
//!
//! [`mesh`] holds what every mesh pass shares: the frame bind group and the batch loop.

pub(crate) mod blur;
pub(crate) mod main_pass;
pub(crate) mod mesh;
pub(crate) mod overlays;
pub(crate) mod shadow_depth;
pub(crate) mod shadow_mask;
pub(crate) mod views;
