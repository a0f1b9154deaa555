//! Point and spot lights (seed G9) against the fixed-function formulas evaluated on the CPU, in f64,
//! at each pixel's surface point: a large flat quad lit by one light, read back without MSAA.

use crate::support;

use ermes::{CameraDesc, LightDesc, MaterialDesc, SgNodeDesc};
use glam::DVec3;
use specus::SceneGraph;
use support::{
    H, W, element, encode, gpu, matte, node, pixel_on_plane, quad, render_single_sample,
};

/// The shader's lighting of a point `p` with normal +Z (eye at `eye`), in f64. Returns the linear
/// colour and the spot's `cos(angle) - cos(cutoff)` (infinite for point lights), for skipping pixels
/// at the cone's edge where the test cannot tell the side.
fn shade(light: &LightDesc, m: &MaterialDesc, p: DVec3, eye: DVec3) -> ([f64; 3], f64) {
    let n = DVec3::Z;
    let (pos, color, k) = match *light {
        LightDesc::Point {
            position,
            color,
            attenuation,
        }
        | LightDesc::Spot {
            position,
            color,
            attenuation,
            ..
        } => (DVec3::from(position), color, attenuation),
        _ => unreachable!("only point and spot lights are tested here"),
    };
    let to_light = pos - p;
    let d = to_light.length();
    let l = to_light / d;
    let [kc, kl, kq] = k.map(f64::from);
    let mut scale = 1.0 / (kc + kl * d + kq * d * d);
    let mut edge = f64::INFINITY;
    if let LightDesc::Spot {
        direction,
        cutoff_deg,
        exponent,
        ..
    } = *light
    {
        let dir = DVec3::from(direction.map(f64::from)).normalize();
        let cos_angle = (-l).dot(dir);
        let cos_cut = f64::from(cutoff_deg).to_radians().cos();
        edge = cos_angle - cos_cut;
        scale *= if cos_angle < cos_cut {
            0.0
        } else {
            cos_angle.max(0.0).powf(f64::from(exponent))
        };
    }
    let ndl = n.dot(l).max(0.0);
    let v = (eye - p).normalize();
    let spec = if ndl > 0.0 && m.shininess > 0.0 {
        n.dot((l + v).normalize())
            .max(0.0)
            .powf(f64::from(m.shininess))
    } else {
        0.0
    };
    let rgb = std::array::from_fn(|i| {
        let lit = f64::from(m.diffuse[i]) * ndl + f64::from(m.specular[i]) * spec;
        (lit * f64::from(color[i]) * scale).clamp(0.0, 1.0)
    });
    (rgb, edge)
}

/// Renders the quad (centred on `origin`) lit by `light` alone and compares every pixel on it with
/// [`shade`]; returns how many pixels were compared and how many of them are lit.
fn check(origin: [f64; 3], eye_offset: [f64; 3], light: LightDesc, label: &str) -> (usize, usize) {
    let g = gpu();
    let o = DVec3::from(origin);
    let cam = CameraDesc {
        eye: (o + DVec3::from(eye_offset)).to_array(),
        target: origin,
        up: [0.0, 0.0, 1.0],
        fov_y_deg: 60.0,
        near: 0.1,
        far: 1000.0,
    };
    let material = MaterialDesc {
        specular: [0.3, 0.3, 0.3],
        shininess: 20.0,
        ..matte([0.8, 0.6, 0.4, 1.0])
    };
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, SgNodeDesc::Camera(cam), 0);
    node(&mut sg, 2, SgNodeDesc::Light(light), 0);
    element(&mut sg, 10, 0, origin, material, quad(200.0));
    let f = render_single_sample(&g, &sg);
    let eye = DVec3::from(cam.eye);
    let (mut compared, mut lit, mut worst) = (0, 0, (0u8, 0, 0));
    for y in 0..H {
        for x in 0..W {
            let Some(p) = pixel_on_plane(&cam, x, y, origin[2]) else {
                continue;
            };
            if (p - o).abs().max_element() > 199.0 {
                continue;
            }
            let (rgb, edge) = shade(&light, &material, p, eye);
            if edge.abs() < 2e-3 {
                continue;
            }
            let want = rgb.map(encode);
            let got = f.pixel(x, y);
            let err = (0..3).map(|i| got[i].abs_diff(want[i])).max().unwrap_or(0);
            if err > worst.0 {
                worst = (err, x, y);
            }
            compared += 1;
            if want.iter().any(|&c| c > 10) {
                lit += 1;
            }
        }
    }
    eprintln!("{label}: {compared} pixels compared, {lit} lit, worst {worst:?}");
    assert!(
        worst.0 <= 3,
        "{label}: pixel ({}, {}) is off by {}/255",
        worst.1,
        worst.2,
        worst.0
    );
    support::check_reference(&f, &format!("light-{}", label.replace(' ', "-")));
    (compared, lit)
}

#[test]
fn point_light_matches_the_attenuated_phong_formula() {
    let light = LightDesc::Point {
        position: [1.0, 0.5, 2.0],
        color: [1.0, 0.9, 0.8],
        attenuation: [0.5, 0.2, 0.05],
    };
    let (compared, lit) = check([0.0; 3], [0.0, -6.0, 8.0], light, "point");
    assert!(
        compared > (W * H / 2) as usize && lit > 1000,
        "{compared} {lit}"
    );
}

#[test]
fn spot_light_matches_cone_exponent_and_attenuation() {
    let light = LightDesc::Spot {
        position: [0.0, 0.0, 3.0],
        direction: [0.3, 0.2, -1.0],
        color: [1.5, 1.5, 1.5],
        cutoff_deg: 25.0,
        exponent: 10.0,
        attenuation: [1.0, 0.05, 0.0],
    };
    let (compared, lit) = check([0.0; 3], [0.0, -6.0, 8.0], light, "spot");
    assert!(
        compared > (W * H / 2) as usize && lit > 300,
        "{compared} {lit}"
    );
}

#[test]
fn grazing_spot_light_matches() {
    // Nearly parallel to the quad: N·L is small everywhere it lands, the cone meets the plane in a
    // long ellipse-like patch.
    let light = LightDesc::Spot {
        position: [-6.0, 0.0, 0.4],
        direction: [1.0, 0.1, -0.08],
        color: [6.0, 6.0, 6.0],
        cutoff_deg: 15.0,
        exponent: 2.0,
        attenuation: [1.0, 0.0, 0.01],
    };
    let (compared, lit) = check([0.0; 3], [0.0, -6.0, 8.0], light, "grazing spot");
    assert!(
        compared > (W * H / 2) as usize && lit > 100,
        "{compared} {lit}"
    );
}

#[test]
fn far_point_light_at_huge_coordinates_matches() {
    // The whole scene 1.5e11 m from the origin, the light 5 km above the quad; quadratic attenuation
    // brings it back to about unit strength.
    let o = [1.5e11, -2.0e10, 3.0e9];
    let light = LightDesc::Point {
        position: [o[0] + 300.0, o[1] + 200.0, o[2] + 5000.0],
        color: [1.0, 1.0, 1.0],
        attenuation: [0.0, 0.0, 4.0e-8],
    };
    let (compared, lit) = check(o, [0.0, -6.0, 8.0], light, "far point");
    assert!(
        compared > (W * H / 2) as usize && lit > 1000,
        "{compared} {lit}"
    );
}

/// A light lights the subtree of the group it is attached to (render state, seed G1/G2): two quads
/// under two groups; the sun attached to group A lights only A's quad, the sky attached to the root
/// lights both. Each quad's centre is checked against the formula with its own set of lights.
#[test]
fn a_light_lights_only_the_subtree_of_its_group() {
    let g = gpu();
    let cam = CameraDesc {
        eye: [0.0, 0.0, 10.0],
        target: [0.0; 3],
        up: [0.0, 1.0, 0.0],
        fov_y_deg: 60.0,
        near: 0.1,
        far: 100.0,
    };
    let material = MaterialDesc {
        ambient: [0.5; 3],
        ..matte([0.8, 0.6, 0.4, 1.0])
    };
    let mut sg = SceneGraph::new();
    node(&mut sg, 1, SgNodeDesc::Camera(cam), 0);
    let group = || SgNodeDesc::Group {
        transform: ermes::Transform::IDENTITY,
    };
    node(&mut sg, 100, group(), 0);
    node(&mut sg, 200, group(), 0);
    let sun = LightDesc::Directional {
        direction: [0.0, 0.0, -1.0],
        color: [0.7, 0.7, 0.7],
    };
    node(&mut sg, 101, SgNodeDesc::Light(sun), 100);
    node(
        &mut sg,
        2,
        SgNodeDesc::Light(LightDesc::Ambient {
            color: [0.25, 0.25, 0.25],
        }),
        0,
    );
    element(&mut sg, 110, 100, [-2.5, 0.0, 0.0], material, quad(2.0));
    element(&mut sg, 210, 200, [2.5, 0.0, 0.0], material, quad(2.0));
    let f = render_single_sample(&g, &sg);
    let at = |x: f64| {
        let px = (f64::from(W) / 2.0 + x / (10.0 * (30f64).to_radians().tan()) * f64::from(H) / 2.0)
            as u32;
        f.pixel(px, H / 2)
    };
    // Ambient term 0.5 x 0.25 from the root's sky; diffuse x 0.7 where the sun reaches (N.L = 1).
    let expect = |lit: f64| [0.8, 0.6, 0.4].map(|d| encode(0.5 * 0.25 + d * lit));
    let (a, b) = (at(-2.5), at(2.5));
    let (want_a, want_b) = (expect(0.7), expect(0.0));
    for k in 0..3 {
        assert!(
            a[k].abs_diff(want_a[k]) <= 2,
            "group A's quad {a:?}, want {want_a:?}"
        );
        assert!(
            b[k].abs_diff(want_b[k]) <= 2,
            "group B's quad {b:?}, want {want_b:?}"
        );
    }
}
