//! SH lighting (seed H1, H6) through the renderer: a lighter over a ground grid with a roof above
//! it, lit by a slanted sun. Every ground pixel is compared with the CPU truth: the transfer of
//! each vertex by a high-sample reference (`specus::sh::shadowed`, 16 384 Hammersley samples
//! against a BVH of the same triangles), dotted with the sun's coefficients, clamped, and
//! interpolated over the grid's triangles as the rasteriser does. Then the sun moves (nothing is
//! re-baked, the shadow follows), and hiding the lighter switches SH off. An environment map
//! attached to the lighter lights the ground as its exact coefficients would, turned into the
//! group's frame.

use crate::support;

use ermes::{
    CameraDesc, LightDesc, LighterDesc, NodeId, PrimitivesDesc, SgMessage, SgNodeDesc, TextureDesc,
};
use glam::DVec3;
use specus::raycast::Bvh;
use specus::render::{RenderSettings, linear_to_srgb, srgb_to_linear};
use specus::sh::{Sampling, directional, samples, shade, shadowed};
use specus::{FrameImage, Renderer, SceneGraph};
use support::{H, W, element, gpu, matte, node, pixel_on_plane};

/// Vertices per side of the ground grid, its half side (m), the roof's centre, half side and height.
const K: usize = 11;
const HALF: f64 = 2.0;
const ROOF: [f64; 2] = [0.9, 0.0];
const ROOF_HALF: f64 = 0.35;
const ROOF_Z: f64 = 0.6;
const ORDER: usize = 4;

fn grid() -> PrimitivesDesc {
    let mut p = PrimitivesDesc::default();
    for j in 0..K {
        for i in 0..K {
            let s = |a: usize| (-HALF + 2.0 * HALF * a as f64 / (K - 1) as f64) as f32;
            p.positions.push([s(i), s(j), 0.0]);
            p.normals.push([0.0, 0.0, 1.0]);
            p.uvs.push([0.0, 0.0]);
        }
    }
    let k = K as u32;
    for j in 0..k - 1 {
        for i in 0..k - 1 {
            let v = j * k + i;
            p.indices.extend([v, v + 1, v + k + 1, v, v + k + 1, v + k]);
        }
    }
    p
}

fn roof() -> PrimitivesDesc {
    let h = ROOF_HALF as f32;
    let (x, y, z) = (ROOF[0] as f32, ROOF[1] as f32, ROOF_Z as f32);
    PrimitivesDesc {
        topology: ermes::Topology::Triangles,
        positions: vec![
            [x - h, y - h, z],
            [x + h, y - h, z],
            [x + h, y + h, z],
            [x - h, y + h, z],
        ],
        normals: vec![[0.0, 0.0, 1.0]; 4],
        uvs: vec![[0.0; 2]; 4],
        colors: Vec::new(),
        indices: vec![0, 1, 2, 0, 2, 3],
        tangents: Vec::new(),
        uvs1: Vec::new(),
    }
}

fn camera() -> CameraDesc {
    CameraDesc {
        eye: [0.0, -0.01, 6.0],
        target: [0.0, 0.0, 0.0],
        up: [0.0, 1.0, 0.0],
        fov_y_deg: 60.0,
        near: 0.1,
        far: 50.0,
    }
}

fn sun(direction: [f32; 3]) -> SgNodeDesc {
    SgNodeDesc::Light(LightDesc::Directional {
        direction,
        color: [1.0, 1.0, 1.0],
    })
}

/// Root: camera 1, sun 2; group 10 with lighter 11, ground 20 and roof 30.
fn scene(direction: [f32; 3]) -> SceneGraph {
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, SgNodeDesc::Camera(camera()), 0);
    node(&mut sg, 2, sun(direction), 0);
    node(
        &mut sg,
        10,
        SgNodeDesc::Group {
            transform: ermes::Transform::IDENTITY,
        },
        0,
    );
    let lighter = LighterDesc {
        samples: 4096,
        ..LighterDesc::default()
    };
    node(&mut sg, 11, SgNodeDesc::Lighter(lighter), 10);
    element(
        &mut sg,
        20,
        10,
        [0.0; 3],
        matte([0.8, 0.8, 0.8, 1.0]),
        grid(),
    );
    element(
        &mut sg,
        30,
        10,
        [0.0; 3],
        matte([0.8, 0.8, 0.8, 1.0]),
        roof(),
    );
    sg
}

/// Renders until the lighters' precompute is complete (at most a minute): the frame and the SH-lit
/// vertex count.
fn render_until_refined(
    gpu: &specus::Gpu,
    r: &mut Renderer,
    sg: &SceneGraph,
) -> (FrameImage, usize) {
    let start = std::time::Instant::now();
    loop {
        let frame = r.render(gpu, sg).expect("render");
        let stats = r.stats();
        // Shaded (rough or better) counts every refined vertex and no more than all.
        assert!(
            stats.sh_refined <= stats.sh_shaded && stats.sh_shaded <= stats.sh_vertices,
            "{stats:?}"
        );
        if stats.sh_progress() >= 1.0 {
            assert_eq!(stats.sh_shaded, stats.sh_vertices, "refined but not shaded");
            return (frame, stats.sh_vertices);
        }
        assert!(
            start.elapsed().as_secs() < 60,
            "SH precompute did not finish"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

/// [`render_until_refined`] for the scene of [`scene`]: the grid and the roof are lit.
fn render_refined(gpu: &specus::Gpu, r: &mut Renderer, sg: &SceneGraph) -> FrameImage {
    let (frame, vertices) = render_until_refined(gpu, r, sg);
    assert_eq!(vertices, K * K + 4);
    frame
}

/// Replaces the lighter of [`scene`] (node 11).
fn set_lighter(sg: &mut SceneGraph, lighter: LighterDesc) {
    sg.apply(&SgMessage::SetSgNode {
        id: NodeId(11),
        desc: Box::new(SgNodeDesc::Lighter(lighter)),
    })
    .expect("lighter");
}

/// The triangles of `p`, for a BVH.
fn triangles(p: &PrimitivesDesc) -> Vec<[glam::Vec3; 3]> {
    p.indices
        .chunks_exact(3)
        .map(|t| [t[0], t[1], t[2]].map(|i| glam::Vec3::from(p.positions[i as usize])))
        .collect()
}

/// The CPU truth of each ground vertex's shade under a sun travelling along `direction`.
fn vertex_shades(direction: [f32; 3]) -> Vec<f64> {
    let towards = -DVec3::from(direction.map(f64::from)).normalize();
    vertex_shades_under(&directional(ORDER, towards, 1.0))
}

/// The CPU truth of each ground vertex's shade under the light of coefficients `light` (in the
/// group's frame).
fn vertex_shades_under(light: &[f64]) -> Vec<f64> {
    let g = grid();
    let bvh = Bvh::build(&[triangles(&g), triangles(&roof())].concat()).expect("finite");
    let set = samples(Sampling::Hammersley, 16_384, 3);
    g.positions
        .iter()
        .map(|p| {
            let p = DVec3::from(p.map(f64::from));
            let t = shadowed(ORDER, p, DVec3::Z, &bvh, &set, 1e-4 * 32f64.sqrt());
            shade(&t, light).max(0.0)
        })
        .collect()
}

/// Compares every ground pixel (not hidden by the roof) with the truth interpolated over the grid;
/// returns the pixels compared and the worst linear difference.
fn compare(frame: &FrameImage, shades: &[f64], label: &str) -> (usize, f64) {
    let cam = camera();
    let eye = DVec3::from(cam.eye);
    let cell = 2.0 * HALF / (K - 1) as f64;
    let (mut n, mut worst) = (0, 0.0f64);
    for y in 0..H {
        for x in 0..W {
            let Some(p) = pixel_on_plane(&cam, x, y, 0.0) else {
                continue;
            };
            // Hidden by the roof: the view ray crosses its square.
            let q = eye + (p - eye) * ((eye.z - ROOF_Z) / eye.z);
            if (q.x - ROOF[0]).abs() <= ROOF_HALF + 0.05
                && (q.y - ROOF[1]).abs() <= ROOF_HALF + 0.05
            {
                continue;
            }
            let (u, v) = ((p.x + HALF) / cell, (p.y + HALF) / cell);
            let (i, j) = (u.floor(), v.floor());
            if i < 0.0 || j < 0.0 || i >= (K - 1) as f64 || j >= (K - 1) as f64 {
                continue;
            }
            let (fu, fv) = (u - i, v - j);
            let at = |a: usize, b: usize| shades[(j as usize + b) * K + i as usize + a];
            // Triangles (v, v+1, v+K+1) below the diagonal and (v, v+K+1, v+K) above.
            let s = if fu >= fv {
                (1.0 - fu) * at(0, 0) + (fu - fv) * at(1, 0) + fv * at(1, 1)
            } else {
                (1.0 - fv) * at(0, 0) + fu * at(1, 1) + (fv - fu) * at(0, 1)
            };
            let want = (0.8 * s).min(1.0);
            let px = frame.rgba8[((y * W + x) * 4) as usize];
            let got = f64::from(srgb_to_linear(px));
            let err = (got - want).abs();
            assert!(
                err <= 0.015,
                "{label}: pixel ({x}, {y}) at ({:.2}, {:.2}): {got:.3}, want {want:.3}",
                p.x,
                p.y
            );
            worst = worst.max(err);
            n += 1;
        }
    }
    (n, worst)
}

#[test]
fn a_lighter_shades_its_subtree_as_the_cpu_transfer_and_relights_without_rebaking() {
    let g = gpu();
    let slanted = [-0.6, 0.0, -0.8];
    let mut sg = scene(slanted);
    let settings = RenderSettings {
        msaa: 1,
        ..RenderSettings::new(W, H)
    };
    let mut r = Renderer::with_settings(&g, settings).expect("renderer");
    let frame = render_refined(&g, &mut r, &sg);
    let shades = vertex_shades(slanted);
    // The roof's shadow falls on the ground (vertex (0.4, 0) is in it, the corner in the open).
    let vertex = |x: f64, y: f64| {
        let cell = 2.0 * HALF / (K - 1) as f64;
        (((y + HALF) / cell).round() as usize) * K + ((x + HALF) / cell).round() as usize
    };
    assert!(
        shades[vertex(0.4, 0.0)] < 0.3,
        "{}",
        shades[vertex(0.4, 0.0)]
    );
    assert!(shades[vertex(-2.0, -2.0)] > 0.7);
    let (n, worst) = compare(&frame, &shades, "slanted sun");
    assert!(n > 4000, "{n} pixels compared");
    eprintln!("slanted sun: {n} pixels, worst {worst:.4}");

    // The sun moves: the coefficients stay (nothing re-baked), the shadow moves with it.
    let moved = [0.6, 0.3, -0.74];
    sg.apply(&SgMessage::SetSgNode {
        id: NodeId(2),
        desc: Box::new(sun(moved)),
    })
    .expect("set sun");
    let frame = r.render(&g, &sg).expect("render");
    assert_eq!(r.stats().sh_refined, K * K + 4, "moving the sun re-baked");
    let shades = vertex_shades(moved);
    assert!(shades[vertex(0.4, 0.0)] > 0.6);
    let (n, worst) = compare(&frame, &shades, "moved sun");
    eprintln!("moved sun: {n} pixels, worst {worst:.4}");

    // Hidden, the lighter lights nothing: the sun lights the ground per pixel, unshadowed.
    sg.apply(&SgMessage::SetSgNodeVisible {
        id: NodeId(11),
        visible: false,
    })
    .expect("hide");
    let frame = r.render(&g, &sg).expect("render");
    assert_eq!(r.stats().sh_vertices, 0);
    let towards = -DVec3::from(moved.map(f64::from)).normalize();
    let flat = vec![towards.z; K * K];
    compare(&frame, &flat, "lighter hidden");
}

/// Group 10 rotated and moved, so that its frame's composition rounds differently from every
/// camera frame.
fn turned_group() -> SgNodeDesc {
    SgNodeDesc::Group {
        transform: ermes::Transform {
            translation: [0.3, -0.7, 0.1],
            rotation: [0.0, 0.0, 0.198_669_33, 0.980_066_6],
            scale: [1.0; 3],
        },
    }
}

#[test]
fn a_moving_viewer_and_a_hidden_lighter_rebake_nothing() {
    let g = gpu();
    let mut sg = scene([-0.6, 0.0, -0.8]);
    sg.apply(&SgMessage::SetSgNode {
        id: NodeId(10),
        desc: Box::new(turned_group()),
    })
    .expect("turn group");
    // The camera rides in a group of its own (an ultranaut cellula): the frame is composed from it.
    sg.apply(&SgMessage::DeleteSgNode { id: NodeId(1) })
        .expect("delete camera");
    let rider = |x: f64| SgNodeDesc::Group {
        transform: ermes::Transform::from_translation([x, 0.013 * x, 0.0]),
    };
    node(&mut sg, 5, rider(0.0), 0);
    node(&mut sg, 1, SgNodeDesc::Camera(camera()), 5);
    let settings = RenderSettings {
        msaa: 1,
        sh_progressive: true,
        ..RenderSettings::new(W, H)
    };
    let mut r = Renderer::with_settings(&g, settings).expect("renderer");
    render_refined(&g, &mut r, &sg);
    let all = K * K + 4;
    for step in 1..6 {
        sg.apply(&SgMessage::SetSgNode {
            id: NodeId(5),
            desc: Box::new(rider(0.137 * f64::from(step))),
        })
        .expect("move rider");
        r.render(&g, &sg).expect("render");
        assert_eq!(
            r.stats().sh_refined,
            all,
            "step {step}: the viewer's motion re-baked"
        );
    }
    // Hidden and shown again, the lighter keeps its coefficients.
    for visible in [false, true] {
        sg.apply(&SgMessage::SetSgNodeVisible {
            id: NodeId(11),
            visible,
        })
        .expect("visibility");
        r.render(&g, &sg).expect("render");
    }
    assert_eq!(
        r.stats().sh_refined,
        all,
        "showing the lighter again re-baked"
    );
}

/// A red wall standing on the ground at x = 1, facing -x (4 vertices).
fn wall() -> PrimitivesDesc {
    PrimitivesDesc {
        topology: ermes::Topology::Triangles,
        positions: vec![
            [1.0, -1.5, 0.0],
            [1.0, 1.5, 0.0],
            [1.0, 1.5, 1.5],
            [1.0, -1.5, 1.5],
        ],
        normals: vec![[-1.0, 0.0, 0.0]; 4],
        uvs: vec![[0.0; 2]; 4],
        colors: Vec::new(),
        indices: vec![0, 1, 2, 0, 2, 3],
        tangents: Vec::new(),
        uvs1: Vec::new(),
    }
}

/// The linear rgb of the ground pixel nearest to `(x, y)`.
fn ground_rgb(frame: &FrameImage, x: f64, y: f64) -> [f64; 3] {
    let cam = camera();
    let mut best = (f64::INFINITY, [0.0; 3]);
    for py in 0..H {
        for px in 0..W {
            let Some(p) = pixel_on_plane(&cam, px, py, 0.0) else {
                continue;
            };
            let d = (p.x - x).hypot(p.y - y);
            if d < best.0 {
                let at = ((py * W + px) * 4) as usize;
                let c = [0, 1, 2].map(|k| f64::from(srgb_to_linear(frame.rgba8[at + k])));
                best = (d, c);
            }
        }
    }
    best.1
}

#[test]
fn a_bounce_off_a_red_wall_tints_the_ground_red() {
    // The sun lights the front of a red wall (albedo 0.9, 0.1, 0.1) and a grey ground; with one
    // bounce the ground beside the wall gets red light off it (one transfer vector per colour
    // channel through the shader), the far ground and a run without bounces stay grey.
    let g = gpu();
    let render = |bounces: u32| {
        let mut sg = scene([0.6, 0.0, -0.8]);
        sg.apply(&SgMessage::DeleteSgNode { id: NodeId(30) })
            .expect("no roof");
        set_lighter(
            &mut sg,
            LighterDesc {
                samples: 1024,
                bounces,
                ..LighterDesc::default()
            },
        );
        element(
            &mut sg,
            40,
            10,
            [0.0; 3],
            matte([0.9, 0.1, 0.1, 1.0]),
            wall(),
        );
        let settings = RenderSettings {
            msaa: 1,
            ..RenderSettings::new(W, H)
        };
        let mut r = Renderer::with_settings(&g, settings).expect("renderer");
        render_refined(&g, &mut r, &sg)
    };
    let redness = |c: [f64; 3]| c[0] / c[1].max(1e-6);
    let plain = render(0);
    let bounced = render(1);
    let (near, far) = ((0.6, 0.0), (-1.6, 0.0));
    for (x, y) in [near, far] {
        let c = ground_rgb(&plain, x, y);
        assert!(
            (redness(c) - 1.0).abs() < 0.01,
            "no bounce at ({x}, {y}): {c:?}"
        );
    }
    // The wall fills more of the near ground's sky than of the far ground's.
    let (n, f) = (
        ground_rgb(&bounced, near.0, near.1),
        ground_rgb(&bounced, far.0, far.1),
    );
    eprintln!("one bounce: by the wall {n:?}, far {f:?}");
    assert!(redness(n) > 1.05, "by the wall: {n:?}");
    assert!(
        redness(n) > redness(f) + 0.03,
        "by the wall {n:?}, far {f:?}"
    );
    assert!(redness(f) > 1.0, "far: {f:?}");
}

/// The ground as two triangles (four vertices), as a street plane comes.
fn plane() -> PrimitivesDesc {
    let h = HALF as f32;
    PrimitivesDesc {
        topology: ermes::Topology::Triangles,
        positions: vec![[-h, -h, 0.0], [h, -h, 0.0], [h, h, 0.0], [-h, h, 0.0]],
        normals: vec![[0.0, 0.0, 1.0]; 4],
        uvs: vec![[0.0; 2]; 4],
        colors: Vec::new(),
        indices: vec![0, 1, 2, 0, 2, 3],
        tangents: Vec::new(),
        uvs1: Vec::new(),
    }
}

#[test]
fn a_lighter_that_subdivides_puts_the_roofs_shadow_on_a_two_triangle_ground() {
    // Seed H9: per-vertex transfer on a ground of four vertices cannot show the roof's shadow;
    // with a longest edge of 0.1 m the lighter bakes and draws the subdivided ground, and every
    // sampled ground pixel matches the transfer computed at its own point.
    let g = gpu();
    let slanted = [-0.6, 0.0, -0.8];
    let render = |max_edge: f32| {
        let mut sg = scene(slanted);
        sg.apply(&SgMessage::DeleteSgNode { id: NodeId(20) })
            .expect("no grid");
        element(
            &mut sg,
            21,
            10,
            [0.0; 3],
            matte([0.8, 0.8, 0.8, 1.0]),
            plane(),
        );
        set_lighter(
            &mut sg,
            LighterDesc {
                samples: 1024,
                max_edge,
                ..LighterDesc::default()
            },
        );
        let settings = RenderSettings {
            msaa: 1,
            ..RenderSettings::new(W, H)
        };
        let mut r = Renderer::with_settings(&g, settings).expect("renderer");
        render_until_refined(&g, &mut r, &sg)
    };
    // The truth at a ground point: its own transfer (2048 Hammersley samples) against the plane
    // and the roof, dotted with the sun.
    let bvh = Bvh::build(&[triangles(&plane()), triangles(&roof())].concat()).expect("finite");
    let set = samples(Sampling::Hammersley, 2048, 3);
    let light = directional(ORDER, -DVec3::from(slanted.map(f64::from)).normalize(), 1.0);
    let truth = |p: DVec3| {
        let t = shadowed(ORDER, p, DVec3::Z, &bvh, &set, 1e-4);
        (0.8 * shade(&t, &light).max(0.0)).min(1.0)
    };
    let cam = camera();
    let eye = DVec3::from(cam.eye);
    // Every other pixel in each direction on the ground's inner part, not behind the roof.
    let worst = |frame: &FrameImage| {
        let (mut n, mut worst, mut sum) = (0, 0.0f64, 0.0);
        for y in (0..H).step_by(2) {
            for x in (0..W).step_by(2) {
                let Some(p) = pixel_on_plane(&cam, x, y, 0.0) else {
                    continue;
                };
                let q = eye + (p - eye) * ((eye.z - ROOF_Z) / eye.z);
                let behind_roof = (q.x - ROOF[0]).abs() <= ROOF_HALF + 0.05
                    && (q.y - ROOF[1]).abs() <= ROOF_HALF + 0.05;
                if behind_roof || p.x.abs() > HALF - 0.1 || p.y.abs() > HALF - 0.1 {
                    continue;
                }
                let got = f64::from(srgb_to_linear(frame.rgba8[((y * W + x) * 4) as usize]));
                let err = (got - truth(p)).abs();
                worst = worst.max(err);
                sum += err;
                n += 1;
            }
        }
        (n, worst, sum / f64::from(n.max(1)))
    };
    let (coarse, coarse_vertices) = render(0.0);
    assert_eq!(coarse_vertices, 8, "the plane and the roof as given");
    let (n, coarse_worst, coarse_mean) = worst(&coarse);
    let (fine, fine_vertices) = render(0.1);
    let (_, fine_worst, fine_mean) = worst(&fine);
    eprintln!(
        "{n} ground pixels: as given ({coarse_vertices} vertices) worst {coarse_worst:.3} mean \
         {coarse_mean:.4}; subdivided to 0.1 m ({fine_vertices} vertices) worst {fine_worst:.3} \
         mean {fine_mean:.4}"
    );
    assert!(n > 900, "{n} pixels compared");
    // 4 m / 0.1 m: at least 40 x 40 cells of vertices on the ground.
    assert!(fine_vertices > 1600, "{fine_vertices}");
    assert!(
        coarse_worst > 0.3,
        "the shadow is missing without subdivision"
    );
    assert!(fine_worst < 0.05, "worst {fine_worst}");
    assert!(fine_mean < 0.01, "mean {fine_mean}");
    // The shadow is where it should be: under the roof's sun side, the ground is dark.
    // (Order 4 blurs it: the darkest of it keeps a third of the open ground's light.) As given,
    // the same point is as bright as the open ground.
    let c = ground_rgb(&fine, 0.45, 0.0);
    let open = ground_rgb(&fine, -1.5, -1.5);
    assert!(c[1] < 0.5 * open[1], "in the shadow {c:?}, open {open:?}");
    let c = ground_rgb(&coarse, 0.45, 0.0);
    assert!(
        c[1] > 0.8 * open[1],
        "as given, in the shadow {c:?}, open {open:?}"
    );
}

/// An equirectangular map (64 x 32, the layout of [`ermes::LighterDesc`]) of the world's sky
/// `value(direction)`, each texel the sRGB of `value` at its centre direction.
fn equirect(value: impl Fn(DVec3) -> f64) -> TextureDesc {
    let (w, h) = (64u32, 32u32);
    let pi = std::f64::consts::PI;
    let mut rgba8 = Vec::new();
    for j in 0..h {
        let theta = pi * (f64::from(j) + 0.5) / f64::from(h);
        for i in 0..w {
            let phi = 2.0 * pi * (f64::from(i) + 0.5) / f64::from(w);
            let d = DVec3::new(
                theta.sin() * phi.cos(),
                theta.sin() * phi.sin(),
                theta.cos(),
            );
            let c = linear_to_srgb(value(d) as f32);
            rgba8.extend([c, c, c, 255]);
        }
    }
    TextureDesc {
        width: w,
        height: h,
        rgba8,
        ..TextureDesc::default()
    }
}

#[test]
fn an_environment_map_lights_the_subtree_turned_into_the_groups_frame() {
    // No sun: the lighter's only light is an environment map of the world's sky brighter towards
    // the world's +x, `(a + b ω·x)` as the light an open face would receive from a whole sky of
    // that value (stored halved, scale 2). Its SH coefficients are exact in bands 0 and 1
    // (radiance `(a + b ω·x) / π`) and zero above, so each ground vertex's truth is the CPU
    // reference transfer (the roof's shadow included) dotted with them, the bright direction
    // expressed in the group's frame. The group is turned 50° about y, the camera inside it, so the
    // pixels are where `compare` expects them whatever the turn, and only the light depends on it:
    // a turn applied the wrong way round would light the ground as if the bright side were on
    // the other side of the zenith.
    let (a, b) = (0.6, 0.4);
    let map = equirect(|d| 0.5 * (a + b * d.x));
    let g = gpu();
    let settings = RenderSettings {
        msaa: 1,
        ..RenderSettings::new(W, H)
    };
    let pi = std::f64::consts::PI;
    for turn_deg in [0.0f64, 50.0] {
        let mut sg = scene([0.0, 0.0, -1.0]);
        sg.apply(&SgMessage::DeleteSgNode { id: NodeId(2) })
            .expect("no sun");
        let q = glam::DQuat::from_rotation_y(turn_deg.to_radians());
        sg.apply(&SgMessage::SetSgNode {
            id: NodeId(10),
            desc: Box::new(SgNodeDesc::Group {
                transform: ermes::Transform {
                    translation: [0.0; 3],
                    rotation: q.to_array().map(|v| v as f32),
                    scale: [1.0; 3],
                },
            }),
        })
        .expect("turn");
        sg.apply(&SgMessage::DetachSgNode { id: NodeId(1) })
            .expect("detach camera");
        sg.apply(&SgMessage::AttachSgNodeToSgNode {
            child: NodeId(1),
            parent: NodeId(10),
        })
        .expect("camera in the group");
        set_lighter(
            &mut sg,
            LighterDesc {
                samples: 4096,
                environment_scale: 2.0,
                ..LighterDesc::default()
            },
        );
        node(&mut sg, 12, SgNodeDesc::Texture(map.clone()), 11);
        let mut r = Renderer::with_settings(&g, settings).expect("renderer");
        let frame = render_refined(&g, &mut r, &sg);
        // The world's +x in the group's frame.
        let v = q.inverse() * DVec3::X;
        let mut light = vec![0.0; ORDER * ORDER];
        light[0] = a / pi * 2.0 * pi.sqrt();
        let band1 = b / pi * (3.0 / (4.0 * pi)).sqrt() * (4.0 * pi / 3.0);
        (light[1], light[2], light[3]) = (band1 * v.y, band1 * v.z, band1 * v.x);
        let shades = vertex_shades_under(&light);
        let label = format!("environment map, group turned {turn_deg}°");
        let (n, worst) = compare(&frame, &shades, &label);
        assert!(n > 4000, "{n} pixels compared");
        eprintln!("{label}: {n} pixels, worst {worst:.4}");
        // The open corner's shade is the open face's irradiance, `a + (2/3) b (n·x)` (about
        // the world's x: 0.6 flat, 0.80 turned).
        let open = shades[0];
        let want = a + 2.0 / 3.0 * b * v.z;
        assert!((open - want).abs() < 0.03, "{open} vs {want}");
    }
}
