//! Why a frame could not be rendered.

use ermes::NodeId;

/// Why a frame could not be rendered.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    #[error("the scene has no camera attached under the root")]
    NoCamera,
    #[error("{0} is not a camera node with a description")]
    NotACamera(NodeId),
    #[error("view texture {texture} shows {camera}, which is not a camera node with a description")]
    ViewCamera { texture: NodeId, camera: NodeId },
    #[error("invalid frame size {width}x{height} (each side must be 1..={max})")]
    InvalidSize { width: u32, height: u32, max: u32 },
    #[error("texture {id} is {width}x{height}; this GPU allows at most {max} per side")]
    TextureTooLarge {
        id: NodeId,
        width: u32,
        height: u32,
        max: u32,
    },
    #[error(transparent)]
    Cull(#[from] crate::scene::CullError),
    #[error("GPU error: {0}")]
    Gpu(String),
    #[error("reading the frame back failed: {0}")]
    Readback(String),
}
