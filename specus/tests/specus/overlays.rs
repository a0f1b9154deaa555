//! The debug views (`ViewOverrides::debug`) on the shadow test scene seen from above: each draws
//! exactly where its geometry projects and nowhere else, and leaves the frame's own pixels alone.
//! The camera looks straight down from 8 m with +x to the right and +y up the image, so a point
//! `(x, y, z)` lands at pixel `(W/2 + F x / (8 - z), H/2 - F y / (8 - z))`, `F` the focal length in
//! pixels.

use ermes::{BlurParams, GradientParams, NodeId, ShadowFilter, ShadowerDesc};
use glam::DVec2;
use specus::{
    DebugInset, DebugViews, FrameImage, RenderSettings, Renderer, SceneGraph, ViewOverrides,
};

use super::{
    EYE_HEIGHT, H, OCCLUDER_HALF, OCCLUDER_HEIGHT, SUN, SUN_45, W, camera, gpu, lit_in_frame,
    scene, truth, with_filter,
};

/// The focal length in pixels.
fn focal() -> f64 {
    f64::from(H) * 0.5 / (0.5 * f64::from(camera().fov_y_deg)).to_radians().tan()
}

/// Where world point (x, y, z) lands, in continuous pixel coordinates (pixel centres at +0.5).
fn project(x: f64, y: f64, z: f64) -> DVec2 {
    let s = focal() / (EYE_HEIGHT - z);
    DVec2::new(f64::from(W) * 0.5 + x * s, f64::from(H) * 0.5 - y * s)
}

/// The distance from `p` to the segment `a`-`b`.
fn to_segment(p: DVec2, a: DVec2, b: DVec2) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
    (a + ab * t - p).length()
}

/// The frame of `sg` with `debug` on, and without it, from one single-sample renderer.
fn frames(sg: &SceneGraph, debug: DebugViews) -> (FrameImage, FrameImage, bool) {
    let gpu = gpu();
    let settings = RenderSettings {
        msaa: 1,
        ..RenderSettings::new(W, H)
    };
    let mut r = Renderer::with_settings(&gpu, settings).expect("renderer");
    let plain = r.render(&gpu, sg).expect("render");
    r.set_overrides(ViewOverrides {
        debug,
        ..ViewOverrides::default()
    });
    let shown = r.render(&gpu, sg).expect("render with debug views");
    (shown, plain, r.has_wireframe())
}

/// The pixels (centres) where the two frames differ, and whether each has colour `want`.
fn changed(a: &FrameImage, b: &FrameImage, want: [u8; 3]) -> Vec<(DVec2, bool)> {
    let mut out = Vec::new();
    for (i, (p, q)) in a
        .rgba8
        .chunks_exact(4)
        .zip(b.rgba8.chunks_exact(4))
        .enumerate()
    {
        if p != q {
            let (x, y) = (i as u32 % W, i as u32 / W);
            let c = DVec2::new(f64::from(x) + 0.5, f64::from(y) + 0.5);
            out.push((c, p[..3] == want));
        }
    }
    out
}

/// The sRGB bytes of a linear colour, as the frame stores it.
fn srgb(linear: [f32; 3]) -> [u8; 3] {
    linear.map(specus::render::linear_to_srgb)
}

#[test]
fn the_bounding_spheres_are_drawn_where_they_project() {
    let sg = scene(SUN_45, true, None);
    let debug = DebugViews {
        bounds: true,
        ..DebugViews::default()
    };
    let (shown, plain, _) = frames(&sg, debug);
    let diff = changed(&shown, &plain, srgb([1.0, 0.8, 0.05]));
    // The occluder's sphere: centred on its square, radius its half diagonal. Its circle in the
    // plane z = 2 faces the camera; the two others, and those of the ground's sphere, are seen
    // edge-on as the image's centre lines.
    let radius = f64::from(OCCLUDER_HALF) * std::f64::consts::SQRT_2;
    let centre = project(0.0, 0.0, OCCLUDER_HEIGHT);
    let r_px = project(radius, 0.0, OCCLUDER_HEIGHT).x - centre.x;
    let near_lines = |p: DVec2| {
        ((p - centre).length() - r_px).abs() <= 1.5
            || (p.x - centre.x).abs() <= 1.0
            || (p.y - centre.y).abs() <= 1.0
    };
    assert!(!diff.is_empty(), "the bounds drew nothing");
    let stray: Vec<_> = diff.iter().filter(|(p, _)| !near_lines(*p)).collect();
    assert!(stray.is_empty(), "pixels off every circle: {stray:?}");
    assert!(
        diff.iter().all(|(_, c)| *c),
        "the lines have the bounds' colour"
    );
    // The facing circle is drawn all round.
    let covered = (0..64)
        .filter(|k| {
            let a = std::f64::consts::TAU * f64::from(*k) / 64.0;
            let p = centre + DVec2::new(a.cos(), a.sin()) * r_px;
            diff.iter().any(|(q, _)| (*q - p).length() <= 1.5)
        })
        .count();
    assert!(covered >= 62, "{covered} of 64 points of the circle drawn");
    // Without the occluder its circle goes: the overlay follows what culling keeps.
    let (shown, plain, _) = frames(&scene(SUN_45, false, None), debug);
    let on_axes = |p: DVec2| (p.x - centre.x).abs() <= 1.0 || (p.y - centre.y).abs() <= 1.0;
    let ring = changed(&shown, &plain, [0; 3])
        .iter()
        .filter(|(p, _)| ((*p - centre).length() - r_px).abs() <= 1.5 && !on_axes(*p))
        .count();
    assert_eq!(ring, 0, "no occluder, no circle");
}

#[test]
fn the_wireframe_draws_every_edge_and_nothing_else() {
    let sg = scene(SUN_45, true, None);
    let debug = DebugViews {
        wireframe: true,
        ..DebugViews::default()
    };
    let (shown, plain, has) = frames(&sg, debug);
    assert!(has, "the test adapter rasterises polygons as lines");
    let diff = changed(&shown, &plain, srgb([0.1, 1.0, 0.3]));
    let z = OCCLUDER_HEIGHT;
    let h = f64::from(OCCLUDER_HALF);
    let c = [
        project(-h, -h, z),
        project(h, -h, z),
        project(h, h, z),
        project(-h, h, z),
    ];
    // The occluder's outline and diagonal (triangles 0-1-2 and 0-2-3), and the ground's diagonal
    // (its outline is out of the frame).
    let g = [project(-8.0, -8.0, 0.0), project(8.0, 8.0, 0.0)];
    let edges = [
        (c[0], c[1]),
        (c[1], c[2]),
        (c[2], c[3]),
        (c[3], c[0]),
        (c[0], c[2]),
        (g[0], g[1]),
    ];
    let stray: Vec<_> = diff
        .iter()
        .filter(|(p, _)| edges.iter().all(|(a, b)| to_segment(*p, *a, *b) > 1.5))
        .collect();
    assert!(stray.is_empty(), "pixels off every edge: {stray:?}");
    assert!(
        diff.iter().all(|(_, c)| *c),
        "the edges have the wire colour"
    );
    for (k, (a, b)) in edges[..5].iter().enumerate() {
        let n = 40;
        let covered = (0..=n)
            .filter(|i| {
                let p = *a + (*b - *a) * (f64::from(*i) / f64::from(n));
                diff.iter().any(|(q, _)| (*q - p).length() <= 1.5)
            })
            .count();
        assert!(
            covered as u32 >= n - 1,
            "edge {k}: {covered} of {} points",
            n + 1
        );
    }
}

/// The inset's rectangle for a source of aspect `aspect` (35% of the height, 8 px margin).
fn inset(aspect: f64) -> (u32, u32, u32, u32) {
    let h = (f64::from(H) * 0.35).floor();
    let w = (h * aspect).floor();
    ((W - 8 - w as u32), (H - 8 - h as u32), w as u32, h as u32)
}

#[test]
fn the_shadow_map_inset_shows_the_occluder_nearer_the_light() {
    let sun_down = [0.0, 0.0, -1.0];
    let sg = scene(sun_down, true, Some(ShadowerDesc::new(NodeId(SUN))));
    let debug = DebugViews {
        inset: DebugInset::ShadowMap,
        ..DebugViews::default()
    };
    let (shown, plain, _) = frames(&sg, debug);
    let (x0, y0, w, h) = inset(1.0);
    let diff = changed(&shown, &plain, [0; 3]);
    assert!(!diff.is_empty(), "the inset drew nothing");
    for (p, _) in &diff {
        let (x, y) = (p.x as u32, p.y as u32);
        assert!(
            (x0..x0 + w).contains(&x) && (y0..y0 + h).contains(&y),
            "pixel ({x}, {y}) outside the inset {x0},{y0} {w}x{h}"
        );
    }
    let texel = |u: f64, v: f64| {
        let (x, y) = (
            x0 + (u * f64::from(w)) as u32,
            y0 + (v * f64::from(h)) as u32,
        );
        let i = ((y * W + x) * 4) as usize;
        [shown.rgba8[i], shown.rgba8[i + 1], shown.rgba8[i + 2]]
    };
    // The map is fitted to the ground the camera sees (with a margin, left cleared), centred under
    // it: the occluder, 2 m nearer the light, is its brighter centre; the ground round it is darker
    // but drawn (grey, not the dark blue of the cleared far plane).
    let (centre, corner) = (texel(0.5, 0.5), texel(0.2, 0.2));
    assert!(
        centre[0] > corner[0] + 10,
        "occluder {centre:?} vs ground {corner:?}"
    );
    assert!(
        corner[0] > 0 && corner[0] == corner[2],
        "the ground is in the map: {corner:?}"
    );
    // Without a shadower there is no map: the frame is untouched.
    let (shown, plain, _) = frames(&scene(sun_down, true, None), debug);
    assert!(shown.rgba8 == plain.rgba8, "no map, no inset");
}

#[test]
fn the_shadow_mask_inset_is_the_mask_the_frame_was_shaded_with() {
    let gradient = with_filter(ShadowFilter::Gradient {
        params: GradientParams::default(),
        blur: BlurParams::default(),
    });
    let sg = scene(SUN_45, true, Some(gradient));
    let debug = DebugViews {
        inset: DebugInset::ShadowMask,
        ..DebugViews::default()
    };
    let (shown, plain, _) = frames(&sg, debug);
    let (x0, y0, w, h) = inset(f64::from(W) / f64::from(H));
    let t = truth(SUN_45, true);
    let lit = lit_in_frame(&plain, &t);
    // Each inset pixel shows the mask texel of a frame pixel: dark where the frame is shadowed.
    let (mut agree, mut ground) = (0, 0);
    for j in 0..h {
        for i in 0..w {
            let fx = ((f64::from(i) + 0.5) / f64::from(w) * f64::from(W)) as u32;
            let fy = ((f64::from(j) + 0.5) / f64::from(h) * f64::from(H)) as u32;
            let k = (fy * W + fx) as usize;
            if t[k].is_none() {
                continue;
            }
            ground += 1;
            let v = shown.rgba8[(((y0 + j) * W + x0 + i) * 4) as usize];
            agree += usize::from((v > 128) == lit[k]);
        }
    }
    assert!(ground > w * h / 2, "{ground} ground texels");
    assert!(
        agree as f64 >= 0.97 * f64::from(ground),
        "{agree} of {ground} inset pixels agree with the frame's shading"
    );
    // A PCF shadower has no mask: nothing is drawn.
    let pcf = scene(SUN_45, true, Some(ShadowerDesc::new(NodeId(SUN))));
    let (shown, plain, _) = frames(&pcf, debug);
    assert!(shown.rgba8 == plain.rgba8, "no mask, no inset");
}
