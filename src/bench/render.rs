//! `ultraport bench render`: Specus drawing a generated city at 1920x1080 (seed G2, G3), a static
//! scene; then the moving city of channel 5's tabulae through the whole frame
//! ([`super::render_city`]).
//!
//! The city is built directly through the [`SceneGraph`] API: a 100 x 100 grid of buildings (10^4 mesh
//! nodes, each with its own material and primitives nodes) made from 20 distinct building meshes (boxes
//! whose walls and roof are subdivided into 3x3 or 4x4 quads, 90 or 160 triangles) and 4 materials,
//! about 1.1 million triangles, on a ground plane, lit by an ambient and a directional light; the camera
//! looks over the city from a corner, so part of it is culled. `--quick` times fewer frames of the same
//! scene.
//!
//! Metrics:
//! - `frame_build_submit_ms`: median thread CPU time of `Renderer::submit` (extraction, culling, the
//!   draw plan, per-instance data, encoding and `queue.submit`), uploads excluded (a warm-up frame
//!   uploads the meshes); target < 2 ms on one core. `frame_build_submit_wall_ms`: the same, wall clock.
//!   On wgpu's GL backend (Mesa llvmpipe here) `queue.submit` runs the driver, which rasterises in
//!   the calling thread's GL calls, so these include the driver's work.
//! - `frame_build_ms`: median wall time of Specus' own part, from the start of the frame to the
//!   finished command buffer (`RenderStats::build_ns`); `submit_ms`: of `queue.submit`
//!   (`RenderStats::submit_ns`).
//! - `gpu_frame_ms`: median wall time from the return of `submit` until the device is idle: the GPU's
//!   work on the frame (everything is submitted in one command buffer, so it starts at `submit`; on a
//!   synchronous GL driver it is already done, and the time is in `submit_ms`).
//! - `draw_calls`, `visible_objects`, `culled_objects`, `triangles`: the renderer's counters of a frame;
//!   `draw_call_ratio` = visible objects / draw calls (target >= 20).
//! - `speed_probe_ms`: median thread CPU time of the viewer's ultranaut speed probe on this city,
//!   `SceneGraph::pick_many` of five pixels (the centre and four points at 20% and 80% across): an
//!   extraction of the scene each time (nothing cached), the meshes no ray meets rejected by their
//!   bounding spheres, the others ray cast exactly in f64; `speed_probe_hits` how many rays hit.

use std::time::Instant;

use anyhow::{Result, anyhow};
use ermes::{
    AlphaMode, ApplyMode, CameraDesc, LightDesc, MaterialDesc, NodeId, PrimitivesDesc, SgNodeDesc,
    TextureCombine, Transform,
};
use specus::{Gpu, RenderSettings, Renderer, SceneGraph};

use super::Report;

const GRID: u32 = 100;
const SPACING: f64 = 30.0;
const DISTINCT_MESHES: u32 = 20;
const MATERIALS: u32 = 4;

/// Adds node `id` with `desc` under `parent` (create, set, initialize, attach).
fn add(sg: &mut SceneGraph, id: u32, desc: SgNodeDesc, parent: u32) -> Result<()> {
    sg.add_node(NodeId(id), desc, NodeId(parent))
        .map_err(|e| anyhow!("building the city: {e}"))
}

/// A grid of `s` x `s` quads spanning `origin + [0,1]² (u, v)`, facing `n`.
fn face(p: &mut PrimitivesDesc, origin: [f32; 3], u: [f32; 3], v: [f32; 3], n: [f32; 3], s: u32) {
    let base = p.positions.len() as u32;
    for j in 0..=s {
        for i in 0..=s {
            let (a, b) = (i as f32 / s as f32, j as f32 / s as f32);
            p.positions
                .push(std::array::from_fn(|k| origin[k] + a * u[k] + b * v[k]));
            p.normals.push(n);
            p.uvs.push([a, b]);
        }
    }
    let row = s + 1;
    for j in 0..s {
        for i in 0..s {
            let q = base + j * row + i;
            p.indices
                .extend([q, q + 1, q + row + 1, q, q + row + 1, q + row]);
        }
    }
}

/// Building mesh `k`: a `w` x `d` x `h` box on z = 0 with subdivided walls and roof (no floor).
fn building(k: u32) -> PrimitivesDesc {
    let w = 10.0 + (k % 5) as f32 * 3.0;
    let d = 10.0 + (k % 3) as f32 * 4.0;
    let h = 12.0 + k as f32 * 4.0;
    let s = if k < 14 { 3 } else { 4 };
    let (x0, y0) = (-w / 2.0, -d / 2.0);
    let mut p = PrimitivesDesc::default();
    face(
        &mut p,
        [x0, y0, 0.0],
        [w, 0.0, 0.0],
        [0.0, 0.0, h],
        [0.0, -1.0, 0.0],
        s,
    );
    face(
        &mut p,
        [-x0, y0, 0.0],
        [0.0, d, 0.0],
        [0.0, 0.0, h],
        [1.0, 0.0, 0.0],
        s,
    );
    face(
        &mut p,
        [-x0, -y0, 0.0],
        [-w, 0.0, 0.0],
        [0.0, 0.0, h],
        [0.0, 1.0, 0.0],
        s,
    );
    face(
        &mut p,
        [x0, -y0, 0.0],
        [0.0, -d, 0.0],
        [0.0, 0.0, h],
        [-1.0, 0.0, 0.0],
        s,
    );
    face(
        &mut p,
        [x0, y0, h],
        [w, 0.0, 0.0],
        [0.0, d, 0.0],
        [0.0, 0.0, 1.0],
        s,
    );
    p
}

fn material(m: u32) -> MaterialDesc {
    let c = [0.55 + 0.1 * m as f32, 0.5, 0.45 + 0.05 * m as f32];
    MaterialDesc {
        ambient: c,
        diffuse: [c[0], c[1], c[2], 1.0],
        specular: [0.1; 3],
        emissive: [0.0; 3],
        shininess: 12.0,
        apply_mode: ApplyMode::Modulate,
        combine: TextureCombine::Modulate,
        alpha: AlphaMode::Opaque,
        lit_vertex_colors: false,
    }
}

/// The city scene; returns it with its number of building mesh nodes.
fn city() -> Result<(SceneGraph, u32)> {
    let mut sg = SceneGraph::new();
    let half = f64::from(GRID) * SPACING / 2.0;
    let camera = CameraDesc {
        eye: [-half - 200.0, -half - 200.0, 350.0],
        target: [0.0, 0.0, 0.0],
        up: [0.0, 0.0, 1.0],
        fov_y_deg: 60.0,
        near: 1.0,
        far: 6000.0,
    };
    add(&mut sg, 1, SgNodeDesc::Camera(camera), 0)?;
    let ambient = LightDesc::Ambient { color: [0.3; 3] };
    add(&mut sg, 2, SgNodeDesc::Light(ambient), 0)?;
    let sun = LightDesc::Directional {
        direction: [0.4, 0.6, -1.0],
        color: [0.8; 3],
    };
    add(&mut sg, 3, SgNodeDesc::Light(sun), 0)?;
    let meshes: Vec<PrimitivesDesc> = (0..DISTINCT_MESHES).map(building).collect();
    let mut ground = PrimitivesDesc::default();
    let g = half as f32 + 50.0;
    face(
        &mut ground,
        [-g, -g, 0.0],
        [2.0 * g, 0.0, 0.0],
        [0.0, 2.0 * g, 0.0],
        [0.0, 0.0, 1.0],
        1,
    );
    let mesh = |t: [f64; 3]| SgNodeDesc::Mesh {
        transform: Transform::from_translation(t),
    };
    add(&mut sg, 4, mesh([0.0; 3]), 0)?;
    add(&mut sg, 5, SgNodeDesc::Material(material(0)), 4)?;
    add(&mut sg, 6, SgNodeDesc::Primitives(ground), 4)?;
    let mut id = 100;
    for row in 0..GRID {
        let group = id;
        id += 1;
        let y = f64::from(row) * SPACING - half;
        add(
            &mut sg,
            group,
            SgNodeDesc::Group {
                transform: Transform::from_translation([0.0, y, 0.0]),
            },
            0,
        )?;
        for col in 0..GRID {
            let k = (row * 7 + col * 13) % DISTINCT_MESHES;
            let x = f64::from(col) * SPACING - half;
            add(&mut sg, id, mesh([x, 0.0, 0.0]), group)?;
            add(
                &mut sg,
                id + 1,
                SgNodeDesc::Material(material(k % MATERIALS)),
                id,
            )?;
            add(
                &mut sg,
                id + 2,
                SgNodeDesc::Primitives(meshes[k as usize].clone()),
                id,
            )?;
            id += 3;
        }
    }
    Ok((sg, GRID * GRID))
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

pub fn run(quick: bool) -> Result<Report> {
    let mut report = Report::new("render", quick);
    let gpu = Gpu::headless().map_err(|e| anyhow!("{e}"))?;
    report
        .machine
        .insert("adapter".into(), gpu.adapter_info().to_string());
    let t = Instant::now();
    let (scene, buildings) = city()?;
    report.metric("scene_build_s", t.elapsed().as_secs_f64());
    let mut renderer = Renderer::with_settings(&gpu, RenderSettings::new(1920, 1080))
        .map_err(|e| anyhow!("{e}"))?;
    report
        .machine
        .insert("msaa".into(), renderer.sample_count().to_string());
    // The warm-up frame uploads the 20 building meshes and the materials.
    let t = Instant::now();
    renderer.render(&gpu, &scene).map_err(|e| anyhow!("{e}"))?;
    report.metric("first_frame_s", t.elapsed().as_secs_f64());
    let reps = if quick { 3 } else { 15 };
    let (mut cpu, mut wall, mut gpu_ms) = (Vec::new(), Vec::new(), Vec::new());
    let (mut build, mut submit) = (Vec::new(), Vec::new());
    let mut stats = renderer.stats();
    for _ in 0..reps {
        let clock = cpu_time::ThreadTime::now();
        let t = Instant::now();
        stats = renderer.submit(&gpu, &scene).map_err(|e| anyhow!("{e}"))?;
        wall.push(t.elapsed().as_secs_f64() * 1e3);
        cpu.push(clock.elapsed().as_secs_f64() * 1e3);
        build.push(stats.build_ns as f64 / 1e6);
        submit.push(stats.submit_ns as f64 / 1e6);
        let t = Instant::now();
        renderer
            .wait_idle(&gpu)
            .map_err(|e| anyhow!("waiting for the GPU: {e}"))?;
        gpu_ms.push(t.elapsed().as_secs_f64() * 1e3);
    }
    report.metric("buildings", f64::from(buildings));
    report.metric("frame_build_submit_ms", median(cpu));
    report.metric("frame_build_submit_wall_ms", median(wall));
    report.metric("frame_build_ms", median(build));
    report.metric("submit_ms", median(submit));
    report.metric("gpu_frame_ms", median(gpu_ms));
    report.metric("draw_calls", stats.draws as f64);
    report.metric("visible_objects", stats.visible_objects as f64);
    report.metric("culled_objects", stats.culled_objects as f64);
    report.metric("triangles", stats.triangles as f64);
    report.metric(
        "draw_call_ratio",
        stats.visible_objects as f64 / stats.draws.max(1) as f64,
    );
    let probes = crate::view::ultranaut::speed_probes(1920, 1080);
    let (mut probe_ms, mut hits) = (Vec::new(), 0);
    for _ in 0..reps {
        let clock = cpu_time::ThreadTime::now();
        let picks = scene.pick_many(&probes, 1920, 1080)?;
        probe_ms.push(clock.elapsed().as_secs_f64() * 1e3);
        hits = picks.iter().flatten().count();
    }
    report.metric("speed_probe_ms", median(probe_ms));
    report.metric("speed_probe_hits", hits as f64);
    report.notes.push(format!(
        "{reps} frames at 1920x1080 after one warm-up frame; resident meshes {}",
        stats.resident_primitives
    ));
    drop(renderer);
    super::render_city::run(&mut report, &gpu, quick)?;
    Ok(report)
}
