//! Render settings: output size, background colour, anti-aliasing, the frame transforms compose in.

/// Output size, background and anti-aliasing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderSettings {
    pub width: u32,
    pub height: u32,
    /// Background, sRGB-encoded RGBA8 (what the cleared pixels read back as).
    pub clear_color: [u8; 4],
    /// Requested samples per pixel (1 or 4); falls back to 1 if the adapter cannot do it.
    pub msaa: u32,
    /// The frame transforms are composed in: the camera's group (path-relative, the default) or
    /// the root (naive, for comparison).
    pub anchoring: crate::scene::Anchoring,
    /// Show SH precomputation as it progresses (the interactive viewer); when false (the default),
    /// a frame whose lighters are still being precomputed waits for them, so that frames do not
    /// depend on the machine's speed.
    pub sh_progressive: bool,
    /// Draw runs of batches of one pipeline, material and geometry slab as one indirect
    /// multi-draw where the device can (the default); off, every batch is its own draw call. The
    /// pixels are the same either way.
    pub indirect_draws: bool,
}

impl RenderSettings {
    /// The default background: a dark blue-grey.
    pub const DEFAULT_CLEAR: [u8; 4] = [0x1e, 0x23, 0x2b, 0xff];

    pub fn new(width: u32, height: u32) -> RenderSettings {
        RenderSettings {
            width,
            height,
            clear_color: Self::DEFAULT_CLEAR,
            msaa: 4,
            anchoring: crate::scene::Anchoring::Camera,
            sh_progressive: false,
            indirect_draws: true,
        }
    }
}

impl Default for RenderSettings {
    fn default() -> Self {
        Self::new(640, 480)
    }
}
