//! `ultraport bench sh`, the start of a lit world through the renderer: the city of
//! [`super::sh_bake::city`] (about 100 000 vertices; `--quick` a smaller one) as a scene graph —
//! one mesh node per building and one for the ground, under a lighter of order 4 with 1024
//! jittered shadowed samples (`--quick` 256) and a low sun — drawn by a fresh `Renderer` in the
//! viewer's progressive mode (`sh_progressive`, its worker threads: every core but one), 640x360,
//! without an SH store.
//!
//! - `start.renderer_s`: creating the renderer (its pipelines: the viewer does it once, when its
//!   window opens, before any world).
//! - `start.first_shaded_s`: wall time from the world's first frame (`render` on the new scene
//!   graph) to the end of the first frame whose every SH vertex has a transfer (the frame the viewer
//!   shows lit everywhere): the extraction, the lighter's job (its meshes in the lighter's frame),
//!   the GPU uploads, the BVH build and the rough pass, and the frames drawn meanwhile;
//!   `start.first_frame_s` the first of those frames (with the read-back of its pixels), of which
//!   `start.first_frame_build_s` is the CPU build (extraction, the job's set-up, uploads, the draw
//!   plan and encoding); the rest is the GPU's (on the software rasteriser, most of it).
//! - `start.frames`: frames drawn until then; `start.vertices`: SH-lit vertices.
//!
//! The scene graph is built before the clock starts (a tabula's messages; FlightHelmet's
//! `world_to_first_shaded_s` measures that part through the Nucleus).

use std::time::Instant;

use anyhow::{Result, anyhow, bail};
use ermes::{
    CameraDesc, LightDesc, LighterDesc, MaterialDesc, NodeId, PrimitivesDesc, SgNodeDesc,
    ShSampling, ShTransfer, Transform,
};
use specus::{Gpu, RenderSettings, Renderer, SceneGraph};

use super::Report;

/// The city as a scene graph under a lighter (see the module doc).
fn scene(quick: bool) -> Result<(SceneGraph, usize)> {
    let (ground, face, samples) = if quick { (64, 6, 256) } else { (256, 14, 1024) };
    let meshes = super::sh_bake::city(ground, face);
    let mut sg = SceneGraph::new();
    let mut add = |id: u32, desc: SgNodeDesc, parent: u32| {
        sg.add_node(NodeId(id), desc, NodeId(parent))
            .map_err(|e| anyhow!("building the city: {e}"))
    };
    let camera = CameraDesc {
        eye: [-150.0, -130.0, 90.0],
        target: [0.0, 0.0, 0.0],
        up: [0.0, 0.0, 1.0],
        fov_y_deg: 50.0,
        near: 0.5,
        far: 2000.0,
    };
    add(1, SgNodeDesc::Camera(camera), 0)?;
    let sun = LightDesc::Directional {
        direction: [0.6, 0.45, -0.66],
        color: [1.0; 3],
    };
    add(2, SgNodeDesc::Light(sun), 0)?;
    let group = SgNodeDesc::Group {
        transform: Transform::IDENTITY,
    };
    add(10, group, 0)?;
    let lighter = LighterDesc {
        order: 4,
        samples,
        sampling: ShSampling::Jittered,
        transfer: ShTransfer::Shadowed,
        sky: [0.3, 0.35, 0.45],
        horizon: [0.3, 0.35, 0.45],
        ground: [0.1; 3],
        ..LighterDesc::default()
    };
    add(11, SgNodeDesc::Lighter(lighter), 10)?;
    let mut vertices = 0;
    for (k, m) in meshes.iter().enumerate() {
        let id = 100 + 3 * k as u32;
        let f = |v: &glam::DVec3| v.as_vec3().to_array();
        let p = PrimitivesDesc {
            positions: m.positions.iter().map(f).collect(),
            normals: m.normals.iter().map(f).collect(),
            indices: m.indices.clone(),
            ..PrimitivesDesc::default()
        };
        vertices += p.positions.len();
        let mesh = SgNodeDesc::Mesh {
            transform: Transform::IDENTITY,
        };
        add(id, mesh, 10)?;
        let grey = MaterialDesc {
            diffuse: [0.6, 0.6, 0.6, 1.0],
            ..MaterialDesc::default()
        };
        add(id + 1, SgNodeDesc::Material(grey), id)?;
        add(id + 2, SgNodeDesc::Primitives(p), id)?;
    }
    Ok((sg, vertices))
}

pub fn run(report: &mut Report, quick: bool) -> Result<()> {
    let gpu = Gpu::headless().map_err(|e| anyhow!("{e}"))?;
    let (sg, vertices) = scene(quick)?;
    let settings = RenderSettings {
        msaa: 1,
        sh_progressive: true,
        ..RenderSettings::new(640, 360)
    };
    let clock = Instant::now();
    let mut r = Renderer::with_settings(&gpu, settings).map_err(|e| anyhow!("{e}"))?;
    report.metric("start.renderer_s", clock.elapsed().as_secs_f64());
    let start = Instant::now();
    let mut frames = 0;
    loop {
        r.render(&gpu, &sg).map_err(|e| anyhow!("{e}"))?;
        frames += 1;
        if frames == 1 {
            report.metric("start.first_frame_s", start.elapsed().as_secs_f64());
        }
        let s = r.stats();
        if frames == 1 {
            report.metric("start.first_frame_build_s", s.build_ns as f64 * 1e-9);
        }
        if s.sh_vertices > 0 && s.sh_shaded >= s.sh_vertices {
            break;
        }
        if start.elapsed().as_secs() > 120 {
            bail!("the city was not shaded everywhere within 120 s");
        }
    }
    let first = start.elapsed().as_secs_f64();
    report.metric("start.first_shaded_s", first);
    report.metric("start.frames", f64::from(frames));
    report.metric("start.vertices", vertices as f64);
    report.notes.push(format!(
        "start: the city ({vertices} vertices) through a fresh renderer in progressive mode on {}: \
         first frame shaded everywhere {first:.3} s after the world's first frame ({frames} frames)",
        gpu.adapter_info()
    ));
    Ok(())
}
