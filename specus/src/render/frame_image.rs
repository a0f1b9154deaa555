//! A rendered, read-back image.

/// A rendered image: tightly packed rows, top row first, sRGB-encoded RGBA8.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FrameImage {
    pub width: u32,
    pub height: u32,
    pub rgba8: Vec<u8>,
}

impl FrameImage {
    /// The pixel at (x, y), (0, 0) top-left. Panics if outside the frame.
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = ((y * self.width + x) * 4) as usize;
        [
            self.rgba8[i],
            self.rgba8[i + 1],
            self.rgba8[i + 2],
            self.rgba8[i + 3],
        ]
    }
}
