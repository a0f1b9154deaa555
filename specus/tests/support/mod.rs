//! Shared helpers of the Specus render tests that check pixels against CPU formulas: building a
//! scene from messages, a flat quad, the exact ray through a pixel centre of the camera, and the
//! comparison of a frame with its reference image under the workspace's FLIP harness.

#![allow(dead_code)]

#[path = "../../../tests/support/image_compare.rs"]
pub mod image_compare;

use std::path::PathBuf;

use ermes::{
    AlphaMode, ApplyMode, CameraDesc, MaterialDesc, NodeId, PrimitivesDesc, SgNodeDesc,
    TextureCombine, Transform,
};
use glam::DVec3;
use specus::{FrameImage, Gpu, RenderSettings, Renderer, SceneGraph};

pub const W: u32 = 160;
pub const H: u32 = 120;

pub fn gpu() -> Gpu {
    match Gpu::headless() {
        Ok(g) => g,
        Err(e) => panic!("{e}"),
    }
}

/// Create, set, initialize and attach node `id` under `parent`.
pub fn node(sg: &mut SceneGraph, id: u32, desc: SgNodeDesc, parent: u32) {
    if let Err(e) = sg.add_node(NodeId(id), desc, NodeId(parent)) {
        panic!("{e}");
    }
}

/// A square of side `2 * half` in the plane z = 0, normal +Z, counter-clockwise seen from above.
pub fn quad(half: f32) -> PrimitivesDesc {
    PrimitivesDesc {
        topology: ermes::Topology::Triangles,
        positions: vec![
            [-half, -half, 0.0],
            [half, -half, 0.0],
            [half, half, 0.0],
            [-half, half, 0.0],
        ],
        normals: vec![[0.0, 0.0, 1.0]; 4],
        uvs: vec![[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]],
        colors: Vec::new(),
        indices: vec![0, 1, 2, 0, 2, 3],
        tangents: Vec::new(),
        uvs1: Vec::new(),
    }
}

/// A matte material of the given diffuse colour and opacity, no ambient, specular or emission.
pub fn matte(diffuse: [f32; 4]) -> MaterialDesc {
    MaterialDesc {
        ambient: [0.0; 3],
        diffuse,
        specular: [0.0; 3],
        emissive: [0.0; 3],
        shininess: 16.0,
        apply_mode: ApplyMode::Modulate,
        combine: TextureCombine::Modulate,
        alpha: AlphaMode::Opaque,
        lit_vertex_colors: false,
    }
}

/// A mesh element under `parent` at `at`: mesh `id`, material `id + 1`, primitives `id + 2`.
pub fn element(
    sg: &mut SceneGraph,
    id: u32,
    parent: u32,
    at: [f64; 3],
    material: MaterialDesc,
    prims: PrimitivesDesc,
) {
    node(
        sg,
        id,
        SgNodeDesc::Mesh {
            transform: Transform::from_translation(at),
        },
        parent,
    );
    node(sg, id + 1, SgNodeDesc::Material(material), id);
    node(sg, id + 2, SgNodeDesc::Primitives(prims), id);
}

/// Renders one frame without MSAA (each pixel is shaded exactly at its centre).
pub fn render_single_sample(gpu: &Gpu, sg: &SceneGraph) -> FrameImage {
    let settings = RenderSettings {
        msaa: 1,
        ..RenderSettings::new(W, H)
    };
    let mut r = Renderer::with_settings(gpu, settings).expect("renderer");
    r.render(gpu, sg).expect("render")
}

/// The world-space unit ray through the centre of pixel (x, y) of a `W`x`H` frame (the renderer's
/// right-handed view and symmetric perspective).
pub fn pixel_ray(cam: &CameraDesc, x: u32, y: u32) -> DVec3 {
    let eye = DVec3::from(cam.eye);
    let f = (DVec3::from(cam.target) - eye).normalize();
    let s = f.cross(DVec3::from(cam.up.map(f64::from))).normalize();
    let u = s.cross(f);
    let t = (0.5 * f64::from(cam.fov_y_deg).to_radians()).tan();
    let aspect = f64::from(W) / f64::from(H);
    let nx = (f64::from(x) + 0.5) / f64::from(W) * 2.0 - 1.0;
    let ny = 1.0 - (f64::from(y) + 0.5) / f64::from(H) * 2.0;
    (f + s * (nx * t * aspect) + u * (ny * t)).normalize()
}

/// Where the ray through pixel (x, y) meets the plane z = `z` (in front of the eye), if it does.
pub fn pixel_on_plane(cam: &CameraDesc, x: u32, y: u32, z: f64) -> Option<DVec3> {
    let d = pixel_ray(cam, x, y);
    let eye = DVec3::from(cam.eye);
    let t = (z - eye.z) / d.z;
    (t.is_finite() && t > 0.0).then(|| eye + d * t)
}

/// The sRGB byte the frame stores for a linear value (the target's encoding).
pub fn encode(l: f64) -> u8 {
    specus::render::linear_to_srgb(l as f32)
}

/// Reference-image thresholds: those of the channel playback tests (far below what a wrong formula
/// or a moved object costs).
pub const THRESHOLDS: image_compare::Thresholds = image_compare::Thresholds {
    mean: 0.01,
    p99: 0.25,
    window_mean: 0.1,
    strong_pixels: 64,
};

/// Compares `frame` with `specus/tests/reference/<name>.png` under FLIP; on failure the harness writes
/// `<name>-actual.png` and `<name>-diff.png` beside it. `ULTRAPORT_UPDATE_REFERENCES=1` adopts the
/// frame as the reference.
pub fn check_reference(frame: &FrameImage, name: &str) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/reference")
        .join(format!("{name}.png"));
    let Some(img) = image::RgbaImage::from_raw(frame.width, frame.height, frame.rgba8.clone())
    else {
        panic!("{name}: frame buffer does not match its size");
    };
    if let Err(e) = image_compare::check_image(&img, &path, THRESHOLDS) {
        panic!("{e}");
    }
}
