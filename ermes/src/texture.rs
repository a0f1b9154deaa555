//! Texture descriptions of the scene graph: an image's texels, how it is sampled, what it does to
//! its material and which UVs it samples (seed G4–G6; glTF's texture references), and the live view
//! texture of render to texture.

use serde::{Deserialize, Serialize};

use crate::scene::NodeId;

/// An sRGB image with straight alpha, row-major, `width * height * 4` bytes, how it is sampled, and
/// what it does to the material it is attached to.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TextureDesc {
    pub width: u32,
    pub height: u32,
    pub rgba8: Vec<u8>,
    pub sampler: SamplerDesc,
    pub role: TextureRole,
    /// Which UV set it samples and how those UVs are transformed first.
    pub uv: UvMapping,
}

/// Which UV set of the primitives a texture samples (0: `uvs`, 1: `uvs1`; glTF's `texCoord`) and the
/// transform applied to them first, as glTF's `KHR_texture_transform` has it: scaled, then rotated
/// `rotation` radians (counter-clockwise in UV space, whose v points down the image), then offset.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UvMapping {
    pub set: u32,
    pub offset: [f32; 2],
    pub rotation: f32,
    pub scale: [f32; 2],
}

/// The UV sets primitives may carry ([`PrimitivesDesc::uvs`](crate::scene::PrimitivesDesc::uvs), [`PrimitivesDesc::uvs1`](crate::scene::PrimitivesDesc::uvs1)).
pub const UV_SETS: u32 = 2;

impl Default for UvMapping {
    fn default() -> Self {
        UvMapping {
            set: 0,
            offset: [0.0; 2],
            rotation: 0.0,
            scale: [1.0; 2],
        }
    }
}

impl UvMapping {
    /// The transform as the two rows of a 2x3 affine matrix: `uv' = [r0 · (u, v, 1), r1 · (u, v, 1)]`.
    pub fn matrix(&self) -> [[f32; 3]; 2] {
        let (sin, cos) = self.rotation.sin_cos();
        let [sx, sy] = self.scale;
        [
            [cos * sx, sin * sy, self.offset[0]],
            [-sin * sx, cos * sy, self.offset[1]],
        ]
    }

    /// The transformed `uv`.
    pub fn apply(&self, uv: [f32; 2]) -> [f32; 2] {
        let [r0, r1] = self.matrix();
        [
            r0[0] * uv[0] + r0[1] * uv[1] + r0[2],
            r1[0] * uv[0] + r1[1] * uv[1] + r1[2],
        ]
    }

    /// Whether it is the default (set 0, untransformed).
    pub fn is_identity(&self) -> bool {
        *self == UvMapping::default()
    }
}

/// What a material's texture is: a colour layer (seed G5, G6), or one of the surface maps glTF
/// materials carry. A material uses at most one map of each kind; its colour layers are then at most
/// [`MAX_COLOR_LAYERS_WITH_MAPS`].
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum TextureRole {
    /// A colour layer, combined by the material's apply mode.
    #[default]
    Color,
    /// A tangent-space normal map (linear RGB, +Y up: glTF's convention), its XY scaled by `scale`.
    Normal { scale: f32 },
    /// The emissive colour's map (sRGB): emissive = material emissive × texel.
    Emissive,
    /// Ambient occlusion in the red channel (linear): ambient × (1 + strength × (ao − 1)).
    Occlusion { strength: f32 },
    /// glTF's metallic-roughness map (linear): roughness in the green channel, metalness in the
    /// blue, each times its factor here; per fragment they give the Phong specular colour and
    /// shininess by the same formula the importer applies to the factors alone
    /// (`specular = (1 − r)² · (0.04 + 0.46 · m)`, `shininess = 2 / α² − 2`, `α = max(r², 0.03)`,
    /// clamped to 1..512).
    MetallicRoughness { metallic: f32, roughness: f32 },
}

/// The colour layers a material with surface maps may have (the maps take the last texture slots).
pub const MAX_COLOR_LAYERS_WITH_MAPS: usize = 4;

/// The description of a texture node that shows live what camera node `camera` sees (seed G4, render
/// to texture): each frame, before the main pass, the scene is rendered through that camera into a
/// `width` x `height` target with its own colour and depth, which the materials the texture is
/// attached to then sample like an image. Drawables that sample the view themselves are left out of
/// it (a monitor does not show itself).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct ViewTextureDesc {
    pub camera: NodeId,
    pub width: u32,
    pub height: u32,
    pub sampler: SamplerDesc,
}

/// How texture coordinates outside [0, 1] are mapped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum TextureWrap {
    #[default]
    Repeat,
    /// To the edge texel.
    Clamp,
    /// Repeated, every other copy mirrored.
    Mirror,
}

/// How texels are filtered when magnified or minified.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum TextureFilter {
    /// The nearest texel (hard pixel edges).
    Nearest,
    /// Bilinear between texels (trilinear between mipmap levels).
    #[default]
    Linear,
}

/// Sampler settings of a texture. A material samples all its layers with its first layer's settings.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct SamplerDesc {
    pub wrap: TextureWrap,
    pub filter: TextureFilter,
    /// Use the mipmap chain when minified (off: always the full-size image).
    pub mipmaps: bool,
}

impl Default for SamplerDesc {
    fn default() -> Self {
        SamplerDesc {
            wrap: TextureWrap::Repeat,
            filter: TextureFilter::Linear,
            mipmaps: true,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::UvMapping;

    #[test]
    fn uv_mappings_transform_as_khr_texture_transform_says() {
        let close =
            |a: [f32; 2], b: [f32; 2]| (a[0] - b[0]).abs() < 1e-6 && (a[1] - b[1]).abs() < 1e-6;
        // The extension's own example: offset [0, 1], rotation π/2, scale 0.5 maps the unit square
        // onto the image's lower-left quadrant, turned: (0,1) -> scaled (0,0.5) -> turned (0.5,0)
        // -> offset (0.5,1); (1,1) -> (0.5,0.5); (0,0) -> (0,1).
        let m = UvMapping {
            set: 0,
            offset: [0.0, 1.0],
            rotation: std::f32::consts::FRAC_PI_2,
            scale: [0.5, 0.5],
        };
        for (uv, want) in [
            ([0.0, 1.0], [0.5, 1.0]),
            ([1.0, 1.0], [0.5, 0.5]),
            ([0.0, 0.0], [0.0, 1.0]),
        ] {
            assert!(close(m.apply(uv), want), "{uv:?} -> {:?}", m.apply(uv));
        }
        // Offset and scale alone; the default is the identity.
        let m = UvMapping {
            offset: [0.25, 0.5],
            scale: [2.0, 3.0],
            ..UvMapping::default()
        };
        assert!(close(m.apply([1.0, 1.0]), [2.25, 3.5]));
        assert!(UvMapping::default().is_identity() && !m.is_identity());
        assert_eq!(UvMapping::default().apply([0.3, 0.7]), [0.3, 0.7]);
    }
}
