//! The SH core against references: closed forms of the low bands, orthonormality by exact
//! quadrature, the clamped cosine's analytic zonal coefficients, and rotations (orthogonality,
//! composition, agreement with rotated evaluation and with projection of the rotated function).

use glam::{DMat3, DVec3};

use super::*;

/// `∫ f dω` exactly for polynomials in z of degree < 2·nz and trigonometric degree in φ < nphi.
fn integrate(nz: usize, nphi: usize, mut f: impl FnMut(DVec3) -> f64) -> f64 {
    let mut sum = 0.0;
    for (z, w) in gauss_legendre(nz) {
        let r = (1.0 - z * z).sqrt();
        for k in 0..nphi {
            let phi = std::f64::consts::TAU * (k as f64 + 0.5) / nphi as f64;
            sum += w * f(DVec3::new(r * phi.cos(), r * phi.sin(), z));
        }
    }
    sum * std::f64::consts::TAU / nphi as f64
}

fn random_dirs(n: usize, seed: u64) -> Vec<DVec3> {
    samples(Sampling::Uniform, n, seed)
        .into_iter()
        .map(|s| s.dir)
        .collect()
}

#[test]
fn the_low_bands_are_their_closed_forms() {
    let pi = std::f64::consts::PI;
    for d in random_dirs(50, 1) {
        let (x, y, z) = (d.x, d.y, d.z);
        let y_ = eval(3, d);
        let want = [
            0.5 / pi.sqrt(),
            (3.0 / (4.0 * pi)).sqrt() * y,
            (3.0 / (4.0 * pi)).sqrt() * z,
            (3.0 / (4.0 * pi)).sqrt() * x,
            0.5 * (15.0 / pi).sqrt() * x * y,
            0.5 * (15.0 / pi).sqrt() * y * z,
            0.25 * (5.0 / pi).sqrt() * (3.0 * z * z - 1.0),
            0.5 * (15.0 / pi).sqrt() * x * z,
            0.25 * (15.0 / pi).sqrt() * (x * x - y * y),
        ];
        for (i, (a, b)) in y_.iter().zip(want).enumerate() {
            assert!((a - b).abs() < 1e-14, "Y[{i}] at {d}: {a} vs {b}");
        }
    }
}

#[test]
fn the_basis_is_orthonormal_to_band_20_and_finite_to_band_40() {
    let order = 21;
    let n = coefficient_count(order);
    // Products of two band-20 harmonics: degree 40 in z, 40 in φ.
    let nodes = gauss_legendre(24);
    let nphi = 44;
    let mut gram = vec![0.0; n * n];
    let mut y = vec![0.0; n];
    for (z, w) in &nodes {
        let r = (1.0 - z * z).sqrt();
        for k in 0..nphi {
            let phi = std::f64::consts::TAU * (k as f64 + 0.5) / nphi as f64;
            eval_into(order, DVec3::new(r * phi.cos(), r * phi.sin(), *z), &mut y);
            let wk = w * std::f64::consts::TAU / nphi as f64;
            for i in 0..n {
                for j in 0..=i {
                    gram[i * n + j] += wk * y[i] * y[j];
                }
            }
        }
    }
    let mut worst = 0.0f64;
    for i in 0..n {
        for j in 0..=i {
            let want = if i == j { 1.0 } else { 0.0 };
            worst = worst.max((gram[i * n + j] - want).abs());
        }
    }
    assert!(worst < 1e-12, "orthonormality error {worst:e}");
    // Band 40 and beyond: finite everywhere, poles and equator included.
    for d in [DVec3::Z, -DVec3::Z, DVec3::X, DVec3::new(1e-9, 0.0, 1.0)]
        .into_iter()
        .chain(random_dirs(20, 2))
    {
        assert!(eval(61, d).iter().all(|v| v.is_finite()), "{d}");
    }
}

#[test]
fn the_clamped_cosine_projects_to_its_analytic_zonal_coefficients() {
    let order = 21;
    // Exact quadrature cannot take the kink at z = 0: integrate each hemisphere on its own.
    for l in 0..order {
        let numeric = {
            let nodes = gauss_legendre(40);
            nodes
                .iter()
                .map(|(t, w)| {
                    let z = 0.5 * (t + 1.0); // [0, 1]
                    let y = eval(order, DVec3::new((1.0 - z * z).sqrt(), 0.0, z));
                    0.5 * w * z * y[index(l, 0)] * std::f64::consts::TAU
                })
                .sum::<f64>()
        };
        let analytic = clamped_cosine_zonal(l);
        assert!(
            (numeric - analytic).abs() < 1e-13,
            "l = {l}: {numeric} vs {analytic}"
        );
    }
    // Monte Carlo at 4096 samples: jittered and shifted Hammersley within 1% of the L2 norm.
    let cosine = |d: DVec3| d.z.max(0.0);
    let truth: Vec<f64> = (0..coefficient_count(4))
        .map(|i| {
            let l = (i as f64).sqrt() as usize;
            if i == index(l, 0) {
                clamped_cosine_zonal(l)
            } else {
                0.0
            }
        })
        .collect();
    let norm = truth.iter().map(|v| v * v).sum::<f64>().sqrt();
    for sampling in [Sampling::Jittered, Sampling::Hammersley] {
        let c = project(4, &samples(sampling, 4096, 7), cosine);
        let err = c
            .iter()
            .zip(&truth)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        assert!(
            err < 0.01 * norm,
            "{sampling:?}: relative error {}",
            err / norm
        );
    }
    // The same seed gives the same samples.
    assert_eq!(
        samples(Sampling::Jittered, 256, 3),
        samples(Sampling::Jittered, 256, 3)
    );
    assert_ne!(
        samples(Sampling::Hammersley, 256, 3),
        samples(Sampling::Hammersley, 256, 4)
    );
}

fn rotations() -> Vec<DMat3> {
    vec![
        DMat3::from_axis_angle(DVec3::new(1.0, 2.0, 3.0).normalize(), 0.7),
        DMat3::from_axis_angle(DVec3::Z, 2.1),
        DMat3::from_axis_angle(DVec3::X, std::f64::consts::PI),
        DMat3::from_euler(glam::EulerRot::ZYZ, 0.3, 1.9, -2.4),
        DMat3::from_axis_angle(DVec3::Y, 1e-7),
    ]
}

fn max_abs(a: impl Iterator<Item = f64>) -> f64 {
    a.fold(0.0, |m, v| m.max(v.abs()))
}

#[test]
fn rotation_matrices_are_orthogonal_and_compose_to_band_20() {
    let order = 21;
    let rs = rotations();
    for r in &rs {
        let m = Rotation::new(*r, order);
        for l in 0..order {
            let b = m.band(l);
            let n = 2 * l + 1;
            let err = max_abs((0..n * n).map(|k| {
                let (i, j) = (k / n, k % n);
                let dot: f64 = (0..n).map(|t| b[i * n + t] * b[j * n + t]).sum();
                dot - if i == j { 1.0 } else { 0.0 }
            }));
            assert!(err < 1e-12, "band {l}: M Mᵀ - I = {err:e}");
        }
    }
    for a in &rs {
        for b in &rs {
            let (ma, mb, mab) = (
                Rotation::new(*a, order),
                Rotation::new(*b, order),
                Rotation::new(*a * *b, order),
            );
            for l in 0..order {
                let n = 2 * l + 1;
                let (x, y, z) = (ma.band(l), mb.band(l), mab.band(l));
                let err = max_abs((0..n * n).map(|k| {
                    let (i, j) = (k / n, k % n);
                    let prod: f64 = (0..n).map(|t| x[i * n + t] * y[t * n + j]).sum();
                    prod - z[k]
                }));
                assert!(err < 1e-12, "band {l}: M(a) M(b) - M(ab) = {err:e}");
            }
        }
    }
}

#[test]
fn rotated_coefficients_are_the_rotated_function() {
    let order = 21;
    for r in rotations() {
        let m = Rotation::new(r, order);
        // Pointwise: Y(R ω) = M Y(ω).
        for d in random_dirs(10, 5) {
            let mut y = eval(order, d);
            m.apply(&mut y);
            let want = eval(order, r * d);
            let err = max_abs(y.iter().zip(&want).map(|(a, b)| a - b));
            assert!(err < 1e-11, "Y(Rω) vs M Y(ω): {err:e}");
        }
    }
    // Rotate then project equals project then rotate (order 6, exact quadrature).
    let order = 6;
    let f = |d: DVec3| (d.x + 0.3 * d.y * d.z - 0.2).powi(2) + d.z.powi(3);
    let coefficients = |g: &dyn Fn(DVec3) -> f64| -> Vec<f64> {
        let mut y = vec![0.0; coefficient_count(order)];
        (0..coefficient_count(order))
            .map(|i| {
                integrate(12, 16, |d| {
                    eval_into(order, d, &mut y);
                    g(d) * y[i]
                })
            })
            .collect()
    };
    let r = rotations()[0];
    let mut c = coefficients(&f);
    Rotation::new(r, order).apply(&mut c);
    let rotated = coefficients(&|d: DVec3| f(r.transpose() * d));
    let err = max_abs(c.iter().zip(&rotated).map(|(a, b)| a - b));
    assert!(
        err < 1e-12,
        "project-then-rotate vs rotate-then-project: {err:e}"
    );
}

#[test]
fn unshadowed_transfer_is_the_rotated_clamped_cosine() {
    let order = 8;
    for n in random_dirs(6, 11) {
        let exact = unshadowed(order, n);
        // The same by rotating the zonal coefficients from +z to n.
        let axis = DVec3::Z.cross(n);
        let r = if axis.length() < 1e-12 {
            DMat3::IDENTITY
        } else {
            DMat3::from_axis_angle(axis.normalize(), DVec3::Z.dot(n).clamp(-1.0, 1.0).acos())
        };
        let mut zonal = vec![0.0; coefficient_count(order)];
        for l in 0..order {
            zonal[index(l, 0)] = clamped_cosine_zonal(l);
        }
        Rotation::new(r, order).apply(&mut zonal);
        let err = max_abs(exact.iter().zip(&zonal).map(|(a, b)| a - b));
        assert!(err < 1e-12, "addition theorem vs rotation: {err:e}");
        // And by the Monte Carlo estimator with nothing in the way: within 1% (L2) at 4096
        // jittered samples.
        let empty = crate::raycast::Bvh::build(&[]).expect("empty");
        let s = samples(Sampling::Jittered, 4096, 5);
        let mc = shadowed(order, DVec3::ZERO, n, &empty, &s, 0.0);
        let norm = exact.iter().map(|v| v * v).sum::<f64>().sqrt();
        let err = exact
            .iter()
            .zip(&mc)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        eprintln!(
            "unshadowed transfer by Monte Carlo, normal {n}: {:.3e}",
            err / norm
        );
        assert!(err < 0.01 * norm, "Monte Carlo: {}", err / norm);
    }
}

/// A point at the origin under a square roof of half-size 1 at height 1: the shadowed transfer
/// traced through the BVH against a brute-force reference (a fine midpoint grid over the square of
/// sample space with the visibility computed analytically).
/// A 2 m square roof at z = 1 over the origin, two triangles.
fn square_roof() -> [[glam::Vec3; 3]; 2] {
    let p = |x: f32, y: f32| glam::Vec3::new(x, y, 1.0);
    [
        [p(-1.0, -1.0), p(1.0, -1.0), p(1.0, 1.0)],
        [p(-1.0, -1.0), p(1.0, 1.0), p(-1.0, 1.0)],
    ]
}

#[test]
fn shadowed_transfer_of_a_square_roof_matches_brute_force() {
    use crate::raycast::Bvh;
    let order = 4;
    let roof = square_roof();
    let bvh = Bvh::build(&roof).expect("finite");
    let visible = |d: DVec3| !(d.z > 0.0 && d.x.abs() < d.z && d.y.abs() < d.z);
    for normal in [DVec3::Z, DVec3::new(0.6, 0.0, 0.8)] {
        let k = 1200;
        let cells: Vec<Sample> = (0..k * k)
            .map(|i| {
                let (u, v) = (
                    ((i / k) as f64 + 0.5) / k as f64,
                    ((i % k) as f64 + 0.5) / k as f64,
                );
                let z = 1.0 - 2.0 * u;
                let r = (1.0 - z * z).max(0.0).sqrt();
                let phi = std::f64::consts::TAU * v;
                Sample {
                    dir: DVec3::new(r * phi.cos(), r * phi.sin(), z),
                    uv: [u, v],
                }
            })
            .collect();
        let reference = project(order, &cells, |d| {
            if visible(d) {
                normal.dot(d).max(0.0)
            } else {
                0.0
            }
        });
        let norm = reference.iter().map(|v| v * v).sum::<f64>().sqrt();
        let unshadowed_norm = unshadowed(order, normal)
            .iter()
            .map(|v| v * v)
            .sum::<f64>()
            .sqrt();
        assert!(
            norm < 0.9 * unshadowed_norm,
            "the roof shadows: {norm} vs {unshadowed_norm}"
        );
        for sampling in [Sampling::Jittered, Sampling::Hammersley] {
            let s = samples(sampling, 4096, 9);
            let traced = shadowed(order, DVec3::ZERO, normal, &bvh, &s, 1e-6);
            let err = traced
                .iter()
                .zip(&reference)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt();
            eprintln!(
                "shadowed transfer, {sampling:?}, normal {normal}: {:.3e}",
                err / norm
            );
            assert!(
                err < 0.01 * norm,
                "{sampling:?} {normal}: relative error {}",
                err / norm
            );
            // The same seed, the same result.
            assert_eq!(traced, shadowed(order, DVec3::ZERO, normal, &bvh, &s, 1e-6));
        }
    }
}

/// The precision the GPU sees: band-20 rotations built in f64 and applied in f32 (matrix, input and
/// sums in f32) against the f64 result, for unit-norm coefficient vectors.
#[test]
fn rotation_applied_in_f32_stays_within_its_stated_error() {
    let order = 21;
    let m = Rotation::new(rotations()[3], order);
    let c: Vec<f64> = random_dirs(1, 21)
        .into_iter()
        .flat_map(|d| eval(order, d))
        .collect();
    let norm = c.iter().map(|v| v * v).sum::<f64>().sqrt();
    let c: Vec<f64> = c.iter().map(|v| v / norm).collect();
    let mut want = c.clone();
    m.apply(&mut want);
    let mut worst = [0.0f64; 21];
    for (l, w) in worst.iter_mut().enumerate() {
        let (start, n) = (l * l, 2 * l + 1);
        let b = m.band(l);
        for i in 0..n {
            let got: f32 = (0..n)
                .map(|j| b[i * n + j] as f32 * c[start + j] as f32)
                .sum();
            *w = w.max((f64::from(got) - want[start + i]).abs());
        }
    }
    let shown: Vec<String> = worst.iter().map(|e| format!("{e:.1e}")).collect();
    eprintln!("f32 rotation error per band: {}", shown.join(" "));
    assert!(worst.iter().all(|e| *e < 1e-7), "{worst:?}");
}

/// Legendre polynomial P_l(x) by its three-term recurrence.
fn legendre(l: usize, x: f64) -> f64 {
    let (mut p0, mut p1) = (1.0, x);
    if l == 0 {
        return 1.0;
    }
    for k in 2..=l {
        let kf = k as f64;
        (p0, p1) = (p1, ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf);
    }
    p1
}

/// A sun on an unshadowed surface: transfer · light is the clamped cosine's Legendre series cut at
/// the order (Funk–Hecke), which tends to max(n·d, 0); and moving the sun by a rotation of its
/// coefficients gives the coefficients of the moved sun.
#[test]
fn a_sun_relights_an_unshadowed_surface_as_the_clamped_cosine_series() {
    let pi = std::f64::consts::PI;
    let dirs = random_dirs(12, 31);
    for order in [4, 12, 24] {
        let mut worst_truth = 0.0f64;
        for w in dirs.windows(2) {
            let (n, d) = (w[0], w[1]);
            let got = shade(&unshadowed(order, n), &directional(order, d, 2.0));
            let series: f64 = (0..order)
                .map(|l| {
                    clamped_cosine_zonal(l)
                        * ((2 * l + 1) as f64 / (4.0 * pi)).sqrt()
                        * legendre(l, n.dot(d))
                })
                .sum::<f64>()
                * 2.0;
            assert!(
                (got - series).abs() < 1e-12,
                "order {order}: {got} vs {series}"
            );
            worst_truth = worst_truth.max((got - 2.0 * n.dot(d).max(0.0)).abs());
        }
        // The truncation error falls with the order (the kink at n·d = 0 limits it).
        let bound = match order {
            4 => 0.25,
            12 => 0.06,
            _ => 0.03,
        };
        assert!(worst_truth < bound, "order {order}: {worst_truth}");
    }
    let order = 8;
    let r = rotations()[0];
    let d = DVec3::new(0.3, -0.5, 0.8).normalize();
    let mut moved = directional(order, d, 1.0);
    Rotation::new(r, order).apply(&mut moved);
    let want = directional(order, r * d, 1.0);
    let err = max_abs(moved.iter().zip(&want).map(|(a, b)| a - b));
    assert!(err < 1e-12, "rotating the sun's coefficients: {err:e}");
}

/// A 6x6-vertex ground square of side 2 at z = 0 with a 0.5-wide roof square at z = 0.5 over its
/// centre (facing down and up), as bake meshes.
pub(super) fn roofed_ground() -> Vec<BakeMesh> {
    let grid = |z: f64, half: f64, k: usize, up: f64| {
        let mut m = BakeMesh::default();
        for j in 0..k {
            for i in 0..k {
                let s = |a: usize| -half + 2.0 * half * a as f64 / (k - 1) as f64;
                m.positions.push(DVec3::new(s(i), s(j), z));
                m.normals.push(DVec3::new(0.0, 0.0, up));
            }
        }
        for j in 0..k - 1 {
            for i in 0..k - 1 {
                let v = (j * k + i) as u32;
                let k = k as u32;
                m.indices.extend([v, v + 1, v + k + 1, v, v + k + 1, v + k]);
            }
        }
        m
    };
    vec![grid(0.0, 1.0, 6, 1.0), grid(0.5, 0.25, 2, -1.0)]
}

#[test]
fn a_bake_is_the_same_for_any_number_of_threads_and_refines_a_rough_pass() {
    let job = BakeJob {
        order: 4,
        samples: 256,
        sampling: Sampling::Jittered,
        shadowed: true,
        seed: 7,
        sun: Some(DVec3::Z),
        bounces: 0,
        meshes: roofed_ground(),
    };
    let collect = |threads: usize| {
        let chunks = Baker::start(job.clone(), threads).finish();
        let mut full: Vec<_> = chunks
            .iter()
            .filter(|c| c.pass == BakePass::Full)
            .map(|c| (c.mesh, c.first, c.coefficients.clone()))
            .collect();
        full.sort_by_key(|c| (c.0, c.1));
        let mut rough: Vec<_> = chunks
            .into_iter()
            .filter(|c| c.pass == BakePass::Rough)
            .map(|c| (c.mesh, c.first, c.coefficients))
            .collect();
        rough.sort_by_key(|c| (c.0, c.1));
        (rough, full)
    };
    let (rough1, full1) = collect(1);
    let (rough3, full3) = collect(3);
    assert_eq!(full1, full3, "full pass differs between 1 and 3 threads");
    assert_eq!(rough1, rough3);
    assert_eq!(full1.len(), 2);
    let ground = &full1[0].2;
    let n = 16;
    assert_eq!(ground.len(), 36 * n);
    // Each ground vertex's full transfer: against the brute-force integral of the same samples.
    let bvh_tris: Vec<[glam::Vec3; 3]> = job
        .meshes
        .iter()
        .flat_map(|m| {
            m.indices
                .chunks_exact(3)
                .map(|t| [t[0], t[1], t[2]].map(|i| m.positions[i as usize].as_vec3()))
                .collect::<Vec<_>>()
        })
        .collect();
    let bvh = crate::raycast::Bvh::build(&bvh_tris).expect("finite");
    let m = &job.meshes[0];
    let lift = 1e-4 * 8f64.sqrt();
    let points = super::bake::ray_points(m, &m.normals, lift);
    assert_eq!(
        points[14], m.positions[14],
        "an inner vertex of a grid does not move"
    );
    assert!((points[0] - m.positions[0]).length() <= lift * 1.000001);
    for v in [0, 14, 21, 35] {
        let pool = super::bake::sample_pool(4, Sampling::Jittered, 256, 7);
        let set = super::bake::pool_set(&pool, 7, 0, v);
        let want = shadowed_in(set, points[v], m.normals[v], &bvh, lift);
        for (i, (&g, w)) in ground[v * n..(v + 1) * n].iter().zip(&want).enumerate() {
            assert!(
                (f64::from(g) - w).abs() < 1e-6,
                "vertex {v} coefficient {i}"
            );
        }
    }
    // Under the roof (vertex 14 is at (-0.2, 0.2)), the rough pass is dark towards the sun and the
    // full one lit from the side; in the open (vertex 0) the rough pass is the unshadowed transfer.
    let sun = directional(4, DVec3::Z, 1.0);
    let shade_of = |c: &[f32]| shade(&c.iter().map(|&x| f64::from(x)).collect::<Vec<_>>(), &sun);
    let rough = &rough1[0].2;
    assert_eq!(shade_of(&rough[14 * n..15 * n]), 0.0);
    let (under, open_sky) = (shade_of(&ground[14 * n..15 * n]), shade_of(&ground[0..n]));
    assert!(under < 0.8 * open_sky, "{under} vs {open_sky}");
    let open = unshadowed(4, DVec3::Z);
    for (a, b) in rough[0..n].iter().zip(&open) {
        assert_eq!(f64::from(*a), *b as f32 as f64);
    }
}

#[test]
fn a_dropped_bake_stops_and_an_empty_one_is_done() {
    let mut meshes = roofed_ground();
    meshes[0].normals.clear(); // normals from the triangles
    let job = BakeJob {
        order: 8,
        samples: 65536,
        sampling: Sampling::Hammersley,
        shadowed: true,
        seed: 1,
        sun: None,
        bounces: 0,
        meshes,
    };
    // The ground's 36 vertices x 65536 rays at order 8 take seconds: cancelled once the full pass
    // has begun, its chunk is never finished, since the workers stop at their next vertex.
    let b = Baker::start(job.clone(), 2);
    let mut rough = 0;
    while rough < 2 {
        rough += b
            .poll()
            .iter()
            .filter(|c| c.pass == BakePass::Rough)
            .count();
        std::thread::yield_now();
    }
    std::thread::sleep(std::time::Duration::from_millis(50));
    b.cancel();
    let rest = b.finish();
    assert!(!rest.iter().any(|c| c.pass == BakePass::Full && c.mesh == 0));
    drop(Baker::start(job, 2)); // and dropping cancels and joins
    let empty = BakeJob {
        order: 4,
        samples: 16,
        sampling: Sampling::Jittered,
        shadowed: false,
        seed: 1,
        sun: None,
        bounces: 0,
        meshes: Vec::new(),
    };
    assert!(Baker::start(empty, 1).finish().is_empty());
}

#[test]
fn a_graded_sky_projects_exactly_and_lights_an_open_face_as_its_integral() {
    let pi = std::f64::consts::PI;
    // Uniform: only L₀₀ = √(4π) S/π, and an open upward face gets S.
    let uniform = sky(6, DVec3::Z, 0.7, 0.7, 0.7);
    assert!((uniform[0] - (4.0 * pi).sqrt() * 0.7 / pi).abs() < 1e-14);
    assert!(max_abs(uniform[1..].iter().copied()) < 1e-14);
    assert!((shade(&unshadowed(6, DVec3::Z), &uniform) - 0.7).abs() < 1e-13);
    // A gradient about a tilted up: against brute-force quadrature of the same radiance.
    let up = DVec3::new(0.3, -0.2, 0.9).normalize();
    let (z, h, g) = (1.5, 0.4, 0.1);
    let radiance = |d: DVec3| {
        let e = d.dot(up);
        (if e >= 0.0 { h + (z - h) * e } else { g }) / pi
    };
    let got = sky(6, up, z, h, g);
    for (i, c) in got.iter().enumerate() {
        let want = integrate(400, 800, |d| radiance(d) * eval(6, d)[i]);
        assert!((c - want).abs() < 2e-4, "coefficient {i}: {c} vs {want}");
    }
    // An open face looking up gets h + 2(z - h)/3 (the ground is behind it); at order 8 the band
    // limit leaves under 0.5%.
    let face = shade(&unshadowed(8, up), &sky(8, up, z, h, g));
    let exact = h + 2.0 * (z - h) / 3.0;
    assert!((face / exact - 1.0).abs() < 5e-3, "{face} vs {exact}");
}

#[test]
fn a_prepared_hemisphere_set_rotated_once_equals_the_basis_evaluated_per_ray() {
    // The roof of the brute-force test over a tilted point: the per-ray sum of the basis at each
    // unblocked world direction against `shadowed` (the set in the frame of +z, one rotation).
    let roof = square_roof();
    let bvh = crate::raycast::Bvh::build(&roof).expect("finite");
    let order = 6;
    let set = samples(Sampling::Hammersley, 1024, 9);
    for normal in random_dirs(12, 4).into_iter().chain([DVec3::Z, -DVec3::Z]) {
        let p = DVec3::new(0.2, -0.3, 0.0);
        let got = shadowed(order, p, normal, &bvh, &set, 1e-4);
        let f = super::transfer::frame_matrix(normal);
        assert!((f.determinant() - 1.0).abs() < 1e-12, "not a rotation");
        let mut want = vec![0.0; order * order];
        for s in &set {
            let d = f * super::transfer::cosine_direction((DVec3::X, DVec3::Y, DVec3::Z), s.uv);
            let ray = crate::raycast::Ray::new((p + normal * 1e-4).as_vec3(), d.as_vec3());
            if !bvh.any_hit(&ray, 0.0, f32::INFINITY) {
                want.iter_mut()
                    .zip(eval(order, d))
                    .for_each(|(w, y)| *w += y);
            }
        }
        want.iter_mut()
            .for_each(|w| *w *= std::f64::consts::PI / set.len() as f64);
        let err = max_abs(got.iter().zip(&want).map(|(a, b)| a - b));
        assert!(err < 1e-9, "normal {normal}: {err:e}");
    }
}
