//! GPU-side uniform layouts (matching `shaders/mesh.wgsl`) and the camera-relative matrix math.
//!
//! Camera-relative rendering: the eye is the origin of the space the GPU sees. Each model matrix is
//! composed in f64 as `translate(-eye) * world` and only then cast to f32, so a scene 1.5e11 m from
//! the world origin renders as precisely as one at the origin.

use bytemuck::{Pod, Zeroable};
use ermes::{AlphaMode, ApplyMode, FogDesc, FogMode, LightDesc, MaterialDesc};
use glam::{DMat3, DMat4, DVec3, DVec4, Mat4, Vec4};

use super::sh_lighting::{MAX_SH_COEFFS, ShSlot};
use crate::scene::{ExtractedCamera, ExtractedLight, ExtractedProjector};

/// Directional, point and spot lights beyond this many (in traversal order) are ignored; ambient
/// lights are summed, unlimited.
pub const MAX_LIGHTS: usize = 8;

/// Light kinds as the shader numbers them (`LightGpu::position.w`).
const KIND_DIRECTIONAL: f32 = 0.0;
const KIND_POINT: f32 = 1.0;
const KIND_SPOT: f32 = 2.0;

/// One non-ambient light, camera-relative.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct LightGpu {
    /// xyz: camera-relative position (point, spot); w: kind (0 directional, 1 point, 2 spot).
    pub position: [f32; 4],
    /// xyz: unit direction from the light towards the scene (directional, spot); w: cos(cutoff).
    pub direction: [f32; 4],
    /// rgb: colour; w: spot exponent.
    pub color: [f32; 4],
    /// Constant, linear, quadratic attenuation; w unused.
    pub attenuation: [f32; 4],
}

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct FrameUniforms {
    pub view_proj: [[f32; 4]; 4],
    /// rgb of each ambient light slot.
    pub ambients: [[f32; 4]; MAX_LIGHTS],
    /// x: non-ambient lights in use; y: ambient lights in use.
    pub counts: [u32; 4],
    pub lights: [LightGpu; MAX_LIGHTS],
    /// Camera-relative world -> the projector's clip space (reversed Z, square frustum).
    pub projector: [[f32; 4]; 4],
    /// x: the projector's apply mode; y: 1 when there is a projector with a texture.
    pub projector_mode: [u32; 4],
    pub shadowers: [super::shadow::ShadowerGpu; ermes::MAX_SHADOWERS],
    /// x: shadowers in use; y: 1 when the shadow mask holds this view's gradient visibility.
    pub shadow: [u32; 4],
    /// xyz: the camera's unit view direction (cascades are chosen by the distance along it).
    pub view_dir: [f32; 4],
    /// x: the lighters whose transfer is ready (bit per lighter slot); y, z: the light slots whose
    /// direct term lighter 0, 1 replaces by SH.
    pub sh: [u32; 4],
    /// Each lighter's light vector (rgb per coefficient), [`MAX_SH_COEFFS`] per lighter.
    pub sh_light: [[f32; 4]; ermes::MAX_LIGHTERS * MAX_SH_COEFFS],
}

/// Where a frame's light goes in the uniforms: an ambient slot or a light slot (each at most
/// [`MAX_LIGHTS`]; lights beyond are ignored).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum LightSlot {
    Ambient(usize),
    Light(usize),
}

/// The slot of each of the frame's lights, in order.
pub(crate) fn light_slots(lights: &[ExtractedLight]) -> Vec<Option<LightSlot>> {
    let (mut a, mut n) = (0, 0);
    lights
        .iter()
        .map(|l| match l.light {
            LightDesc::Ambient { .. } if a < MAX_LIGHTS => {
                a += 1;
                Some(LightSlot::Ambient(a - 1))
            }
            LightDesc::Ambient { .. } => None,
            _ if n < MAX_LIGHTS => {
                n += 1;
                Some(LightSlot::Light(n - 1))
            }
            _ => None,
        })
        .collect()
}

/// The shader's masks of a drawable's lights (its extraction `light_mask` mapped to slots):
/// `(light slots, ambient slots)`.
pub(crate) fn slot_masks(light_mask: u64, slots: &[Option<LightSlot>]) -> (u32, u32) {
    let (mut lights, mut ambients) = (0u32, 0u32);
    for (i, s) in slots.iter().enumerate() {
        let on = i >= 64 || (light_mask >> i) & 1 == 1;
        match (on, s) {
            (true, Some(LightSlot::Light(k))) => lights |= 1 << k,
            (true, Some(LightSlot::Ambient(k))) => ambients |= 1 << k,
            _ => {}
        }
    }
    (lights, ambients)
}

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct MaterialUniforms {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emissive: [f32; 4],
    pub flags: [u32; 4],
    /// x: how texture 1 combines with texture 0 ([`ermes::TextureCombine::index`]).
    pub combine: [u32; 4],
    /// x: a normal map in slot 7, y: an emissive map in slot 6, z: an occlusion map in slot 5
    /// (1 each when present); w: vertex colours multiply the lit colour (1) instead of replacing
    /// lighting.
    pub maps: [u32; 4],
    /// x: the normal map's XY scale, y: the occlusion map's strength.
    pub map_params: [f32; 4],
    /// x: 1 with a metallic-roughness map in slot 4; y, z: its metallic and roughness factors.
    pub metal_rough: [f32; 4],
    /// The UVs texture slot k samples: rows `2k` and `2k + 1` of its 2x3 transform in xyz
    /// ([`ermes::UvMapping::matrix`]), the UV set in `w` of row `2k`.
    pub uv: [[f32; 4]; 2 * ermes::MAX_TEXTURE_LAYERS],
}

/// The surface maps a material has ([`ermes::TextureRole`]): their parameters.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(crate) struct SurfaceMaps {
    /// The normal map's scale.
    pub normal: Option<f32>,
    pub emissive: bool,
    /// The occlusion map's strength.
    pub occlusion: Option<f32>,
    /// The metallic-roughness map's factors (metallic, roughness).
    pub metallic_roughness: Option<(f32, f32)>,
}

/// One instance of a batch (an element of the instance storage buffer).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct InstanceGpu {
    pub model: [[f32; 4]; 4],
    pub normal: [[f32; 4]; 4],
    /// x: vertex colours (lighting off) in bit 0, the material's slot in the material table above;
    /// y: fog mode (0 none, 1 linear, 2 exp, 3 exp2) in bits 0..8,
    /// bit 8 set when the frame's projector projects onto it, bits 16..20 the shadowers whose
    /// subtree it is in; z: the light
    /// slots that light it (bit mask); w: the ambient slots.
    pub flags: [u32; 4],
    /// x: start (linear) or density (exp, exp2); y: end (linear).
    pub fog: [f32; 4],
    /// rgb: fog colour.
    pub fog_color: [f32; 4],
    /// x: the first float of its SH coefficients; y: coefficients per transfer vector (0: not lit
    /// by SH); z: its lighter's slot; w: transfer vectors per vertex (1, or 3: red, green, blue).
    pub sh: [u32; 4],
}

impl MaterialUniforms {
    /// The uniforms of a material with `layers` colour textures (0..=8; 0..=4 with maps), the
    /// surface maps `maps` and the UV mapping of each texture slot.
    pub fn new(
        m: &MaterialDesc,
        layers: u32,
        maps: &SurfaceMaps,
        slot_uvs: &[ermes::UvMapping; ermes::MAX_TEXTURE_LAYERS],
    ) -> Self {
        let mut uv = [[0.0; 4]; 2 * ermes::MAX_TEXTURE_LAYERS];
        for (k, mapping) in slot_uvs.iter().enumerate() {
            let [r0, r1] = mapping.matrix();
            uv[2 * k] = [r0[0], r0[1], r0[2], mapping.set as f32];
            uv[2 * k + 1] = [r1[0], r1[1], r1[2], 0.0];
        }
        let v3 = |c: [f32; 3], w: f32| [c[0], c[1], c[2], w];
        let mode: ApplyMode = m.apply_mode;
        // flags.z: 1 when alpha-masked, with the cutoff in emissive.w; flags.w: 1 when blended (the
        // fragment's alpha is written for the blend pipeline; otherwise alpha is 1).
        let (mask, cutoff) = match m.alpha {
            AlphaMode::Mask { cutoff } => (1, cutoff),
            AlphaMode::Opaque | AlphaMode::Blend => (0, 0.0),
        };
        let blend = u32::from(matches!(m.alpha, AlphaMode::Blend));
        MaterialUniforms {
            ambient: v3(m.ambient, 0.0),
            diffuse: m.diffuse,
            specular: v3(m.specular, m.shininess),
            emissive: v3(m.emissive, cutoff),
            flags: [mode.index(), layers, mask, blend],
            combine: [m.combine.index(), 0, 0, 0],
            maps: [
                u32::from(maps.normal.is_some()),
                u32::from(maps.emissive),
                u32::from(maps.occlusion.is_some()),
                u32::from(m.lit_vertex_colors),
            ],
            map_params: [
                maps.normal.unwrap_or(1.0),
                maps.occlusion.unwrap_or(0.0),
                0.0,
                0.0,
            ],
            metal_rough: match maps.metallic_roughness {
                Some((m, r)) => [1.0, m, r, 0.0],
                None => [0.0; 4],
            },
            uv,
        }
    }
}

/// Reversed-Z right-handed perspective (near → depth 1, far → depth 0), wgpu clip space.
pub(crate) fn perspective_reversed_z(fov_y_rad: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let f = 1.0 / (0.5 * fov_y_rad).tan();
    let r = near / (far - near);
    Mat4::from_cols(
        Vec4::new(f / aspect, 0.0, 0.0, 0.0),
        Vec4::new(0.0, f, 0.0, 0.0),
        Vec4::new(0.0, 0.0, r, -1.0),
        Vec4::new(0.0, 0.0, r * far, 0.0),
    )
}

/// A right-handed view matrix for an eye at the origin looking along `dir` (camera-relative space).
pub(crate) fn view_from_origin(dir: DVec3, up: DVec3) -> DMat4 {
    let f = dir.normalize();
    let s = f.cross(up).normalize();
    let u = s.cross(f);
    DMat4::from_cols(
        DVec4::new(s.x, u.x, -f.x, 0.0),
        DVec4::new(s.y, u.y, -f.y, 0.0),
        DVec4::new(s.z, u.z, -f.z, 0.0),
        DVec4::W,
    )
}

/// The frame uniforms: camera-relative view-projection, the lights and the projector.
pub(crate) fn frame_uniforms(
    cam: &ExtractedCamera,
    lights: &[ExtractedLight],
    projector: Option<&ExtractedProjector>,
    aspect: f32,
) -> FrameUniforms {
    // The view looks from the origin (the eye) along the f64 direction, cast only once relative.
    let view = view_from_origin(cam.target - cam.eye, cam.up).as_mat4();
    let proj = perspective_reversed_z(cam.fov_y_deg.to_radians(), aspect, cam.near, cam.far);
    let mut u = FrameUniforms::zeroed();
    u.view_proj = (proj * view).to_cols_array_2d();
    let forward = (cam.target - cam.eye).normalize_or_zero().as_vec3();
    u.view_dir = [forward.x, forward.y, forward.z, 0.0];
    let (mut n, mut a) = (0u32, 0u32);
    for (l, slot) in lights.iter().zip(light_slots(lights)) {
        match (slot, l.light) {
            (Some(LightSlot::Ambient(k)), LightDesc::Ambient { color }) => {
                u.ambients[k] = [color[0], color[1], color[2], 0.0];
                a += 1;
            }
            (Some(LightSlot::Light(k)), light) => {
                u.lights[k] = light_gpu(&light, cam.eye);
                n += 1;
            }
            _ => {}
        }
    }
    u.counts = [n, a, 0, 0];
    if let Some(p) = projector.filter(|p| p.texture.is_some()) {
        // From the camera-relative position to the projector's: add (camera eye - projector eye),
        // computed in f64 and cast once.
        let v = &p.view;
        let shift = DMat4::from_translation(cam.eye - v.eye);
        let view = view_from_origin(v.target - v.eye, v.up) * shift;
        let proj = perspective_reversed_z(v.fov_y_deg.to_radians(), 1.0, v.near, v.far);
        u.projector = (proj * view.as_mat4()).to_cols_array_2d();
        u.projector_mode = [p.apply_mode.index(), 1, 0, 0];
    }
    u
}

/// A non-ambient light for the shader: positions made relative to the eye in f64, then cast.
fn light_gpu(l: &LightDesc, eye: DVec3) -> LightGpu {
    let v4 = |v: [f32; 3], w: f32| [v[0], v[1], v[2], w];
    let rel = |p: [f64; 3]| (DVec3::from(p) - eye).as_vec3().to_array();
    match *l {
        LightDesc::Directional { direction, color } => LightGpu {
            position: [0.0, 0.0, 0.0, KIND_DIRECTIONAL],
            direction: v4(direction, 0.0),
            color: v4(color, 0.0),
            attenuation: [1.0, 0.0, 0.0, 0.0],
        },
        LightDesc::Point {
            position,
            color,
            attenuation,
        } => LightGpu {
            position: v4(rel(position), KIND_POINT),
            direction: [0.0, 0.0, -1.0, -1.0],
            color: v4(color, 0.0),
            attenuation: v4(attenuation, 0.0),
        },
        LightDesc::Spot {
            position,
            direction,
            color,
            cutoff_deg,
            exponent,
            attenuation,
        } => LightGpu {
            position: v4(rel(position), KIND_SPOT),
            direction: v4(direction, cutoff_deg.to_radians().cos()),
            color: v4(color, exponent),
            attenuation: v4(attenuation, 0.0),
        },
        LightDesc::Ambient { .. } => LightGpu::zeroed(),
    }
}

/// The fog fields of an instance: (mode, params, colour).
fn fog_gpu(fog: Option<&FogDesc>) -> (u32, [f32; 4], [f32; 4]) {
    let Some(f) = fog else {
        return (0, [0.0; 4], [0.0; 4]);
    };
    let (mode, a, b) = match f.mode {
        FogMode::Linear { start, end } => (1, start, end),
        FogMode::Exp { density } => (2, density, 0.0),
        FogMode::Exp2 { density } => (3, density, 0.0),
    };
    (
        mode,
        [a, b, 0.0, 0.0],
        [f.color[0], f.color[1], f.color[2], 0.0],
    )
}

/// What an instance's flags say besides its matrices.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct InstanceState<'a> {
    pub vertex_colors: bool,
    /// Its material's slot in the material table.
    pub material: u32,
    pub fog: Option<&'a FogDesc>,
    /// (light slots, ambient slots) that light it.
    pub slots: (u32, u32),
    pub projected: bool,
    pub shadowers: u8,
    pub sh: Option<ShSlot>,
}

/// One instance: the model matrix made relative to the eye in f64, then cast to f32, and its fog.
/// An instance's model matrix relative to `eye` and its normal matrix (the inverse transpose of the
/// linear part; the identity for a degenerate one), as the GPU takes them.
pub(crate) fn instance_matrices(world: &DMat4, eye: DVec3) -> ([[f32; 4]; 4], [[f32; 4]; 4]) {
    let rel = DMat4::from_translation(-eye) * *world;
    let linear = DMat3::from_mat4(*world);
    let normal = if linear.determinant().abs() > 1e-300 {
        DMat4::from_mat3(linear.inverse().transpose())
    } else {
        DMat4::IDENTITY
    };
    (
        rel.as_mat4().to_cols_array_2d(),
        normal.as_mat4().to_cols_array_2d(),
    )
}

pub(crate) fn instance_gpu(world: &DMat4, eye: DVec3, state: InstanceState<'_>) -> InstanceGpu {
    let InstanceState {
        vertex_colors,
        material,
        fog,
        slots: (light_slots, ambient_slots),
        projected,
        shadowers,
        sh,
    } = state;
    let (model, normal) = instance_matrices(world, eye);
    let (fog_mode, fog, fog_color) = fog_gpu(fog);
    InstanceGpu {
        model,
        normal,
        flags: [
            u32::from(vertex_colors) | (material << 1),
            fog_mode | (u32::from(projected) << 8) | (u32::from(shadowers & 0xf) << 16),
            light_slots,
            ambient_slots,
        ],
        fog,
        fog_color,
        sh: sh.map_or([0; 4], |s| [s.base, s.count, s.lighter, s.channels]),
    }
}
