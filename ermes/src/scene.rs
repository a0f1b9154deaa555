//! The scene-graph interface of Specus (seed S1, S2).
//!
//! A scene element is three nodes: a **mesh** node, with a **material** node and a **primitives** node
//! attached to it. A node is created empty (`CreateSgNode`), given its description (`SetSgNode`), built
//! (`InitializeSgNode`: Specus builds its internal state and GPU resources from the description) and
//! attached into the tree (`AttachSgNodeToSgNode`). Node ids are chosen by the sender; [`NodeId::ROOT`]
//! exists from the start.

pub use crate::texture::{
    MAX_COLOR_LAYERS_WITH_MAPS, SamplerDesc, TextureDesc, TextureFilter, TextureRole, TextureWrap,
    UV_SETS, UvMapping, ViewTextureDesc,
};
use serde::{Deserialize, Serialize};

/// A scene-graph node id, chosen by the sender and unique while the node lives. The default is
/// [`NodeId::ROOT`].
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Default, Serialize, Deserialize,
)]
pub struct NodeId(pub u32);

impl NodeId {
    /// The scene root, a group node that always exists.
    pub const ROOT: NodeId = NodeId(0);
}

impl std::fmt::Display for NodeId {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "node#{}", self.0)
    }
}

/// What a node is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum SgNodeKind {
    /// A transform node grouping children.
    Group,
    /// A drawable element; its material and primitives nodes are attached to it.
    Mesh,
    Material,
    Primitives,
    /// An image, attached to a material: up to [`MAX_TEXTURE_LAYERS`] per material, layered in
    /// attach order.
    Texture,
    Light,
    Camera,
    /// Fog render state, attached to a group (applies to its subtree).
    Fog,
    /// A texture projector (a slide projector), attached to a group: projects its texture onto the
    /// group's subtree.
    Projector,
    /// Shadows (seed D8), attached to a group: the group's subtree is the shadowed subtree, both
    /// casting and receiving the shadows of the shadower's light.
    Shadower,
    /// Spherical-harmonic lighting (seed H6), attached to a group: the group's subtree is lit by
    /// precomputed SH transfer instead of per-pixel directional lighting.
    Lighter,
}

/// A rigid transform with scale. Translation is in f64 metres so that large worlds keep their precision
/// until Specus makes positions relative to the camera.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Transform {
    pub translation: [f64; 3],
    /// Unit quaternion `[x, y, z, w]`.
    pub rotation: [f32; 4],
    pub scale: [f32; 3],
}

impl Transform {
    pub const IDENTITY: Transform = Transform {
        translation: [0.0; 3],
        rotation: [0.0, 0.0, 0.0, 1.0],
        scale: [1.0; 3],
    };

    pub fn from_translation(t: [f64; 3]) -> Self {
        Transform {
            translation: t,
            ..Self::IDENTITY
        }
    }
}

impl Default for Transform {
    fn default() -> Self {
        Self::IDENTITY
    }
}

/// How a texture combines with the lit (or vertex) colour `Ill` (seed G5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum ApplyMode {
    /// `C = Tex`
    Replace,
    /// `C = Tex * Ill`
    #[default]
    Modulate,
    /// `C = saturate(Tex + Ill)`
    HardAdd,
    /// `C = (1 - Ill) * Tex + Ill`
    SoftAdd,
    /// `C = (1 - Tex.a) * Ill + Tex.a * Tex`
    Decal,
}

impl ApplyMode {
    /// The seed's numbering (0 Replace, 1 Modulate, 2 Hard Add, 3 Soft Add, 4 Decal).
    pub fn from_index(i: i64) -> Option<ApplyMode> {
        Some(match i {
            0 => ApplyMode::Replace,
            1 => ApplyMode::Modulate,
            2 => ApplyMode::HardAdd,
            3 => ApplyMode::SoftAdd,
            4 => ApplyMode::Decal,
            _ => return None,
        })
    }

    pub fn index(self) -> u32 {
        match self {
            ApplyMode::Replace => 0,
            ApplyMode::Modulate => 1,
            ApplyMode::HardAdd => 2,
            ApplyMode::SoftAdd => 3,
            ApplyMode::Decal => 4,
        }
    }
}

/// How the second texture of a material combines with the first (seed G6), `T0` and `T1` in [0, 1];
/// the combined `T` then meets the lit colour through the material's [`ApplyMode`]. With three to eight
/// textures everything modulates, the light too (`T0 * T1 * ... * Ill`, seed listing A.1). Every equation acts on all four channels, alpha included, as the seed's
/// pixel shaders do on `float4` (the CPU reference is [`crate::texenv`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum TextureCombine {
    /// `T = T0 * T1`
    #[default]
    Modulate,
    /// `T = saturate(T0 + T1)`
    HardAdd,
    /// `T = (1 - T0) * T1 + T0`
    SoftAdd,
    /// `T = (1 - T1.a) * T0 + T1.a * T1`
    Decal,
}

impl TextureCombine {
    /// Numbered as the apply modes they mirror (1 Modulate, 2 Hard Add, 3 Soft Add, 4 Decal).
    pub fn index(self) -> u32 {
        match self {
            TextureCombine::Modulate => 1,
            TextureCombine::HardAdd => 2,
            TextureCombine::SoftAdd => 3,
            TextureCombine::Decal => 4,
        }
    }

    pub fn from_index(i: i64) -> Option<TextureCombine> {
        Some(match i {
            1 => TextureCombine::Modulate,
            2 => TextureCombine::HardAdd,
            3 => TextureCombine::SoftAdd,
            4 => TextureCombine::Decal,
            _ => return None,
        })
    }
}

/// How many textures a material may hold (seed G6).
pub const MAX_TEXTURE_LAYERS: usize = 8;

/// How a material's alpha (diffuse opacity times texture alpha) is used, as glTF's `alphaMode`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub enum AlphaMode {
    /// Alpha is ignored: the surface is drawn opaque.
    #[default]
    Opaque,
    /// Fragments whose alpha is below `cutoff` are not drawn; the rest are opaque.
    Mask { cutoff: f32 },
    /// Blended over what is behind (`src * a + dst * (1 - a)`, depth tested but not written): Specus
    /// draws these after the opaque objects, sorted far to near (seed G3).
    Blend,
}

/// A Phong material (seed G9). Colours are linear RGB in [0, 1].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MaterialDesc {
    pub ambient: [f32; 3],
    /// Diffuse colour and opacity.
    pub diffuse: [f32; 4],
    pub specular: [f32; 3],
    pub emissive: [f32; 3],
    pub shininess: f32,
    /// How the (combined) texture meets the lit colour.
    pub apply_mode: ApplyMode,
    /// How the second texture combines with the first (multitexture; ignored with fewer than two).
    pub combine: TextureCombine,
    /// How alpha is used.
    pub alpha: AlphaMode,
    /// Vertex colours multiply the lit colour (glTF's `COLOR_0`) instead of replacing lighting
    /// (seed G8, the default).
    pub lit_vertex_colors: bool,
}

impl Default for MaterialDesc {
    fn default() -> Self {
        MaterialDesc {
            ambient: [0.2; 3],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0; 3],
            emissive: [0.0; 3],
            shininess: 16.0,
            apply_mode: ApplyMode::Modulate,
            combine: TextureCombine::Modulate,
            alpha: AlphaMode::Opaque,
            lit_vertex_colors: false,
        }
    }
}

/// Indexed triangles, line segments or points ([`Topology`]). `normals`, `uvs` and `uvs1` (a second
/// UV set, glTF's `TEXCOORD_1`, which a texture picks with [`UvMapping::set`]) are empty or as long
/// as `positions`; `colors`, when present, disables lighting on the geometry (seed G8), unless
/// the material says they are lit ([`MaterialDesc::lit_vertex_colors`]). `tangents`, empty or as
/// long as `positions`, are a model's own (glTF's `TANGENT`: xyz and the bitangent's sign in w,
/// ±1): a normal-mapped material uses them instead of the MikkTSpace ones Specus generates.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct PrimitivesDesc {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub uvs: Vec<[f32; 2]>,
    pub colors: Vec<[f32; 4]>,
    pub indices: Vec<u32>,
    pub topology: Topology,
    pub tangents: Vec<[f32; 4]>,
    pub uvs1: Vec<[f32; 2]>,
}

/// What the indices of a [`PrimitivesDesc`] make: triangles (three indices each), line segments
/// (two each, drawn one pixel wide) or points (one each, one pixel). Lines and points cast no
/// shadow and are not lit by spherical harmonics; without normals they are lit as a surface facing
/// the viewer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default, Serialize, Deserialize)]
pub enum Topology {
    #[default]
    Triangles,
    Lines,
    Points,
}

impl Topology {
    /// Indices per primitive.
    pub fn indices_per_primitive(self) -> usize {
        match self {
            Topology::Triangles => 3,
            Topology::Lines => 2,
            Topology::Points => 1,
        }
    }

    /// The wire and ALI number (0, 1, 2).
    pub fn index(self) -> u32 {
        self as u32
    }

    /// The topology of an ALI number.
    pub fn from_index(i: u32) -> Option<Topology> {
        [Topology::Triangles, Topology::Lines, Topology::Points]
            .get(i as usize)
            .copied()
    }
}

/// A light (seed G9). Directions point from the light towards the scene. Positions are in the light
/// node's frame, in f64 metres, and are composed with its parents' transforms in f64.
///
/// Point and spot lights are attenuated as in the fixed-function pipeline: with `d` the distance
/// from the light to the lit point and `attenuation = [kc, kl, kq]`, the factor is
/// `1 / (kc + kl d + kq d²)`. A spot light also multiplies by `max(-L·D, 0)^exponent` inside its cone
/// (`-L·D >= cos(cutoff_deg)`, `L` the unit vector from the point to the light, `D` the unit spot
/// direction) and by 0 outside it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum LightDesc {
    Ambient {
        color: [f32; 3],
    },
    Directional {
        direction: [f32; 3],
        color: [f32; 3],
    },
    /// A light radiating in all directions from `position`.
    Point {
        position: [f64; 3],
        color: [f32; 3],
        /// Constant, linear and quadratic attenuation coefficients (`[1, 0, 0]`: none).
        attenuation: [f32; 3],
    },
    /// A cone of light from `position` along `direction`.
    Spot {
        position: [f64; 3],
        direction: [f32; 3],
        color: [f32; 3],
        /// The cone's half-angle in degrees, in (0, 90].
        cutoff_deg: f32,
        /// The spot exponent: how fast light falls off from the axis to the cone's edge (>= 0).
        exponent: f32,
        /// Constant, linear and quadratic attenuation coefficients (`[1, 0, 0]`: none).
        attenuation: [f32; 3],
    },
}

/// How fog thickens with the distance `z` from the eye (seed fixed-function fog). The fog factor
/// `f` (1: no fog, 0: only fog) is `(end - z) / (end - start)` (linear), `exp(-density z)` (exp) or
/// `exp(-(density z)²)` (exp2), clamped to [0, 1]; the colour is `f C + (1 - f) fog_color`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum FogMode {
    Linear { start: f32, end: f32 },
    Exp { density: f32 },
    Exp2 { density: f32 },
}

/// Fog, a render state: a fog node attached to a group applies to every mesh of that group's
/// subtree; the nearest enclosing fog wins.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FogDesc {
    pub mode: FogMode,
    /// Linear RGB in [0, 1].
    pub color: [f32; 3],
}

impl Default for FogDesc {
    fn default() -> Self {
        FogDesc {
            mode: FogMode::Linear {
                start: 0.0,
                end: 1.0e30,
            },
            color: [0.0; 3],
        }
    }
}

/// A perspective camera looking from `eye` at `target`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CameraDesc {
    pub eye: [f64; 3],
    pub target: [f64; 3],
    pub up: [f32; 3],
    pub fov_y_deg: f32,
    pub near: f32,
    pub far: f32,
}

impl Default for CameraDesc {
    fn default() -> Self {
        CameraDesc {
            eye: [0.0, -10.0, 5.0],
            target: [0.0; 3],
            up: [0.0, 0.0, 1.0],
            fov_y_deg: 60.0,
            near: 0.1,
            far: 1000.0,
        }
    }
}

/// A projected texture (seed test Spatium: "projected textures, projected on solids"): the texture
/// attached to the projector node is cast from `view.eye` towards `view.target` through a square
/// frustum of `view.fov_y_deg`, onto the surfaces of the subtree of the group the projector is
/// attached to, between `view.near` and `view.far` along the projector's axis; where it lands, the
/// surface colour `C` becomes `apply(apply_mode, T, C)` with the seed's apply-mode equations (G5).
/// Positions are in the projector node's frame, composed in f64.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ProjectorDesc {
    pub view: CameraDesc,
    pub apply_mode: ApplyMode,
}

impl Default for ProjectorDesc {
    fn default() -> Self {
        ProjectorDesc {
            view: CameraDesc::default(),
            apply_mode: ApplyMode::Modulate,
        }
    }
}

/// How a shadower turns its depth map into visibility at a receiver point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum ShadowFilter {
    /// The seed's simple shadow map (D3): the nearest texel, shadowed where
    /// `point depth - map depth - bias >= 0`; a hard edge.
    Simple,
    /// Percentage-closer filtering (Reeves 1987, seed D5): hardware depth-compare taps (each a
    /// bilinear blend of four compares) over a `(2 radius + 1)²` kernel of texels, averaged.
    Pcf { radius: u32 },
    /// The seed's advanced shadow map (D6, D7): Gradient Shadow Mapping into a window-sized shadow
    /// mask seen from the viewer, then a separable Gaussian blur of the mask.
    Gradient {
        params: GradientParams,
        blur: BlurParams,
    },
}

/// The Gradient Shadow Mapping parameters (seed D6, appendix B.2), with the seed's shader semantics:
/// `gradient = min(clamp, max(|d_right - d_left|, |d_down - d_up|))`,
/// `delta = center + gradient * scale_bias - (depth - depth_bias)`,
/// `visibility = saturate(1 + delta / (gradient * fuzzy_width))`. Depths are in metres along the
/// light's axis (the seed's `z` of the light's orthographic frustum, scaled by its depth range); the
/// constant `DepthBias` is the shadower's [`ShadowBias::depth`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GradientParams {
    pub clamp: f32,
    pub scale_bias: f32,
    pub fuzzy_width: f32,
}

/// The separable Gaussian blur of the shadow mask (seed D7): `taps` weights (odd, 1..=31; the seed
/// used 15) from a Gaussian of standard deviation `sigma` pixels, normalised to sum 1, applied
/// horizontally into a scratch target and vertically back. `depth_aware` weights each tap also by
/// how close its depth is to the centre's, so shadow does not bleed across depth edges.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BlurParams {
    pub sigma: f32,
    pub taps: u32,
    pub depth_aware: bool,
}

/// Biases against acne (false self-shadowing), as world-space offsets of the receiver point before
/// it is compared with the map: `depth` metres towards the light, `slope` shadow texels times the
/// tangent of the light's incidence angle towards the light (slope-scaled, clamped at 10), and
/// `normal` shadow texels along the surface normal (normal offset). With PCF the texel terms are
/// scaled by `radius + 1`, the reach of the kernel.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ShadowBias {
    pub depth: f32,
    pub slope: f32,
    pub normal: f32,
}

/// A shadower (seed D8): attached to a group, it makes the group's subtree cast and receive the
/// shadows of light node `light` (directional: an orthographic map, or a LiSPSM-warped one; spot: a
/// perspective one; point: a cube of six perspective faces in a 3x2 atlas of `map_size`² faces, or one
/// perspective map aimed at what it lights when that lies within 60° of one direction). Specus
/// fits the light's frustum to the bounds of the subtree's casters each frame, draws only the casters
/// inside it (a light-side culler), and dims that light's direct term at receivers by the visibility
/// the filter computes; ambient light and other lights are unaffected. Several shadowers may
/// coexist (up to [`MAX_SHADOWERS`] in a frame); attaching and detaching nodes under the group
/// changes what is shadowed.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ShadowerDesc {
    pub light: NodeId,
    /// The depth map's side in texels (16..=8192).
    pub map_size: u32,
    pub filter: ShadowFilter,
    pub bias: ShadowBias,
    /// 1: one map fitted to the visible receivers; 2..=4: cascaded shadow maps, the view frustum cut
    /// into that many slices along the camera's axis (practical split scheme, lambda 0.75), each
    /// slice with its own `map_size`² map fitted to the slice's bounding sphere and snapped to whole
    /// texels. Each cascade takes one of the frame's [`MAX_SHADOWERS`] slots (directional lights
    /// only; a spot light's shadower has one map).
    pub cascades: u32,
    /// How the single map of a directional light is parameterised over the visible receivers.
    pub warp: ShadowWarp,
}

/// The parameterisation of a directional light's map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ShadowWarp {
    /// Orthographic: every texel covers the same area across the light (stable, texel-snapped).
    Uniform,
    /// Light-space perspective shadow maps (Wimmer, Scherzer, Purgathofer 2004): a perspective warp
    /// across the light, along the view direction, with the paper's optimal `n`, so that texels near
    /// the viewer are smaller; view-dependent (not snapped), for one map (cascades 1) of a sun.
    Lispsm,
}

/// How many shadow maps a frame draws: shadowers, or cascades of one (those beyond, in traversal
/// order, shadow nothing).
pub const MAX_SHADOWERS: usize = 4;

impl ShadowerDesc {
    /// The defaults chosen by `ultraport bench shadows` (see the README): a 2048² map with 3x3-texel
    /// PCF and a slope-scaled bias of one texel, no constant or normal-offset bias (the normal offset
    /// leaked the terrain's long shadows in the benchmark).
    pub fn new(light: NodeId) -> ShadowerDesc {
        ShadowerDesc {
            light,
            map_size: 2048,
            filter: ShadowFilter::Pcf { radius: 1 },
            bias: ShadowBias {
                depth: 0.0,
                slope: 1.0,
                normal: 0.0,
            },
            cascades: 1,
            warp: ShadowWarp::Uniform,
        }
    }
}

impl Default for GradientParams {
    /// Mid-range values of the seed's ranges (clamp 0..0.2, scale bias 0..2, fuzzy width 0..2).
    fn default() -> Self {
        GradientParams {
            clamp: 0.1,
            scale_bias: 1.0,
            fuzzy_width: 1.0,
        }
    }
}

impl Default for BlurParams {
    /// The seed's 15 taps.
    fn default() -> Self {
        BlurParams {
            sigma: 2.5,
            taps: 15,
            depth_aware: false,
        }
    }
}

/// How a lighter places the sample directions of its transfer integrals.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ShSampling {
    /// Jittered strata of a square grid of the unit square (the seed's method; the count is rounded
    /// down to a square).
    Jittered,
    /// A Hammersley set with a random (Cranley–Patterson) shift.
    Hammersley,
}

/// What a lighter's transfer accounts for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ShTransfer {
    /// The clamped cosine alone (exact, no rays).
    Unshadowed,
    /// The clamped cosine times the visibility of the subtree's own geometry, traced.
    Shadowed,
}

/// The most SH bands a lighter may use on the GPU (64 coefficients).
pub const MAX_SH_ORDER: u32 = 8;

/// The sample counts per vertex a lighter may ask for.
pub const SH_SAMPLES: std::ops::RangeInclusive<u32> = 16..=65536;

/// How many lighters a frame lights with SH (those beyond, in traversal order, light nothing by SH).
pub const MAX_LIGHTERS: usize = 2;

/// The most interreflection bounces a lighter may ask for.
pub const MAX_SH_BOUNCES: u32 = 4;

/// A lighter (seed H6): attached to a group, it lights the group's subtree (static geometry) with
/// spherical harmonics. Specus precomputes each vertex's diffuse transfer vector of `order²`
/// coefficients in the group's frame, on worker threads beside rendering (a first pass from the
/// current sun direction alone, then the full integral, then `bounces` passes of interreflection),
/// and each frame shades a vertex by the dot product of its transfer with the light's coefficients:
/// the directional lights that light the group (colour times the basis at the direction towards
/// each) plus the sky, an environment around the subtree whose radiance depends on the elevation
/// in the world (`+z` up). Those lights' per-pixel direct terms are replaced by the SH term on the
/// subtree; point, spot and ambient lights are unaffected. Hiding the lighter node
/// (`SetSgNodeVisible`) switches SH off at once and keeps its coefficients.
///
/// The sky's three colours are given as the light an open face looking up would receive if the
/// whole sky had that colour (a radiance of `colour / π`): the radiance is
/// `(horizon + (sky - horizon) z) / π` above the horizon (`z` the elevation's sine) and
/// `ground / π` below. Equal colours make a uniform sky that gives an open upward face `sky`.
///
/// A texture node attached to the lighter is its environment map (seed H2), added to the sky: an
/// equirectangular (latitude-longitude) image of the world's surroundings, `+z` up, row 0 at the
/// zenith and the last row at the nadir, the azimuth going from `+x` towards `+y` across the
/// columns from the left edge. Each texel's linear rgb times [`LighterDesc::environment_scale`] is,
/// as for the sky's colours, the light an open face would receive from a whole sky of that value.
/// Specus projects it to SH once per image and order, in the world, and turns the coefficients
/// into the group's frame by an SH rotation each frame (turning the group re-projects nothing).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LighterDesc {
    /// Bands `1..=MAX_SH_ORDER` (`order²` coefficients per vertex); the seed used 4.
    pub order: u32,
    /// Sample directions per vertex, within [`SH_SAMPLES`].
    pub samples: u32,
    pub sampling: ShSampling,
    pub transfer: ShTransfer,
    /// Interreflection bounces, `0..=MAX_SH_BOUNCES` (seed H5): light bounced off the subtree's
    /// own surfaces, with each mesh's diffuse colour as its albedo per colour channel (light off a
    /// red wall arrives red; the transfer is then three vectors per vertex).
    pub bounces: u32,
    /// The longest edge a lit triangle keeps, metres in the lighter's frame (0: triangles as
    /// given). Larger ones are split (conforming longest-edge bisection) before the precompute,
    /// and the refined mesh is what is drawn, so that large flat geometry (a street plane, a wall)
    /// has vertices where shadows fall (seed H9). Finite and `>= 0`.
    pub max_edge: f32,
    /// The sky at the zenith, linear rgb (see above; 0: none).
    pub sky: [f32; 3],
    /// The sky at the horizon.
    pub horizon: [f32; 3],
    /// Below the horizon.
    pub ground: [f32; 3],
    /// The factor of the environment map's linear values (see above); finite and `>= 0`.
    pub environment_scale: f32,
    /// Seeds the sample sets (the same seed gives the same coefficients, whatever the threads).
    pub seed: u64,
}

impl Default for LighterDesc {
    /// Order 4 (the seed's), 1024 jittered samples, shadowed, no bounce, no subdivision, no sky; an
    /// attached environment map at its values (scale 1).
    fn default() -> Self {
        LighterDesc {
            order: 4,
            samples: 1024,
            sampling: ShSampling::Jittered,
            transfer: ShTransfer::Shadowed,
            bounces: 0,
            max_edge: 0.0,
            sky: [0.0; 3],
            horizon: [0.0; 3],
            ground: [0.0; 3],
            environment_scale: 1.0,
            seed: 1,
        }
    }
}

/// The description a `SetSgNode` gives; its variant must match the node's kind.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum SgNodeDesc {
    Group {
        transform: Transform,
    },
    Mesh {
        transform: Transform,
    },
    Material(MaterialDesc),
    Primitives(PrimitivesDesc),
    Texture(TextureDesc),
    Light(LightDesc),
    Camera(CameraDesc),
    Fog(FogDesc),
    Projector(ProjectorDesc),
    /// A texture node showing a camera's live view (render to texture).
    ViewTexture(ViewTextureDesc),
    Shadower(ShadowerDesc),
    Lighter(LighterDesc),
}

impl SgNodeDesc {
    pub fn kind(&self) -> SgNodeKind {
        match self {
            SgNodeDesc::Group { .. } => SgNodeKind::Group,
            SgNodeDesc::Mesh { .. } => SgNodeKind::Mesh,
            SgNodeDesc::Material(_) => SgNodeKind::Material,
            SgNodeDesc::Primitives(_) => SgNodeKind::Primitives,
            SgNodeDesc::Texture(_) => SgNodeKind::Texture,
            SgNodeDesc::Light(_) => SgNodeKind::Light,
            SgNodeDesc::Camera(_) => SgNodeKind::Camera,
            SgNodeDesc::Fog(_) => SgNodeKind::Fog,
            SgNodeDesc::Projector(_) => SgNodeKind::Projector,
            SgNodeDesc::ViewTexture(_) => SgNodeKind::Texture,
            SgNodeDesc::Shadower(_) => SgNodeKind::Shadower,
            SgNodeDesc::Lighter(_) => SgNodeKind::Lighter,
        }
    }
}

/// The scene-graph messages (seed S2: `UM_EMESS_TYPE_CREATESGNODE` and friends).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum SgMessage {
    CreateSgNode {
        id: NodeId,
        kind: SgNodeKind,
    },
    /// The description is boxed so that every message stays small on the bus.
    SetSgNode {
        id: NodeId,
        desc: Box<SgNodeDesc>,
    },
    InitializeSgNode {
        id: NodeId,
    },
    AttachSgNodeToSgNode {
        child: NodeId,
        parent: NodeId,
    },
    DetachSgNode {
        id: NodeId,
    },
    /// Shows or hides a node and its subtree without detaching it (a hidden node keeps its resources).
    SetSgNodeVisible {
        id: NodeId,
        visible: bool,
    },
    DeleteSgNode {
        id: NodeId,
    },
    /// The ultranaut takes the view (the desktop viewer's free camera): from now on the active
    /// camera's eye, target, up and lens are `view`, in the frame of the group that camera is
    /// attached to (so the ultranaut rides along with that cellula); `None` gives the view back to
    /// the camera node. The camera node itself is untouched, so its owner keeps moving it.
    SetUltranautView {
        view: Option<Box<CameraDesc>>,
    },
}

impl SgMessage {
    /// The description a `SetSgNode` carries.
    pub fn set_desc(&self) -> Option<&SgNodeDesc> {
        match self {
            SgMessage::SetSgNode { desc, .. } => Some(desc),
            _ => None,
        }
    }

    pub fn set_desc_mut(&mut self) -> Option<&mut SgNodeDesc> {
        match self {
            SgMessage::SetSgNode { desc, .. } => Some(desc),
            _ => None,
        }
    }

    pub fn kind_name(&self) -> &'static str {
        match self {
            SgMessage::CreateSgNode { .. } => "CreateSgNode",
            SgMessage::SetSgNode { .. } => "SetSgNode",
            SgMessage::InitializeSgNode { .. } => "InitializeSgNode",
            SgMessage::AttachSgNodeToSgNode { .. } => "AttachSgNodeToSgNode",
            SgMessage::DetachSgNode { .. } => "DetachSgNode",
            SgMessage::SetSgNodeVisible { .. } => "SetSgNodeVisible",
            SgMessage::DeleteSgNode { .. } => "DeleteSgNode",
            SgMessage::SetUltranautView { .. } => "SetUltranautView",
        }
    }
}
