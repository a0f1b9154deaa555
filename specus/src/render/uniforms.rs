//! GPU-side uniform layouts (matching `shaders/mesh.wgsl`) and the camera-relative matrix math.
//!
//! Camera-relative rendering: the eye is the origin of the space the GPU sees. Each model matrix is
//! composed in f64 as `translate(-eye) * world` and only then cast to f32, so a scene 1.5e11 m from
//! the world origin renders as precisely as one at the origin.

use bytemuck::{Pod, Zeroable};
use ermes::{AlphaMode, ApplyMode, LightDesc, MaterialDesc};
use glam::{DMat3, DMat4, DVec3, DVec4, Mat4, Vec4};

use crate::scene::{ExtractedCamera, ExtractedLight};

/// Directional lights beyond this many are ignored (ambient lights are summed, unlimited).
pub const MAX_LIGHTS: usize = 8;

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct DirLightGpu {
    pub direction: [f32; 4],
    pub color: [f32; 4],
}

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct FrameUniforms {
    pub view_proj: [[f32; 4]; 4],
    pub ambient: [f32; 4],
    pub counts: [u32; 4],
    pub lights: [DirLightGpu; MAX_LIGHTS],
}

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct MaterialUniforms {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emissive: [f32; 4],
    pub flags: [u32; 4],
}

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct DrawUniforms {
    pub model: [[f32; 4]; 4],
    pub normal: [[f32; 4]; 4],
    pub flags: [u32; 4],
}

impl MaterialUniforms {
    pub fn new(m: &MaterialDesc, has_texture: bool) -> Self {
        let v3 = |c: [f32; 3], w: f32| [c[0], c[1], c[2], w];
        let mode: ApplyMode = m.apply_mode;
        // flags.z: 1 when alpha-masked, with the cutoff in emissive.w (Blend draws opaque for now).
        let (mask, cutoff) = match m.alpha {
            AlphaMode::Mask { cutoff } => (1, cutoff),
            AlphaMode::Opaque | AlphaMode::Blend => (0, 0.0),
        };
        MaterialUniforms {
            ambient: v3(m.ambient, 0.0),
            diffuse: m.diffuse,
            specular: v3(m.specular, m.shininess),
            emissive: v3(m.emissive, cutoff),
            flags: [mode.index(), u32::from(has_texture), mask, 0],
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

/// The frame uniforms: camera-relative view-projection and the lights.
pub(crate) fn frame_uniforms(
    cam: &ExtractedCamera,
    lights: &[ExtractedLight],
    aspect: f32,
) -> FrameUniforms {
    // The view looks from the origin (the eye) along the f64 direction, cast only once relative.
    let view = view_from_origin(cam.target - cam.eye, cam.up).as_mat4();
    let proj = perspective_reversed_z(cam.fov_y_deg.to_radians(), aspect, cam.near, cam.far);
    let mut u = FrameUniforms::zeroed();
    u.view_proj = (proj * view).to_cols_array_2d();
    let mut ambient = [0.0f32; 3];
    let mut n = 0;
    for l in lights {
        match l.light {
            LightDesc::Ambient { color } => {
                (0..3).for_each(|i| ambient[i] += color[i]);
            }
            LightDesc::Directional { direction, color } if n < MAX_LIGHTS => {
                u.lights[n] = DirLightGpu {
                    direction: [direction[0], direction[1], direction[2], 0.0],
                    color: [color[0], color[1], color[2], 0.0],
                };
                n += 1;
            }
            LightDesc::Directional { .. } => {}
        }
    }
    u.ambient = [ambient[0], ambient[1], ambient[2], 0.0];
    u.counts = [n as u32, 0, 0, 0];
    u
}

/// The per-draw uniforms: the model matrix made relative to the eye in f64, then cast to f32.
pub(crate) fn draw_uniforms(world: &DMat4, eye: DVec3, vertex_colors: bool) -> DrawUniforms {
    let rel = DMat4::from_translation(-eye) * *world;
    let linear = DMat3::from_mat4(*world);
    let normal = if linear.determinant().abs() > 1e-300 {
        DMat4::from_mat3(linear.inverse().transpose())
    } else {
        DMat4::IDENTITY
    };
    DrawUniforms {
        model: rel.as_mat4().to_cols_array_2d(),
        normal: normal.as_mat4().to_cols_array_2d(),
        flags: [u32::from(vertex_colors), 0, 0, 0],
    }
}
