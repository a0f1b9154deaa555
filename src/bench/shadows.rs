//! `ultraport bench shadows`: every shadow technique against ray-cast truth, with its frame time.
//!
//! Scenes ([`super::shadow_scenes`]): a city block under a low sun, a Cornell box under a spot
//! light, the seed's grazing plane (light 85° from its normal), thin poles, a 2 km terrain. Every
//! surface is one grey material lit by a white ambient light and the scene's light, so a pixel's
//! linear value tells whether the renderer shows it lit: above the midpoint of its lit and its
//! shadowed values, computed from the ray-cast surface normal. The truth at each pixel is an any-hit
//! shadow ray (`specus::raycast`) from the surface point the pixel's centre ray hits, towards the
//! light; pixels whose surface faces the light at less than 1.7° (n·l < 0.03), or lies outside a spot's
//! cone, are left out (lit and shadowed look alike there).
//!
//! Per scene and technique (map size, filter, biases):
//! - `misclassified_pct`: receiver pixels shown in the wrong state; `acne_pct`: shown shadowed but
//!   truly lit, of the truly lit pixels; `leaks_pct`: shown lit but truly shadowed, of the truly
//!   shadowed pixels;
//! - `flicker_pct`: pixels whose shown state changes between consecutive frames of the camera path
//!   while their true state does not, per frame, over a static scene. As the camera moves, a
//!   shown shadow edge that sits even a fraction of a pixel off the true edge (but holds still on
//!   the surface) is crossed by pixel centres at other frames than the true edge is, so this counts
//!   that transit too; `blink_pct` counts only the instability itself: pixels shown lit, shadowed,
//!   lit (or the reverse) over three consecutive frames while their truth stayed the same, of the
//!   pixels seen in three frames; `surface_flicker_pct` follows the surface instead of the pixel
//!   ([`super::shadow_flicker`]): surface points whose shown state differs from the one the nearest
//!   pixel of the previous frame showed, where the truth is the same around both, of the points
//!   seen in both frames — the shimmer a viewer sees, with a floor of about a quarter of a pixel
//!   per frame along a still edge off the true one;
//! - `frame_ms`: median wall time of a frame (submit to idle, 4x MSAA, the camera moving along the
//!   path so nothing is cached; all techniques of a scene timed round-robin after 3 warm-up
//!   frames), `frame_cpu_ms` the renderer's CPU build and submission within it, and `cost_ratio`
//!   against the unshadowed frame of the same run; `gpu_ms` the GPU's own time for the frame's
//!   passes (timestamps written between them, where the adapter can), `gpu_shadow_ms` that of the
//!   shadow maps and mask, `gpu_cost_ratio` against the unshadowed frame's.
//!
//! The peers' defaults are rows set up with our techniques: Bevy (4 cascades of 2048², PCF 3x3,
//! depth bias 0.02 m, normal bias 1.8 texels; Bevy's 9-tap filter is a Gaussian PCF), Filament (one
//! 1024² map warped by LiSPSM, PCF 3x3, slope bias 1), three.js (one
//! 512² map, PCF 3x3, no bias — three.js's defaults). `--quick` renders 480x270 and 3 path frames.
//! With `ULTRAPORT_BENCH_FRAMES=DIR` the first frame of every row is written there as PNG;
//! `ULTRAPORT_BENCH_SCENES=a,b` measures only those scenes, `ULTRAPORT_BENCH_TECHNIQUES=a,b` only
//! those techniques (and the unshadowed baseline). With `ULTRAPORT_BENCH_FLICKER=DIR`, each frame
//! after the first writes there a map of its receivers (grey by n·l, dark where truly shadowed) with
//! the flickering pixels red (truly lit) or blue (truly shadowed), and prints their count per tenth
//! of n·l.

use std::time::Instant;

use anyhow::{Context, Result, anyhow};
use ermes::{
    AlphaMode, BlurParams, CameraDesc, GradientParams, LightDesc, MaterialDesc, NodeId,
    PrimitivesDesc, SgMessage, SgNodeDesc, ShadowBias, ShadowFilter, ShadowWarp, ShadowerDesc,
    Transform,
};
use glam::DVec3;
use specus::raycast::{Bvh, Ray, Vec3};
use specus::{Gpu, RenderSettings, Renderer, SceneGraph};

use super::Report;
use super::shadow_flicker::surface_flicker;
use super::shadow_scenes::{ShadowScene, scenes};

const CAMERA: u32 = 1;
const LIGHT: u32 = 3;
const GROUP: u32 = 10;
const SHADOWER: u32 = 11;
const AMBIENT: f64 = 0.3;
const DIFFUSE: f64 = 0.8;
/// Triangles per mesh node: the scenes are cut into nodes so that culling and the fit to the
/// visible receivers work at a useful grain.
const CHUNK: usize = 384;

/// One technique (a row of the table).
#[derive(Debug, Clone, Copy)]
pub struct Technique {
    pub name: &'static str,
    /// `None`: no shadows (the cost baseline).
    pub shadower: Option<ShadowerDesc>,
}

fn bias(depth: f32, slope: f32, normal: f32) -> ShadowBias {
    ShadowBias {
        depth,
        slope,
        normal,
    }
}

fn desc(map_size: u32, filter: ShadowFilter, bias: ShadowBias) -> Option<ShadowerDesc> {
    cascaded(map_size, filter, bias, 1)
}

fn cascaded(
    map_size: u32,
    filter: ShadowFilter,
    bias: ShadowBias,
    cascades: u32,
) -> Option<ShadowerDesc> {
    Some(ShadowerDesc {
        light: NodeId(LIGHT),
        map_size,
        filter,
        bias,
        cascades,
        warp: ShadowWarp::Uniform,
    })
}

fn lispsm(map_size: u32, filter: ShadowFilter, bias: ShadowBias) -> Option<ShadowerDesc> {
    desc(map_size, filter, bias).map(|d| ShadowerDesc {
        warp: ShadowWarp::Lispsm,
        ..d
    })
}

/// The techniques measured: ours at several sizes and settings, the seed's, the peers' defaults.
pub fn techniques() -> Vec<Technique> {
    let ours = ShadowerDesc::new(NodeId(LIGHT));
    let pcf = |r| ShadowFilter::Pcf { radius: r };
    let gradient = |depth_aware| ShadowFilter::Gradient {
        params: GradientParams::default(),
        blur: BlurParams {
            depth_aware,
            ..BlurParams::default()
        },
    };
    let t = |name, shadower| Technique { name, shadower };
    vec![
        t("none", None),
        t("default", Some(ours)),
        t(
            "seed_simple_2048",
            desc(2048, ShadowFilter::Simple, bias(0.02, 0.0, 0.0)),
        ),
        t(
            "seed_gradient_2048",
            desc(2048, gradient(false), bias(0.02, 0.0, 0.0)),
        ),
        t(
            "gradient_depth_aware_2048",
            desc(2048, gradient(true), bias(0.02, 0.0, 1.0)),
        ),
        t("simple_2048", desc(2048, ShadowFilter::Simple, ours.bias)),
        t("pcf3_512", desc(512, pcf(1), ours.bias)),
        t("pcf3_1024", desc(1024, pcf(1), ours.bias)),
        t("pcf3_4096", desc(4096, pcf(1), ours.bias)),
        t("pcf5_2048", desc(2048, pcf(2), ours.bias)),
        t("pcf3_1024_slope1", desc(1024, pcf(1), bias(0.0, 1.0, 0.0))),
        t(
            "pcf3_2048_slope1_normal1",
            desc(2048, pcf(1), bias(0.0, 1.0, 1.0)),
        ),
        t(
            "pcf3_2048_slope05_normal05",
            desc(2048, pcf(1), bias(0.0, 0.5, 0.5)),
        ),
        t("pcf3_2048_slope05", desc(2048, pcf(1), bias(0.0, 0.5, 0.0))),
        t("pcf3_2048_normal1", desc(2048, pcf(1), bias(0.0, 0.0, 1.0))),
        t("csm2_2048", cascaded(2048, pcf(1), ours.bias, 2)),
        t("csm4_1024", cascaded(1024, pcf(1), ours.bias, 4)),
        t("csm4_2048", cascaded(2048, pcf(1), ours.bias, 4)),
        t(
            "bevy_default",
            cascaded(2048, pcf(1), bias(0.02, 0.0, 1.8), 4),
        ),
        t("lispsm_pcf3_1024", lispsm(1024, pcf(1), ours.bias)),
        t("lispsm_pcf3_2048", lispsm(2048, pcf(1), ours.bias)),
        t(
            "filament_default",
            lispsm(1024, pcf(1), bias(0.0, 1.0, 0.0)),
        ),
        t("threejs_default", desc(512, pcf(1), bias(0.0, 0.0, 0.0))),
    ]
}

/// What the truth says of a pixel: the linear value halfway between lit and shadowed, and whether
/// the surface point truly sees the light.
#[derive(Debug, Clone, Copy)]
pub(super) struct PixelTruth {
    pub(super) mid: f32,
    /// The distance along the pixel's ray to the surface point.
    pub(super) t: f32,
    pub(super) lit: bool,
}

/// The world-space unit ray through the centre of pixel (x, y) (the renderer's view).
pub(super) fn pixel_ray(cam: &CameraDesc, (w, h): (u32, u32), x: u32, y: u32) -> DVec3 {
    let v = ViewBasis::of(cam, (w, h));
    let nx = (f64::from(x) + 0.5) / f64::from(w) * 2.0 - 1.0;
    let ny = 1.0 - (f64::from(y) + 0.5) / f64::from(h) * 2.0;
    (v.forward + v.side * (nx * v.tan_x) + v.up * (ny * v.tan_y)).normalize()
}

/// The renderer's view of camera `cam` at image size `(w, h)`: the eye, its unit axes and the
/// tangents of the half field of view across and up.
pub(super) struct ViewBasis {
    pub(super) eye: DVec3,
    pub(super) forward: DVec3,
    pub(super) side: DVec3,
    pub(super) up: DVec3,
    pub(super) tan_x: f64,
    pub(super) tan_y: f64,
}

impl ViewBasis {
    pub(super) fn of(cam: &CameraDesc, (w, h): (u32, u32)) -> ViewBasis {
        let eye = DVec3::from(cam.eye);
        let forward = (DVec3::from(cam.target) - eye).normalize();
        let side = forward
            .cross(DVec3::from(cam.up.map(f64::from)))
            .normalize();
        let tan_y = (0.5 * f64::from(cam.fov_y_deg).to_radians()).tan();
        ViewBasis {
            eye,
            forward,
            side,
            up: side.cross(forward),
            tan_x: tan_y * f64::from(w) / f64::from(h),
            tan_y,
        }
    }
}

/// The unit vector towards the light and the distance to it (infinite for the sun), or `None`
/// outside a spot's cone.
fn towards_light(light: &LightDesc, p: Vec3) -> Option<(Vec3, f32)> {
    match *light {
        LightDesc::Directional { direction, .. } => {
            Some((-Vec3::from(direction).normalize(), f32::INFINITY))
        }
        LightDesc::Spot {
            position,
            direction,
            cutoff_deg,
            ..
        } => {
            let to = DVec3::from(position).as_vec3() - p;
            let d = to.length();
            let l = to / d;
            let inside =
                (-l).dot(Vec3::from(direction).normalize()) >= cutoff_deg.to_radians().cos();
            inside.then_some((l, d))
        }
        _ => None,
    }
}

/// The truth of every pixel for camera `cam`, ray cast on all cores.
fn truth(
    s: &ShadowScene,
    bvh: &Bvh,
    cam: &CameraDesc,
    size: (u32, u32),
) -> Vec<Option<PixelTruth>> {
    let (w, h) = size;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let rows_per = (h as usize).div_ceil(threads);
    let eye = DVec3::from(cam.eye).as_vec3();
    let mut out = vec![None; (w * h) as usize];
    std::thread::scope(|scope| {
        for (k, chunk) in out.chunks_mut(rows_per * w as usize).enumerate() {
            scope.spawn(move || {
                for (i, px) in chunk.iter_mut().enumerate() {
                    let idx = k * rows_per * w as usize + i;
                    let (x, y) = ((idx % w as usize) as u32, (idx / w as usize) as u32);
                    let d = pixel_ray(cam, size, x, y).as_vec3();
                    let Some(hit) = bvh.closest_hit(&Ray::new(eye, d), 0.0, f32::INFINITY) else {
                        continue;
                    };
                    let tri = &s.triangles[hit.triangle];
                    let mut n = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalize();
                    if n.dot(d) > 0.0 {
                        n = -n;
                    }
                    let p = eye + d * hit.t;
                    let Some((l, dist)) = towards_light(&s.light, p) else {
                        continue;
                    };
                    let ndl = f64::from(n.dot(l));
                    if ndl < 0.03 {
                        continue;
                    }
                    let eps = 2e-4 * p.length().max(1.0);
                    let origin = p + n * eps;
                    let lit = !bvh.any_hit(&Ray::new(origin, l), eps, dist - eps);
                    let mid = AMBIENT + 0.5 * DIFFUSE * ndl;
                    *px = Some(PixelTruth {
                        mid: mid as f32,
                        t: hit.t,
                        lit,
                    });
                }
            });
        }
    });
    out
}

fn grey() -> MaterialDesc {
    MaterialDesc {
        ambient: [1.0; 3],
        diffuse: [DIFFUSE as f32, DIFFUSE as f32, DIFFUSE as f32, 1.0],
        specular: [0.0; 3],
        emissive: [0.0; 3],
        alpha: AlphaMode::Opaque,
        ..MaterialDesc::default()
    }
}

/// The scene graph of `s` with its first camera and, if given, a shadower on the group.
fn scene_graph(s: &ShadowScene, shadower: Option<ShadowerDesc>) -> Result<SceneGraph> {
    let mut sg = SceneGraph::new();
    let mut add = |id: u32, desc: SgNodeDesc, parent: u32| {
        sg.add_node(NodeId(id), desc, NodeId(parent))
            .map_err(|e| anyhow!("building {}: {e}", s.name))
    };
    add(CAMERA, SgNodeDesc::Camera(s.path[0]), 0)?;
    let ambient = [AMBIENT as f32; 3];
    add(
        2,
        SgNodeDesc::Light(LightDesc::Ambient { color: ambient }),
        0,
    )?;
    add(LIGHT, SgNodeDesc::Light(s.light), 0)?;
    let group = SgNodeDesc::Group {
        transform: Transform::IDENTITY,
    };
    add(GROUP, group, 0)?;
    let mut id = 100;
    for chunk in s.triangles.chunks(CHUNK) {
        let mut p = PrimitivesDesc::default();
        for t in chunk {
            let n = (t[1] - t[0]).cross(t[2] - t[0]).normalize_or_zero();
            for v in t {
                p.indices.push(p.positions.len() as u32);
                p.positions.push(v.to_array());
                p.normals.push(n.to_array());
            }
        }
        let mesh = SgNodeDesc::Mesh {
            transform: Transform::IDENTITY,
        };
        add(id, mesh, GROUP)?;
        add(id + 1, SgNodeDesc::Material(grey()), id)?;
        add(id + 2, SgNodeDesc::Primitives(p), id)?;
        id += 3;
    }
    if let Some(mut d) = shadower {
        // LiSPSM warps a sun's map; under a spot light (the Cornell box) a LiSPSM row is the
        // light's perspective map, as in Filament.
        if !matches!(s.light, LightDesc::Directional { .. }) {
            d.warp = ShadowWarp::Uniform;
        }
        add(SHADOWER, SgNodeDesc::Shadower(d), GROUP)?;
    }
    Ok(sg)
}

fn set_camera(sg: &mut SceneGraph, cam: CameraDesc) -> Result<()> {
    sg.apply(&SgMessage::SetSgNode {
        id: NodeId(CAMERA),
        desc: Box::new(SgNodeDesc::Camera(cam)),
    })
    .map_err(|e| anyhow!("moving the camera: {e}"))
}

/// The counts of one technique on one scene.
#[derive(Debug, Default, Clone, Copy)]
struct Counts {
    receivers: u64,
    truly_lit: u64,
    truly_shadowed: u64,
    acne: u64,
    leaks: u64,
    flicker: u64,
    flicker_pixels: u64,
    /// Pixels shown lit, shadowed, lit (or the reverse) over three consecutive frames while their
    /// truth stayed the same, and the pixels seen in three frames.
    blink: u64,
    blink_pixels: u64,
    /// Surface points whose shown state changed between consecutive frames ([`surface_flicker`]),
    /// and the surface points seen in both.
    surface_flicker: u64,
    surface_flicker_pixels: u64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v.get(v.len() / 2).copied().unwrap_or(f64::NAN)
}

/// Renders the technique along the path (1 sample per pixel) and compares with the truths.
fn measure_errors(
    gpu: &Gpu,
    s: &ShadowScene,
    t: &Technique,
    truths: &[Vec<Option<PixelTruth>>],
    size: (u32, u32),
) -> Result<Counts> {
    let mut sg = scene_graph(s, t.shadower)?;
    let settings = RenderSettings {
        msaa: 1,
        ..RenderSettings::new(size.0, size.1)
    };
    let mut r = Renderer::with_settings(gpu, settings).map_err(|e| anyhow!("{e}"))?;
    let mut c = Counts::default();
    let mut previous: Option<Vec<Option<bool>>> = None;
    let mut before_previous: Option<Vec<Option<bool>>> = None;
    let flicker_dir = std::env::var_os("ULTRAPORT_BENCH_FLICKER");
    for (k, cam) in s.path.iter().enumerate() {
        set_camera(&mut sg, *cam)?;
        let frame = r
            .render(gpu, &sg)
            .map_err(|e| anyhow!("{} / {}: {e}", s.name, t.name))?;
        if k == 0
            && let Some(dir) = std::env::var_os("ULTRAPORT_BENCH_FRAMES")
        {
            let path = std::path::Path::new(&dir).join(format!("{}-{}.png", s.name, t.name));
            image::save_buffer(
                &path,
                &frame.rgba8,
                frame.width,
                frame.height,
                image::ExtendedColorType::Rgba8,
            )
            .with_context(|| format!("writing {}", path.display()))?;
        }
        let truth = &truths[k];
        let mut shown = vec![None; truth.len()];
        for (i, px) in truth.iter().enumerate() {
            let Some(px) = px else { continue };
            let g = specus::render::srgb_to_linear(frame.rgba8[i * 4 + 1]);
            let lit = g > px.mid;
            shown[i] = Some(lit);
            c.receivers += 1;
            if px.lit {
                c.truly_lit += 1;
                c.acne += u64::from(!lit);
            } else {
                c.truly_shadowed += 1;
                c.leaks += u64::from(lit);
            }
        }
        if let (Some(older), Some(prev), Some(j)) = (&before_previous, &previous, k.checked_sub(2))
        {
            let (t0, t1) = (&truths[j], &truths[j + 1]);
            for i in 0..shown.len() {
                if let (Some(a), Some(b), Some(c2), Some(ta), Some(tb), Some(tc)) =
                    (older[i], prev[i], shown[i], t0[i], t1[i], truth[i])
                {
                    c.blink_pixels += 1;
                    let truth_still = ta.lit == tb.lit && tb.lit == tc.lit;
                    c.blink += u64::from(truth_still && a != b && b != c2);
                }
            }
        }
        if let (Some(prev), Some(j)) = (&previous, k.checked_sub(1)) {
            for (i, px) in truth.iter().enumerate() {
                let (Some(px), Some(lit)) = (px, shown[i]) else {
                    continue;
                };
                let cams = (&s.path[j], cam);
                if let Some(f) = surface_flicker(cams, size, i, (lit, px), prev, &truths[j]) {
                    c.surface_flicker_pixels += 1;
                    c.surface_flicker += u64::from(f);
                }
            }
        }
        if let (Some(prev), Some(prev_truth)) = (&previous, k.checked_sub(1).map(|j| &truths[j])) {
            // The flicker map (`ULTRAPORT_BENCH_FLICKER`), made only when asked for.
            let mut diag = flicker_dir.as_ref().map(|_| vec![0u8; shown.len() * 4]);
            let mut hist = [0u64; 10];
            for i in 0..shown.len() {
                if let (Some(a), Some(b), Some(ta), Some(tb)) =
                    (prev[i], shown[i], prev_truth[i], truth[i])
                {
                    c.flicker_pixels += 1;
                    let f = a != b && ta.lit == tb.lit;
                    c.flicker += u64::from(f);
                    let Some(diag) = diag.as_mut() else {
                        continue;
                    };
                    let ndl = (f64::from(tb.mid) - AMBIENT) / (0.5 * DIFFUSE);
                    let g = (60.0 + 120.0 * ndl) as u8;
                    let px = if f {
                        hist[((ndl * 10.0) as usize).min(9)] += 1;
                        if tb.lit {
                            [255, 0, 0, 255]
                        } else {
                            [0, 128, 255, 255]
                        }
                    } else if tb.lit {
                        [g, g, g, 255]
                    } else {
                        [g / 3, g / 3, g / 3, 255]
                    };
                    diag[i * 4..i * 4 + 4].copy_from_slice(&px);
                }
            }
            if let (Some(dir), Some(diag)) = (&flicker_dir, &diag) {
                let path = std::path::Path::new(dir).join(format!("{}-{}-{k}.png", s.name, t.name));
                image::save_buffer(
                    &path,
                    diag,
                    frame.width,
                    frame.height,
                    image::ExtendedColorType::Rgba8,
                )
                .with_context(|| format!("writing {}", path.display()))?;
                println!(
                    "{} {} frame {k}: flicker by n.l decile {hist:?}",
                    s.name, t.name
                );
            }
        }
        before_previous = previous.take();
        previous = Some(shown);
    }
    Ok(c)
}

/// The median frame time (submit to idle, the renderer's default 4x MSAA) of every technique along
/// the path. The techniques are timed round-robin, one frame of each per round after `WARM_FRAMES`
/// untimed frames of each, so that a drift of the machine (clocks ramping up, another process) falls
/// on every row alike instead of on whichever was measured first.
fn measure_times(
    gpu: &Gpu,
    s: &ShadowScene,
    techniques: &[Technique],
    size: (u32, u32),
    reps: usize,
) -> Result<Vec<FrameTime>> {
    const WARM_FRAMES: usize = 3;
    let mut rows = Vec::with_capacity(techniques.len());
    for t in techniques {
        let sg = scene_graph(s, t.shadower)?;
        let mut r = Renderer::new(gpu, size.0, size.1).map_err(|e| anyhow!("{e}"))?;
        r.enable_gpu_timer(gpu);
        rows.push((sg, r));
    }
    let mut times = vec![Samples::default(); techniques.len()];
    for k in 0..WARM_FRAMES + reps {
        for ((sg, r), samples) in rows.iter_mut().zip(&mut times) {
            set_camera(sg, s.path[k % s.path.len()])?;
            let start = Instant::now();
            let stats = r.submit(gpu, sg).map_err(|e| anyhow!("{e}"))?;
            r.wait_idle(gpu).map_err(|e| anyhow!("{e}"))?;
            let wall = start.elapsed().as_secs_f64() * 1e3;
            let gpu_times = r.gpu_times(gpu).map_err(|e| anyhow!("{e}"))?;
            if k >= WARM_FRAMES {
                samples.wall.push(wall);
                samples
                    .cpu
                    .push((stats.build_ns + stats.submit_ns) as f64 / 1e6);
                if let Some(g) = gpu_times {
                    samples.gpu.push(g.total_ms());
                    samples.maps.push(g.shadow_maps_ms + g.shadow_mask_ms);
                }
            }
        }
    }
    let or_nan = |v: Vec<f64>| if v.is_empty() { f64::NAN } else { median(v) };
    Ok(times
        .into_iter()
        .map(|s| FrameTime {
            wall_ms: median(s.wall),
            cpu_ms: median(s.cpu),
            gpu_ms: or_nan(s.gpu),
            maps_ms: or_nan(s.maps),
        })
        .collect())
}

#[derive(Debug, Clone, Default)]
struct Samples {
    wall: Vec<f64>,
    cpu: Vec<f64>,
    gpu: Vec<f64>,
    maps: Vec<f64>,
}

/// A technique's frame time on one scene (medians over the path).
#[derive(Debug, Clone, Copy)]
struct FrameTime {
    /// Submit to GPU idle.
    wall_ms: f64,
    /// The renderer's CPU frame build and submission, part of `wall_ms`.
    cpu_ms: f64,
    /// The GPU's own time from the frame's first pass to its last (timestamps; NaN where the
    /// adapter has none), and of it the shadow maps' and mask's passes.
    gpu_ms: f64,
    maps_ms: f64,
}

fn pct(a: u64, b: u64) -> f64 {
    if b == 0 {
        0.0
    } else {
        100.0 * a as f64 / b as f64
    }
}

pub fn run(quick: bool) -> Result<Report> {
    let mut report = Report::new("shadows", quick);
    let gpu = Gpu::headless().map_err(|e| anyhow!("{e}"))?;
    report
        .machine
        .insert("adapter".into(), gpu.adapter_info().to_string());
    let size = if quick { (480, 270) } else { (1920, 1080) };
    let (frames, reps) = if quick { (3, 3) } else { (8, 15) };
    report
        .machine
        .insert("resolution".into(), format!("{}x{}", size.0, size.1));
    super::raycast::measure(quick, &mut report);
    let mut techniques = techniques();
    if let Ok(only) = std::env::var("ULTRAPORT_BENCH_TECHNIQUES") {
        techniques.retain(|t| t.shadower.is_none() || only.split(',').any(|n| n == t.name));
    }
    let only = std::env::var("ULTRAPORT_BENCH_SCENES").ok();
    for s in scenes(frames) {
        if only
            .as_ref()
            .is_some_and(|o| !o.split(',').any(|n| n == s.name))
        {
            continue;
        }
        let t0 = Instant::now();
        let bvh = Bvh::build(&s.triangles).with_context(|| format!("the BVH of {}", s.name))?;
        let truths: Vec<_> = s.path.iter().map(|c| truth(&s, &bvh, c, size)).collect();
        println!(
            "{}: {} triangles, truth of {} frames in {:.1} s",
            s.name,
            s.triangles.len(),
            frames,
            t0.elapsed().as_secs_f64()
        );
        let times = measure_times(&gpu, &s, &techniques, size, reps)?;
        let baseline = techniques
            .iter()
            .zip(&times)
            .find(|(t, _)| t.shadower.is_none())
            .map_or(f64::NAN, |(_, ft)| ft.wall_ms);
        let gpu_baseline = techniques
            .iter()
            .zip(&times)
            .find(|(t, _)| t.shadower.is_none())
            .map_or(f64::NAN, |(_, ft)| ft.gpu_ms);
        for (t, ft) in techniques.iter().zip(&times) {
            let ms = ft.wall_ms;
            let c = measure_errors(&gpu, &s, t, &truths, size)?;
            let row = [
                ("misclassified_pct", pct(c.acne + c.leaks, c.receivers)),
                ("acne_pct", pct(c.acne, c.truly_lit)),
                ("leaks_pct", pct(c.leaks, c.truly_shadowed)),
                ("flicker_pct", pct(c.flicker, c.flicker_pixels)),
                ("blink_pct", pct(c.blink, c.blink_pixels)),
                (
                    "surface_flicker_pct",
                    pct(c.surface_flicker, c.surface_flicker_pixels),
                ),
                ("frame_ms", ms),
                ("frame_cpu_ms", ft.cpu_ms),
                ("gpu_ms", ft.gpu_ms),
                ("gpu_shadow_ms", ft.maps_ms),
                ("cost_ratio", ms / baseline),
                ("gpu_cost_ratio", ft.gpu_ms / gpu_baseline),
                ("receiver_pixels", c.receivers as f64 / frames as f64),
                ("shadowed_pct", pct(c.truly_shadowed, c.receivers)),
            ];
            let mut entry = std::collections::BTreeMap::new();
            entry.insert("scene".to_string(), serde_json::json!(s.name));
            entry.insert("technique".to_string(), serde_json::json!(t.name));
            if let Some(d) = t.shadower {
                entry.insert("map".to_string(), serde_json::json!(d.map_size));
                entry.insert(
                    "filter".to_string(),
                    serde_json::json!(format!("{:?}", d.filter)),
                );
                entry.insert(
                    "bias".to_string(),
                    serde_json::json!([d.bias.depth, d.bias.slope, d.bias.normal]),
                );
            }
            for (k, v) in row {
                entry.insert(k.to_string(), serde_json::json!(v));
                if matches!(
                    k,
                    "misclassified_pct"
                        | "acne_pct"
                        | "flicker_pct"
                        | "blink_pct"
                        | "surface_flicker_pct"
                        | "cost_ratio"
                        | "frame_ms"
                        | "frame_cpu_ms"
                        | "gpu_ms"
                        | "gpu_shadow_ms"
                        | "gpu_cost_ratio"
                ) {
                    report.metric(&format!("{}.{}.{k}", s.name, t.name), v);
                }
            }
            report.table.push(entry);
        }
    }
    report.markdown = Some(markdown_table(&report));
    report.plot = Some(super::shadow_plot::plot(&report)?);
    Ok(report)
}

/// The table of every row, one line per scene and technique.
fn markdown_table(r: &Report) -> String {
    let mut s = String::from(
        "| scene | technique | map | misclassified % | acne % | leaks % | flicker % | surface flicker % | blink % | frame ms | of it CPU ms | cost ratio | GPU ms | of it shadow passes | GPU cost ratio |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    let num = |row: &std::collections::BTreeMap<String, serde_json::Value>, k: &str| {
        row.get(k)
            .and_then(serde_json::Value::as_f64)
            .unwrap_or(f64::NAN)
    };
    for row in &r.table {
        let text = |k: &str| {
            row.get(k)
                .and_then(|v| v.as_str())
                .unwrap_or("")
                .to_string()
        };
        let map = row.get("map").map_or("—".into(), |v| v.to_string());
        s += &format!(
            "| {} | {} | {} | {:.3} | {:.3} | {:.3} | {:.4} | {:.4} | {:.4} | {:.2} | {:.2} | {:.2} | {:.3} | {:.3} | {:.2} |\n",
            text("scene"),
            text("technique"),
            map,
            num(row, "misclassified_pct"),
            num(row, "acne_pct"),
            num(row, "leaks_pct"),
            num(row, "flicker_pct"),
            num(row, "surface_flicker_pct"),
            num(row, "blink_pct"),
            num(row, "frame_ms"),
            num(row, "frame_cpu_ms"),
            num(row, "cost_ratio"),
            num(row, "gpu_ms"),
            num(row, "gpu_shadow_ms"),
            num(row, "gpu_cost_ratio"),
        );
    }
    s
}
