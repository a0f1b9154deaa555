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
    #[error("shadower {shadower}: {reason}")]
    Shadower {
        shadower: NodeId,
        reason: ShadowerFault,
    },
    #[error(
        "the primitives of {node} ({vertices} vertices, {indices} indices) exceed this GPU's \
         buffer limit of {max_bytes} bytes"
    )]
    MeshTooLarge {
        node: NodeId,
        vertices: usize,
        indices: usize,
        max_bytes: u64,
    },
    #[error(transparent)]
    Cull(#[from] crate::scene::CullError),
    #[error("GPU error: {0}")]
    Gpu(String),
    #[error("reading the frame back failed: {0}")]
    Readback(String),
}

/// Why a shadower cannot shadow.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
pub enum ShadowerFault {
    #[error("its light {0} is not a light reachable from the root")]
    MissingLight(NodeId),
    #[error("its light {0} is an ambient light, which casts no shadows")]
    AmbientLight(NodeId),
    #[error("its light {0} is not a directional light: only a sun's map can be LiSPSM-warped")]
    WarpNeedsSun(NodeId),
    #[error("its light {0} is beyond the frame's first 8 lights, so it is not drawn")]
    LightNotDrawn(NodeId),
    #[error("its map of {size}x{size} texels exceeds this GPU's limit of {max}")]
    MapTooLarge { size: u32, max: u32 },
    #[error(
        "its point light's six {size}x{size} faces (a {w}x{h} atlas) exceed this GPU's limit of {max}",
        w = 3 * size,
        h = 2 * size
    )]
    CubeTooLarge { size: u32, max: u32 },
}
