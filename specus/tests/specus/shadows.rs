//! Shadows (seed ch. 6) against ray-cast truth: a ground plane and a square occluder under a sun
//! (or a point light),
//! seen from above without MSAA; each ground pixel's shadow state read from the frame is compared
//! with the visibility of its surface point, ray cast towards the light through the CPU BVH
//! (`specus::raycast`).

use crate::support;

#[path = "overlays.rs"]
mod overlays;

use ermes::{
    BlurParams, CameraDesc, GradientParams, LightDesc, MaterialDesc, NodeId, SgMessage, SgNodeDesc,
    ShadowBias, ShadowFilter, ShadowWarp, ShadowerDesc, Transform,
};
use glam::{DVec3, Vec3};
use specus::raycast::{Bvh, Ray};
use specus::{FrameImage, RenderError, SceneGraph};
use support::{H, W, element, gpu, node, pixel_ray, quad, render_single_sample};

const GROUND: u32 = 100;
const OCCLUDER: u32 = 200;
const GROUP: u32 = 10;
const SUN: u32 = 3;
const SHADOWER: u32 = 11;
const OCCLUDER_HEIGHT: f64 = 2.0;
const OCCLUDER_HALF: f32 = 2.0;
const EYE_HEIGHT: f64 = 8.0;
const AMBIENT: f64 = 0.25;
const DIFFUSE: f64 = 0.8;

fn camera() -> CameraDesc {
    CameraDesc {
        eye: [0.0, 0.0, EYE_HEIGHT],
        target: [0.0; 3],
        up: [0.0, 1.0, 0.0],
        fov_y_deg: 60.0,
        near: 0.5,
        far: 100.0,
    }
}

fn grey() -> MaterialDesc {
    MaterialDesc {
        ambient: [AMBIENT as f32; 3],
        diffuse: [DIFFUSE as f32, DIFFUSE as f32, DIFFUSE as f32, 1.0],
        specular: [0.0; 3],
        ..MaterialDesc::default()
    }
}

/// The scene: ground (half-size 8) and, if `occluder`, a 4 m square 2 m above it, both under group
/// `GROUP`; a white ambient light and the lamp; a shadower on the group if given.
fn scene(lamp: impl Into<Lamp>, occluder: bool, shadower: Option<ShadowerDesc>) -> SceneGraph {
    let lamp = lamp.into();
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, SgNodeDesc::Camera(camera()), 0);
    node(
        &mut sg,
        2,
        SgNodeDesc::Light(LightDesc::Ambient { color: [1.0; 3] }),
        0,
    );
    node(&mut sg, SUN, SgNodeDesc::Light(lamp.desc()), 0);
    node(
        &mut sg,
        GROUP,
        SgNodeDesc::Group {
            transform: Transform::IDENTITY,
        },
        0,
    );
    element(&mut sg, GROUND, GROUP, [0.0; 3], grey(), quad(8.0));
    if occluder {
        let at = [0.0, 0.0, OCCLUDER_HEIGHT];
        element(&mut sg, OCCLUDER, GROUP, at, grey(), quad(OCCLUDER_HALF));
    }
    if let Some(s) = shadower {
        node(&mut sg, SHADOWER, SgNodeDesc::Shadower(s), GROUP);
    }
    sg
}

/// The same geometry as triangles, for the ray caster.
fn triangles(occluder: bool) -> Vec<[Vec3; 3]> {
    let mut out = Vec::new();
    let mut square = |half: f32, z: f32| {
        let c = [
            Vec3::new(-half, -half, z),
            Vec3::new(half, -half, z),
            Vec3::new(half, half, z),
            Vec3::new(-half, half, z),
        ];
        out.push([c[0], c[1], c[2]]);
        out.push([c[0], c[2], c[3]]);
    };
    square(8.0, 0.0);
    if occluder {
        square(OCCLUDER_HALF, OCCLUDER_HEIGHT as f32);
    }
    out
}

/// The light of the scene: a sun travelling along a direction, or a point light at a position
/// (no attenuation).
#[derive(Debug, Clone, Copy)]
enum Lamp {
    Sun([f32; 3]),
    Point([f32; 3]),
}

impl From<[f32; 3]> for Lamp {
    fn from(sun: [f32; 3]) -> Lamp {
        Lamp::Sun(sun)
    }
}

impl Lamp {
    fn desc(self) -> LightDesc {
        match self {
            Lamp::Sun(direction) => LightDesc::Directional {
                direction,
                color: [1.0; 3],
            },
            Lamp::Point(position) => LightDesc::Point {
                position: position.map(f64::from),
                color: [1.0; 3],
                attenuation: [1.0, 0.0, 0.0],
            },
        }
    }

    /// From ground point `p`: the ray towards the light and its extent (`t` of the light).
    fn towards(self, p: Vec3) -> (Vec3, f32) {
        match self {
            Lamp::Sun(d) => (-Vec3::from(d).normalize(), f32::INFINITY),
            Lamp::Point(at) => (Vec3::from(at) - p, 1.0),
        }
    }
}

/// Per pixel: `None` where the camera does not see the ground, else whether the ground point is
/// truly lit by the lamp (an any-hit shadow ray towards it) and the cosine of its incidence.
fn truth(lamp: impl Into<Lamp>, occluder: bool) -> Vec<Option<(bool, f64)>> {
    let lamp = lamp.into();
    let bvh = match Bvh::build(&triangles(occluder)) {
        Ok(b) => b,
        Err(e) => panic!("{e}"),
    };
    let cam = camera();
    let eye = DVec3::from(cam.eye).as_vec3();
    let mut out = Vec::with_capacity((W * H) as usize);
    for y in 0..H {
        for x in 0..W {
            let d = pixel_ray(&cam, x, y).as_vec3();
            let hit = bvh.closest_hit(&Ray::new(eye, d), 0.0, f32::INFINITY);
            out.push(hit.filter(|h| h.triangle < 2).map(|h| {
                let p = eye + d * h.t;
                let (to, t_max) = lamp.towards(p);
                let eps = 1e-3 / to.length();
                let lit = !bvh.any_hit(&Ray::new(p, to), eps, t_max - eps);
                (lit, f64::from(to.normalize().z).max(0.0))
            }));
        }
    }
    out
}

/// Per pixel, whether the frame shows it lit: its linear value above the midpoint of the lit and
/// the shadowed ground colours there.
fn lit_in_frame(f: &FrameImage, truth: &[Option<(bool, f64)>]) -> Vec<bool> {
    f.rgba8
        .chunks_exact(4)
        .zip(truth)
        .map(|(p, t)| {
            let cos = t.map_or(0.0, |t| t.1);
            let mid = AMBIENT + 0.5 * DIFFUSE * cos;
            f64::from(specus::render::srgb_to_linear(p[1])) > mid
        })
        .collect()
}

/// (misclassified, acne, leaks, ground pixels): acne = shown shadowed but truly lit, leaks = shown
/// lit but truly shadowed.
fn compare(f: &FrameImage, lamp: impl Into<Lamp>, occluder: bool) -> (usize, usize, usize, usize) {
    let truth = truth(lamp, occluder);
    let (mut acne, mut leaks, mut ground) = (0, 0, 0);
    for (t, shown) in truth.iter().zip(lit_in_frame(f, &truth)) {
        let Some((t, _)) = t else { continue };
        ground += 1;
        match (t, shown) {
            (true, false) => acne += 1,
            (false, true) => leaks += 1,
            _ => {}
        }
    }
    (acne + leaks, acne, leaks, ground)
}

fn with_filter(filter: ShadowFilter) -> ShadowerDesc {
    ShadowerDesc {
        filter,
        ..ShadowerDesc::new(NodeId(SUN))
    }
}

fn filters() -> [(&'static str, ShadowerDesc); 6] {
    let gradient = ShadowFilter::Gradient {
        params: GradientParams::default(),
        blur: BlurParams::default(),
    };
    let seed_simple = ShadowerDesc {
        bias: ShadowBias {
            depth: 0.02,
            slope: 0.0,
            normal: 0.0,
        },
        ..with_filter(ShadowFilter::Simple)
    };
    let seed_gradient = ShadowerDesc {
        bias: ShadowBias {
            depth: 0.02,
            slope: 0.0,
            normal: 0.0,
        },
        ..with_filter(gradient)
    };
    [
        ("default", ShadowerDesc::new(NodeId(SUN))),
        ("simple", seed_simple),
        ("pcf", with_filter(ShadowFilter::Pcf { radius: 2 })),
        ("gradient", seed_gradient),
        (
            "cascades",
            ShadowerDesc {
                cascades: 3,
                ..ShadowerDesc::new(NodeId(SUN))
            },
        ),
        (
            "lispsm",
            ShadowerDesc {
                warp: ShadowWarp::Lispsm,
                ..ShadowerDesc::new(NodeId(SUN))
            },
        ),
    ]
}

const SUN_45: [f32; 3] = [1.0, 0.0, -1.0];

#[test]
fn every_filter_matches_the_ray_cast_truth_and_no_shadower_does_not() {
    let gpu = gpu();
    let frame = render_single_sample(&gpu, &scene(SUN_45, true, None));
    let (wrong, _, leaks, ground) = compare(&frame, SUN_45, true);
    let shadowed = truth(SUN_45, true)
        .iter()
        .filter(|t| matches!(t, Some((false, _))))
        .count();
    assert!(
        shadowed * 50 > ground,
        "the truth has a shadow to find: {shadowed} of {ground}"
    );
    assert_eq!(leaks, shadowed, "without a shadower every shadow leaks");
    assert_eq!(wrong, shadowed);
    for (name, s) in filters() {
        let frame = render_single_sample(&gpu, &scene(SUN_45, true, Some(s)));
        let (wrong, acne, leaks, ground) = compare(&frame, SUN_45, true);
        let pct = 100.0 * wrong as f64 / ground as f64;
        eprintln!(
            "{name}: {wrong} of {ground} ground pixels wrong ({pct:.3} %), acne {acne}, leaks {leaks}"
        );
        // Only the outline of the shadow may differ (measured: 0 px for the map filters, 20 px of
        // blur for the gradient mask, of 14300).
        assert!(pct < 0.5, "{name}: {pct:.3} % of the ground misclassified");
    }
}

/// The ground pixels shown wrong farther than `band` pixels from every pixel of the other truth
/// (away from the shadow's outline, where filtering and blur may not blur).
fn away_from_outline(truth: &[Option<(bool, f64)>], shown: &[bool], band: i32) -> usize {
    let at = |x: i32, y: i32| {
        (x >= 0 && y >= 0 && x < W as i32 && y < H as i32)
            .then(|| truth[(y * W as i32 + x) as usize])
            .flatten()
    };
    (0..truth.len())
        .filter(|&i| {
            let Some((lit, _)) = truth[i] else {
                return false;
            };
            let (x, y) = ((i as u32 % W) as i32, (i as u32 / W) as i32);
            let near = (-band..=band)
                .any(|dy| (-band..=band).any(|dx| at(x + dx, y + dy).is_some_and(|t| t.0 != lit)));
            shown[i] != lit && !near
        })
        .count()
}

/// A point light above the occluder: its shadow on the ground falls across two faces of the
/// light's cube (below and to the side), both matched against the ray cast from the light's
/// position, and the seams between faces show no acne.
#[test]
fn a_point_light_shadows_through_its_cube_faces_as_the_ray_cast_truth() {
    let gpu = gpu();
    let lamp = Lamp::Point([1.0, 0.5, 4.5]);
    let shadowed = truth(lamp, true)
        .iter()
        .filter(|t| matches!(t, Some((false, _))))
        .count();
    assert!(shadowed > 2000, "a shadow to find: {shadowed} px");
    // The cube draws every face whose frustum meets a receiver's bounding sphere (the ground's
    // reaches above the lamp, so all six here; the unit tests check that unseen faces are not).
    let settings = specus::RenderSettings {
        msaa: 1,
        ..specus::RenderSettings::new(W, H)
    };
    let mut r = specus::Renderer::with_settings(&gpu, settings).expect("renderer");
    let sg = scene(lamp, true, Some(ShadowerDesc::new(NodeId(SUN))));
    r.render(&gpu, &sg).expect("render");
    assert_eq!(r.stats().shadow_maps, 6, "faces drawn");
    for (name, s) in filters() {
        if s.cascades > 1 || s.warp != ShadowWarp::Uniform {
            continue;
        }
        let frame = render_single_sample(&gpu, &scene(lamp, true, Some(s)));
        let (wrong, acne, leaks, ground) = compare(&frame, lamp, true);
        let pct = 100.0 * wrong as f64 / ground as f64;
        eprintln!(
            "point, {name}: {wrong} of {ground} wrong ({pct:.3} %), acne {acne}, leaks {leaks}"
        );
        let t = truth(lamp, true);
        let stray = away_from_outline(&t, &lit_in_frame(&frame, &t), 3);
        assert_eq!(
            stray, 0,
            "point, {name}: wrong pixels away from the shadow's outline"
        );
        // Measured: 0 px for the map filters, 97 px of blur along the gradient mask's outline.
        assert!(
            pct < 1.0,
            "point, {name}: {pct:.3} % of the ground misclassified"
        );
        let plain = render_single_sample(&gpu, &scene(lamp, false, Some(s)));
        let (wrong, ..) = compare(&plain, lamp, false);
        assert_eq!(wrong, 0, "point, {name}: the lone ground shadows itself");
    }
}

/// A point light far off to the side and above (42 m away): what it lights lies within 60 degrees of one direction, so it
/// draws one perspective map aimed there instead of the cube, and matches the ray-cast truth.
#[test]
fn a_distant_point_light_uses_one_aimed_map() {
    let gpu = gpu();
    let lamp = Lamp::Point([30.0, 0.0, 30.0]);
    let settings = specus::RenderSettings {
        msaa: 1,
        ..specus::RenderSettings::new(W, H)
    };
    let mut r = specus::Renderer::with_settings(&gpu, settings).expect("renderer");
    let frame = r
        .render(
            &gpu,
            &scene(lamp, true, Some(ShadowerDesc::new(NodeId(SUN)))),
        )
        .expect("render");
    assert_eq!(r.stats().shadow_maps, 1, "one aimed map, not six faces");
    let (wrong, acne, leaks, ground) = compare(&frame, lamp, true);
    let pct = 100.0 * wrong as f64 / ground as f64;
    eprintln!("distant point: {wrong} of {ground} wrong ({pct:.3} %), acne {acne}, leaks {leaks}");
    assert!(pct < 0.5, "distant point: {pct:.3} %");
    let t = truth(lamp, true);
    assert!(
        t.iter().filter(|p| matches!(p, Some((false, _)))).count() > 1000,
        "a shadow to find"
    );
    assert_eq!(away_from_outline(&t, &lit_in_frame(&frame, &t), 3), 0);
}

/// The centroids, in pixels, of the ground pixels shown shadowed and of those truly shadowed.
fn shadow_centroids(f: &FrameImage, sun: [f32; 3]) -> ((f64, f64), (f64, f64)) {
    let truth = truth(sun, true);
    let shown = lit_in_frame(f, &truth);
    let centroid = |pick: &dyn Fn(usize) -> bool| {
        let (mut sx, mut sy, mut n) = (0.0, 0.0, 0.0);
        for i in (0..truth.len()).filter(|&i| truth[i].is_some() && pick(i)) {
            sx += f64::from(i as u32 % W);
            sy += f64::from(i as u32 / W);
            n += 1.0;
        }
        assert!(n > 0.0, "a shadow is there");
        (sx / n, sy / n)
    };
    (
        centroid(&|i| !shown[i]),
        centroid(&|i| matches!(truth[i], Some((false, _)))),
    )
}

#[test]
fn moving_the_light_moves_the_shadow_the_way_it_should() {
    let gpu = gpu();
    let (cx, cy) = (f64::from(W) / 2.0, f64::from(H) / 2.0);
    for (sun, dx, dy) in [
        ([1.0, 0.0, -1.0], 1.0, 0.0),
        ([-1.0, 0.0, -1.0], -1.0, 0.0),
        // +y in the world is up in the image.
        ([0.0, 1.0, -1.0], 0.0, -1.0),
        ([0.5, -0.5, -1.0], 1.0, 1.0),
    ] {
        let s = ShadowerDesc::new(NodeId(SUN));
        let frame = render_single_sample(&gpu, &scene(sun, true, Some(s)));
        let (shown, truth) = shadow_centroids(&frame, sun);
        eprintln!("sun {sun:?}: shadow at {shown:?}, truth {truth:?}");
        // Away from the sun, by the ray-cast amount within half a pixel.
        assert!((shown.0 - truth.0).abs() < 0.5 && (shown.1 - truth.1).abs() < 0.5);
        assert!(
            (shown.0 - cx) * dx + (shown.1 - cy) * dy > 10.0,
            "moved away from the sun"
        );
    }
}

#[test]
fn a_scene_without_casters_has_no_shadow() {
    let gpu = gpu();
    let plain = render_single_sample(&gpu, &scene(SUN_45, false, None));
    for (name, s) in filters() {
        let shadowed = render_single_sample(&gpu, &scene(SUN_45, false, Some(s)));
        let (wrong, ..) = compare(&shadowed, SUN_45, false);
        assert_eq!(wrong, 0, "{name}: the lone ground plane shadows itself");
        let diff = plain
            .rgba8
            .iter()
            .zip(&shadowed.rgba8)
            .filter(|(a, b)| a.abs_diff(**b) > 1)
            .count();
        assert_eq!(diff, 0, "{name}: the frame changed");
    }
}

/// The seed's acne case (D4): the light 85° from the plane's normal.
#[test]
fn the_grazing_plane_has_no_acne_at_the_default_settings() {
    let gpu = gpu();
    let a = 85f32.to_radians();
    let sun = [a.sin(), 0.0, -a.cos()];
    let s = ShadowerDesc::new(NodeId(SUN));
    let frame = render_single_sample(&gpu, &scene(sun, false, Some(s)));
    let (_, acne, _, ground) = compare(&frame, sun, false);
    let pct = 100.0 * acne as f64 / ground as f64;
    eprintln!("default: acne on {acne} of {ground} lit pixels ({pct:.4} %)");
    assert!(pct <= 0.05, "acne on {pct:.4} % of the grazing plane");
    // Without biases, the seed's base version: acne over much of the plane.
    let bare = ShadowerDesc {
        bias: ShadowBias {
            depth: 0.0,
            slope: 0.0,
            normal: 0.0,
        },
        ..with_filter(ShadowFilter::Simple)
    };
    let frame = render_single_sample(&gpu, &scene(sun, false, Some(bare)));
    let (_, acne, _, ground) = compare(&frame, sun, false);
    let pct = 100.0 * acne as f64 / ground as f64;
    eprintln!("unbiased simple: acne on {pct:.2} %");
    assert!(
        pct > 5.0,
        "the unbiased map shows the seed's acne ({pct:.2} %)"
    );
}

#[test]
fn bad_shadowers_are_refused_with_the_node_named() {
    let gpu = gpu();
    // A shadower whose light is not a light.
    let mut sg = scene(SUN_45, true, Some(ShadowerDesc::new(NodeId(GROUND))));
    let mut r = specus::Renderer::new(&gpu, 64, 48).expect("renderer");
    match r.render(&gpu, &sg) {
        Err(e @ RenderError::Shadower { .. }) => {
            let text = e.to_string();
            assert!(
                text.contains("node#11") && text.contains("node#100"),
                "{text}"
            );
        }
        other => panic!("expected a shadower error, got {other:?}"),
    }
    // LiSPSM warps a sun's map only: a point light's shadower that asks for it is refused.
    let warped = ShadowerDesc {
        warp: ShadowWarp::Lispsm,
        ..ShadowerDesc::new(NodeId(SUN))
    };
    let point = scene(Lamp::Point([0.0, 0.0, 5.0]), true, Some(warped));
    match r.render(&gpu, &point) {
        Err(e @ RenderError::Shadower { .. }) => {
            let text = e.to_string();
            assert!(
                text.contains("node#11") && text.contains("LiSPSM"),
                "{text}"
            );
        }
        other => panic!("expected a shadower error, got {other:?}"),
    }
    // Nor may it be cascaded.
    let err = sg
        .apply(&SgMessage::SetSgNode {
            id: NodeId(SHADOWER),
            desc: Box::new(SgNodeDesc::Shadower(ShadowerDesc {
                cascades: 2,
                ..warped
            })),
        })
        .expect_err("LiSPSM cascades");
    assert!(err.to_string().contains("LiSPSM"), "{err}");
    // NaN and out-of-range parameters never reach the scene.
    let mut bad = ShadowerDesc::new(NodeId(SUN));
    bad.bias.normal = f32::NAN;
    let err = sg
        .apply(&SgMessage::SetSgNode {
            id: NodeId(SHADOWER),
            desc: Box::new(SgNodeDesc::Shadower(bad)),
        })
        .expect_err("NaN bias");
    assert!(err.to_string().contains("node#11"), "{err}");
    for map_size in [0, 8, 100_000] {
        let bad = ShadowerDesc {
            map_size,
            ..ShadowerDesc::new(NodeId(SUN))
        };
        assert!(
            sg.apply(&SgMessage::SetSgNode {
                id: NodeId(SHADOWER),
                desc: Box::new(SgNodeDesc::Shadower(bad)),
            })
            .is_err()
        );
    }
    // A zero light direction is refused at the light.
    let err = sg
        .apply(&SgMessage::SetSgNode {
            id: NodeId(SUN),
            desc: Box::new(SgNodeDesc::Light(LightDesc::Directional {
                direction: [0.0; 3],
                color: [1.0; 3],
            })),
        })
        .expect_err("zero direction");
    assert!(err.to_string().contains("node#3"), "{err}");
}

/// The viewer's live toggles: overriding the technique gives exactly the frame of a scene whose
/// shadower says so, turning shadows off gives the frame of a scene without a shadower, and
/// `Scene` gives the scene's own frame back.
#[test]
fn view_overrides_equal_the_scenes_they_stand_for() {
    use specus::{RenderSettings, Renderer, ShadowOverride, ShadowTechnique, ViewOverrides};
    let gpu = gpu();
    let frame = |r: &mut Renderer, sg: &SceneGraph| r.render(&gpu, sg).expect("render").rgba8;
    let settings = RenderSettings {
        msaa: 1,
        ..RenderSettings::new(W, H)
    };
    let mut r = Renderer::with_settings(&gpu, settings).expect("renderer");
    let pcf = scene(SUN_45, true, Some(ShadowerDesc::new(NodeId(SUN))));
    let simple_desc = ShadowerDesc {
        map_size: 64,
        ..with_filter(ShadowFilter::Simple)
    };
    let simple = scene(SUN_45, true, Some(simple_desc));
    let none = scene(SUN_45, true, None);
    let own = frame(&mut r, &pcf);
    let want_simple = frame(&mut r, &simple);
    let want_none = frame(&mut r, &none);
    assert!(
        own != want_simple,
        "a coarse map's outline differs from the default's"
    );
    assert!(own != want_none, "the default shadows");
    r.set_overrides(ViewOverrides {
        shadows: ShadowOverride::Technique(ShadowTechnique {
            map_size: simple_desc.map_size,
            filter: simple_desc.filter,
            bias: simple_desc.bias,
            warp: simple_desc.warp,
        }),
        ..ViewOverrides::default()
    });
    assert!(frame(&mut r, &pcf) == want_simple, "technique override");
    r.set_overrides(ViewOverrides {
        shadows: ShadowOverride::Off,
        ..ViewOverrides::default()
    });
    assert!(frame(&mut r, &pcf) == want_none, "shadows off");
    r.set_overrides(ViewOverrides::default());
    assert!(frame(&mut r, &pcf) == own, "back to the scene's own");
}

/// A square lattice of line segments (every `step` metres, both directions, `half` wide) and a
/// point at each crossing, in the plane z = `z`, without normals.
fn lattice(half: f32, step: f32, z: f32) -> (ermes::PrimitivesDesc, ermes::PrimitivesDesc) {
    let n = (2.0 * half / step).round() as u32;
    let mut lines = ermes::PrimitivesDesc {
        topology: ermes::Topology::Lines,
        ..Default::default()
    };
    for i in 0..=n {
        let c = -half + step * i as f32;
        for (a, b) in [([c, -half], [c, half]), ([-half, c], [half, c])] {
            let k = lines.positions.len() as u32;
            lines.positions.extend([[a[0], a[1], z], [b[0], b[1], z]]);
            lines.indices.extend([k, k + 1]);
        }
    }
    let mut points = ermes::PrimitivesDesc {
        topology: ermes::Topology::Points,
        ..Default::default()
    };
    for i in 0..=n {
        for j in 0..=n {
            let (x, y) = (-half + step * i as f32, -half + step * j as f32);
            points.indices.push(points.positions.len() as u32);
            points.positions.push([x, y, z]);
        }
    }
    (lines, points)
}

#[test]
fn lines_and_points_cast_no_shadow() {
    let gpu = gpu();
    // A dense lattice where the occluder would be: drawn into a shadow map, its thin shadows
    // would darken ground pixels under every filter.
    let (lines, points) = lattice(OCCLUDER_HALF, 0.05, OCCLUDER_HEIGHT as f32);
    for (name, s) in filters() {
        let mut sg = scene(SUN_45, false, Some(s));
        element(&mut sg, 300, GROUP, [0.0; 3], grey(), lines.clone());
        element(&mut sg, 400, GROUP, [0.0; 3], grey(), points.clone());
        let frame = render_single_sample(&gpu, &sg);
        let (wrong, acne, ..) = compare(&frame, SUN_45, false);
        assert_eq!(
            (wrong, acne),
            (0, 0),
            "{name}: lines or points cast a shadow"
        );
    }
}

#[test]
fn lines_without_normals_are_lit_facing_the_viewer() {
    let gpu = gpu();
    // The scene's camera and lights, and only the lines: no ground.
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, SgNodeDesc::Camera(camera()), 0);
    let ambient = LightDesc::Ambient { color: [1.0; 3] };
    node(&mut sg, 2, SgNodeDesc::Light(ambient), 0);
    node(
        &mut sg,
        SUN,
        SgNodeDesc::Light(Lamp::from(SUN_45).desc()),
        0,
    );
    let group = SgNodeDesc::Group {
        transform: Transform::IDENTITY,
    };
    node(&mut sg, GROUP, group, 0);
    let (lines, _) = lattice(3.0, 1.0, 0.0);
    element(&mut sg, 300, GROUP, [0.0; 3], grey(), lines);
    let frame = render_single_sample(&gpu, &sg);
    let cam = camera();
    let l = -DVec3::from(SUN_45.map(f64::from)).normalize();
    let background = [frame.rgba8[0], frame.rgba8[1], frame.rgba8[2]];
    let (mut drawn, mut worst) = (0, 0.0f64);
    for y in 0..H {
        for x in 0..W {
            let i = 4 * (y * W + x) as usize;
            if frame.rgba8[i..i + 3] == background {
                continue;
            }
            let p = support::pixel_on_plane(&cam, x, y, 0.0).expect("the plane is in view");
            let n = (DVec3::from(cam.eye) - p).normalize();
            let want = AMBIENT + DIFFUSE * n.dot(l).max(0.0);
            let got = f64::from(specus::render::srgb_to_linear(frame.rgba8[i + 1]));
            worst = worst.max((got - want).abs());
            drawn += 1;
        }
    }
    // 7 + 7 segments of about 110 px across a 160x120 frame, one pixel wide.
    assert!(drawn > 1000, "only {drawn} line pixels");
    assert!(worst < 0.01, "worst error {worst:.4} in linear light");
}
