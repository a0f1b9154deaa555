//! Interreflected transfer against its analytic limit (a closed box, the furnace test), and its
//! invariants: a black surface reflects nothing, bounces only add light, and the result is the
//! same for any number of threads.

use glam::DVec3;

use super::tests::roofed_ground;
use super::*;

/// The inside of a closed cube of side 2 centred on the origin: six faces of `k x k` vertices,
/// normals pointing in, albedo `rho` (linear rgb).
fn closed_box(k: usize, rho: [f64; 3]) -> Vec<BakeMesh> {
    let mut out = Vec::new();
    for axis in 0..3 {
        for sign in [-1.0, 1.0] {
            let mut m = BakeMesh {
                albedo: rho,
                ..BakeMesh::default()
            };
            let (a, b) = ((axis + 1) % 3, (axis + 2) % 3);
            for j in 0..k {
                for i in 0..k {
                    let s = |t: usize| -1.0 + 2.0 * t as f64 / (k - 1) as f64;
                    let mut p = [0.0; 3];
                    p[axis] = sign;
                    p[a] = s(i);
                    p[b] = s(j);
                    m.positions.push(DVec3::from(p));
                    let mut n = [0.0; 3];
                    n[axis] = -sign;
                    m.normals.push(DVec3::from(n));
                }
            }
            for j in 0..k - 1 {
                for i in 0..k - 1 {
                    let v = (j * k + i) as u32;
                    let k = k as u32;
                    m.indices.extend([v, v + 1, v + k + 1, v, v + k + 1, v + k]);
                }
            }
            out.push(m);
        }
    }
    out
}

fn job(meshes: Vec<BakeMesh>, shadowed: bool, bounces: usize) -> BakeJob {
    BakeJob {
        order: 4,
        samples: 256,
        sampling: Sampling::Jittered,
        shadowed,
        seed: 3,
        sun: None,
        bounces,
        meshes,
    }
}

/// The chunks of `pass`, vertex after vertex per mesh.
fn coefficients(chunks: &[BakeChunk], pass: BakePass, meshes: usize) -> Vec<Vec<f32>> {
    let mut out = vec![Vec::new(); meshes];
    let mut sorted: Vec<_> = chunks.iter().filter(|c| c.pass == pass).collect();
    sorted.sort_by_key(|c| (c.mesh, c.first));
    for c in sorted {
        out[c.mesh].extend(&c.coefficients);
    }
    out
}

#[test]
fn a_closed_box_reaches_the_geometric_series_of_its_albedo_in_each_colour() {
    // Furnace test: every wall lets in the outside's uniform light (the unshadowed direct
    // transfer) and every ray from inside lands on a wall, so with albedo ρ each bounce adds ρ
    // times the last: after b bounces the DC coefficient is c₀₀ (1 + ρ + … + ρᵇ), whose limit
    // is c₀₀ / (1 - ρ), in each colour channel with its own ρ. Exact whatever the samples, since
    // the DC is the same at every vertex.
    let rho = [0.6, 0.3, 0.1];
    let bounces = 4;
    let meshes = closed_box(5, rho);
    let chunks = Baker::start(job(meshes, false, bounces), 2).finish();
    let c00 = std::f64::consts::PI.sqrt() / 2.0;
    for b in 0..=bounces {
        let pass = if b == 0 {
            BakePass::Full
        } else {
            BakePass::Bounce(b as u32)
        };
        let all = coefficients(&chunks, pass, 6);
        let mut worst: f64 = 0.0;
        for mesh in &all {
            assert_eq!(mesh.len(), 25 * 3 * 16);
            for v in mesh.chunks_exact(3 * 16) {
                for (channel, &r) in rho.iter().enumerate() {
                    let want = c00 * (1.0 - r.powi(b as i32 + 1)) / (1.0 - r);
                    let got = f64::from(v[channel * 16]);
                    worst = worst.max((got / want - 1.0).abs());
                }
            }
        }
        assert!(
            worst < 1e-5,
            "bounce {b}: worst relative DC error {worst:e}"
        );
    }
    // Four bounces of ρ = 0.6 hold 1 - ρ⁵ = 92% of the limit.
    let last = coefficients(&chunks, BakePass::Bounce(4), 6);
    let limit = c00 / (1.0 - rho[0]);
    assert!((f64::from(last[0][0]) / limit - (1.0 - rho[0].powi(5))).abs() < 1e-5);
}

#[test]
fn black_surfaces_reflect_nothing_and_bounces_only_add_light() {
    let mut black = roofed_ground();
    black.iter_mut().for_each(|m| m.albedo = [0.0; 3]);
    let chunks = Baker::start(job(black, true, 1), 1).finish();
    let direct = coefficients(&chunks, BakePass::Full, 2);
    assert_eq!(direct, coefficients(&chunks, BakePass::Bounce(1), 2));

    let mut white = roofed_ground();
    white.iter_mut().for_each(|m| m.albedo = [0.9; 3]);
    let run = |threads| Baker::start(job(white.clone(), true, 2), threads).finish();
    let chunks = run(1);
    let mut again = run(3);
    let key = |c: &BakeChunk| (c.pass, c.mesh, c.first);
    let mut sorted = chunks.clone();
    sorted.sort_by_key(key);
    again.sort_by_key(key);
    assert_eq!(sorted, again, "bounces differ between 1 and 3 threads");
    // Under the roof (ground vertex 14) the ground's light comes back down off the roof's
    // underside... which sees only the dark ground under it and the open sky's ground-lit side:
    // each bounce adds, never removes, light from a uniform sky.
    let sky = super::sky(4, DVec3::Z, 1.0, 1.0, 1.0);
    let lit = |c: &[f32]| shade(&c.iter().map(|&x| f64::from(x)).collect::<Vec<_>>(), &sky);
    let passes = [BakePass::Full, BakePass::Bounce(1), BakePass::Bounce(2)];
    let ground: Vec<Vec<f32>> = passes
        .iter()
        .map(|&p| coefficients(&chunks, p, 2)[0].clone())
        .collect();
    for v in [0, 14, 21] {
        // Three channels of one grey albedo: three equal vectors.
        let at = v * 48;
        for g in &ground {
            assert!(g[at..at + 16] == g[at + 16..at + 32] && g[at..at + 16] == g[at + 32..at + 48]);
        }
        let e: Vec<f64> = ground.iter().map(|g| lit(&g[at..at + 16])).collect();
        assert!(e[1] >= e[0] && e[2] >= e[1] - 1e-6, "vertex {v}: {e:?}");
        // Under the roof, the first bounce brings light down off the roof's underside.
        assert!(v != 14 || e[1] > e[0] * 1.01, "vertex {v}: {e:?}");
    }
}
