//! Tests of the ray caster, against a brute-force loop over all triangles as the reference.

use std::collections::HashMap;

use super::bvh::{LEAF, Node};
use super::*;

/// xorshift64*, seeded.
struct Rng(u64);

impl Rng {
    fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1)
    }
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }
    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
    fn vec(&mut self, lo: f32, hi: f32) -> Vec3 {
        Vec3::new(self.range(lo, hi), self.range(lo, hi), self.range(lo, hi))
    }
    /// A direction, sometimes with exactly zero components.
    fn dir(&mut self) -> Vec3 {
        loop {
            let mut d = self.vec(-1.0, 1.0);
            match self.next() % 8 {
                0 => d.x = 0.0,
                1 => {
                    d.y = 0.0;
                    d.z = -0.0;
                }
                _ => {}
            }
            if d != Vec3::ZERO {
                return d;
            }
        }
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// The brute-force closest hit: `(t, triangle, u, v)`, skipping degenerate triangles as the BVH does;
/// the lowest index among equal distances.
fn brute_closest(tris: &[[Vec3; 3]], ray: &Ray, t_min: f32, t_max: f32) -> Option<Hit> {
    let mut best: Option<Hit> = None;
    for (i, t) in tris.iter().enumerate() {
        if is_degenerate(t) {
            continue;
        }
        if let Some((t, u, v)) = intersect_triangle(t, ray, t_min, t_max)
            && best.is_none_or(|b| t < b.t)
        {
            best = Some(Hit {
                t,
                triangle: i,
                u,
                v,
            });
        }
    }
    best
}

fn brute_any(tris: &[[Vec3; 3]], ray: &Ray, t_min: f32, t_max: f32) -> bool {
    tris.iter()
        .any(|t| !is_degenerate(t) && intersect_triangle(t, ray, t_min, t_max).is_some())
}

/// Checks one query against brute force; returns a description of a mismatch.
fn check(tris: &[[Vec3; 3]], bvh: &Bvh, ray: &Ray, t_min: f32, t_max: f32) -> Result<(), String> {
    let got = bvh.closest_hit(ray, t_min, t_max);
    let want = brute_closest(tris, ray, t_min, t_max);
    match (got, want) {
        (None, None) => {}
        (Some(g), Some(w)) => {
            if g.t.to_bits() != w.t.to_bits() {
                return Err(format!("{ray:?}: bvh {g:?}, brute force {w:?}"));
            }
            // A tie (shared edge) may pick another triangle at the same distance.
            let own = intersect_triangle(&tris[g.triangle], ray, t_min, t_max);
            if own != Some((g.t, g.u, g.v)) {
                return Err(format!("{ray:?}: bvh {g:?} but its triangle gives {own:?}"));
            }
        }
        (g, w) => return Err(format!("{ray:?}: bvh {g:?}, brute force {w:?}")),
    }
    let any = bvh.any_hit(ray, t_min, t_max);
    if any != want.is_some() || any != brute_any(tris, ray, t_min, t_max) {
        return Err(format!("{ray:?}: any_hit {any}, brute force {want:?}"));
    }
    Ok(())
}

fn check_all(tris: &[[Vec3; 3]], bvh: &Bvh, rays: &[(Ray, f32, f32)]) {
    let failures: Vec<String> = rays
        .iter()
        .filter_map(|(r, a, b)| check(tris, bvh, r, *a, *b).err())
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} rays disagree, e.g. {:?}",
        failures.len(),
        rays.len(),
        &failures[..failures.len().min(3)]
    );
}

/// Random triangles: a mixture of small and large ones, in clusters.
fn random_scene(rng: &mut Rng, n: usize, scale: f32) -> Vec<[Vec3; 3]> {
    let centres: Vec<Vec3> = (0..8).map(|_| rng.vec(-scale, scale)).collect();
    (0..n)
        .map(|_| {
            let c = centres[rng.below(centres.len())] + rng.vec(-0.3 * scale, 0.3 * scale);
            let size = scale * if rng.below(10) == 0 { 0.5 } else { 0.03 };
            [
                c + rng.vec(-size, size),
                c + rng.vec(-size, size),
                c + rng.vec(-size, size),
            ]
        })
        .collect()
}

fn random_rays(rng: &mut Rng, n: usize, scale: f32, tris: &[[Vec3; 3]]) -> Vec<(Ray, f32, f32)> {
    (0..n)
        .map(|i| {
            let o = rng.vec(-1.5 * scale, 1.5 * scale);
            let d = if i % 2 == 0 && !tris.is_empty() {
                // Aimed at a point of a triangle (often a vertex or edge).
                let t = tris[rng.below(tris.len())];
                let p = match rng.below(3) {
                    0 => t[rng.below(3)],
                    1 => (t[0] + t[1]) * 0.5,
                    _ => (t[0] + t[1] + t[2]) / 3.0,
                };
                p - o
            } else {
                rng.dir()
            };
            let (t_min, t_max) = match rng.below(4) {
                0 => (0.0, f32::INFINITY),
                1 => (rng.range(0.0, 0.5), rng.range(0.5, 2.0)),
                2 => (f32::NEG_INFINITY, f32::INFINITY),
                _ => (1e-4, rng.range(0.0, 3.0)),
            };
            (Ray::new(o, d), t_min, t_max)
        })
        .collect()
}

#[test]
fn random_scenes_match_brute_force() {
    for (seed, n) in [(1, 1), (2, 7), (3, 100), (4, 1000), (5, 3000)] {
        let mut rng = Rng::new(seed);
        let tris = random_scene(&mut rng, n, 10.0);
        let bvh = Bvh::build(&tris).expect("finite");
        let rays = random_rays(&mut rng, 2000, 10.0, &tris);
        check_all(&tris, &bvh, &rays);
    }
}

#[test]
fn structure_is_consistent() {
    let mut rng = Rng::new(11);
    let tris = random_scene(&mut rng, 5000, 3.0);
    let bvh = Bvh::build(&tris).expect("finite");
    let mut seen = vec![0u32; tris.len()];
    let lane_box = |n: &Node, l: usize| -> [[f32; 3]; 2] {
        [
            [n.r[0][l], n.r[1][l], n.r[2][l]],
            [n.r[3][l], n.r[4][l], n.r[5][l]],
        ]
    };
    let contains =
        |b: &[[f32; 3]; 2], p: [f32; 3]| (0..3).all(|k| b[0][k] <= p[k] && p[k] <= b[1][k]);
    // Walk the tree: every triangle once, in a leaf whose box (and every ancestor's) contains it.
    let mut todo = vec![(0usize, 0usize, None::<[[f32; 3]; 2]>)];
    let mut nodes = 0;
    while let Some((i, depth, parent)) = todo.pop() {
        nodes += 1;
        let n = &bvh.nodes[i];
        assert!(depth <= bvh.depth());
        let mut used = 0;
        for l in 0..4 {
            let b = lane_box(n, l);
            if b[0][0] > b[1][0] {
                let empty = [[f32::INFINITY; 3], [f32::NEG_INFINITY; 3]];
                assert_eq!(b, empty, "an unused lane");
                continue;
            }
            used += 1;
            if let Some(p) = parent {
                assert!(contains(&p, b[0]) && contains(&p, b[1]));
            }
            let child = n.child(l);
            if child & LEAF == 0 {
                assert_eq!(n.leaf_count(l), 0);
                assert!(child as usize > i, "children follow their parent");
                todo.push((child as usize, depth + 1, Some(b)));
                continue;
            }
            let p = (child & !LEAF) as usize;
            let count = n.leaf_count(l);
            assert!((1..=MAX_LEAF).contains(&count));
            for lane in 0..4 {
                let id = bvh.ids[p][lane];
                let stored = bvh.packets[p].get(lane);
                if lane >= count {
                    assert_eq!(id, u32::MAX);
                    assert!(stored.iter().flatten().all(|c| c.is_nan()));
                    continue;
                }
                seen[id as usize] += 1;
                assert_eq!(stored, tris[id as usize].map(|p| p.to_array()));
                assert!(stored.iter().all(|&v| contains(&b, v)));
            }
        }
        assert!(used >= 2, "a node has at least two children");
    }
    assert!(seen.iter().all(|&s| s == 1));
    assert_eq!(nodes, bvh.node_count());
    assert!(3 * (bvh.depth() + 1) < STACK_SIZE);
    assert_eq!(size_of::<Node>(), 128);
    assert!(bvh.leaf_count() >= tris.len() / 4);
}

#[test]
fn sah_cost_is_the_area_weighted_count_of_box_tests() {
    // Two clusters of four triangles in the plane z = 0: one in [0, 1]², one in [10, 11] x [0, 1].
    // The tree is a root node with two leaves; its cost is the root's test plus each leaf's,
    // weighted by area relative to the root's: (11 + 1 + 1) / 11.
    let quad = |x: f32| {
        let p = |u: f32, v: f32| Vec3::new(x + u, v, 0.0);
        [
            [p(0.0, 0.0), p(0.5, 0.0), p(0.5, 1.0)],
            [p(0.0, 0.0), p(0.5, 1.0), p(0.0, 1.0)],
            [p(0.5, 0.0), p(1.0, 0.0), p(1.0, 1.0)],
            [p(0.5, 0.0), p(1.0, 1.0), p(0.5, 1.0)],
        ]
    };
    let tris: Vec<_> = quad(0.0).into_iter().chain(quad(10.0)).collect();
    let bvh = Bvh::build(&tris).expect("finite");
    assert_eq!((bvh.node_count(), bvh.leaf_count()), (1, 2));
    let cost = bvh.sah_cost();
    assert!((cost - 13.0 / 11.0).abs() < 1e-4, "{cost}");
    assert_eq!(Bvh::default().sah_cost(), 0.0);
    let one = Bvh::build(&tris[..3]).expect("finite");
    assert_eq!(one.sah_cost(), 1.0, "a root leaf is one packet test");
}

/// A closed, tessellated box `[-1, 1]³` with `n` x `n` quads per face, as an indexed mesh (shared
/// vertices are one vertex), rotated and moved by `f`.
fn closed_box(n: usize, f: impl Fn(Vec3) -> Vec3) -> (Vec<[f32; 3]>, Vec<u32>) {
    let mut positions = Vec::new();
    let mut index = HashMap::new();
    let mut vertex = |g: [usize; 3]| -> u32 {
        *index.entry(g).or_insert_with(|| {
            let c = g.map(|i| -1.0 + 2.0 * i as f32 / n as f32);
            positions.push(f(Vec3::from_array(c)).to_array());
            (positions.len() - 1) as u32
        })
    };
    let mut indices = Vec::new();
    for axis in 0..3 {
        for side in [0, n] {
            for i in 0..n {
                for j in 0..n {
                    let g = |a: usize, b: usize| {
                        let mut g = [0; 3];
                        g[axis] = side;
                        g[(axis + 1) % 3] = a;
                        g[(axis + 2) % 3] = b;
                        g
                    };
                    let q = [g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)].map(&mut vertex);
                    indices.extend([q[0], q[1], q[2], q[0], q[2], q[3]]);
                }
            }
        }
    }
    (positions, indices)
}

/// A closed UV sphere of radius `r` around `c`, indexed (shared vertices are one vertex).
fn closed_sphere(rings: usize, segments: usize, c: Vec3, r: f32) -> (Vec<[f32; 3]>, Vec<u32>) {
    let mut positions = vec![(c + Vec3::new(0.0, r, 0.0)).to_array()];
    for i in 1..rings {
        let theta = std::f32::consts::PI * i as f32 / rings as f32;
        for j in 0..segments {
            let phi = std::f32::consts::TAU * j as f32 / segments as f32;
            let p = Vec3::new(
                theta.sin() * phi.cos(),
                theta.cos(),
                theta.sin() * phi.sin(),
            );
            positions.push((c + r * p).to_array());
        }
    }
    positions.push((c - Vec3::new(0.0, r, 0.0)).to_array());
    let south = (positions.len() - 1) as u32;
    let at = |i: usize, j: usize| (1 + (i - 1) * segments + j % segments) as u32;
    let mut indices = Vec::new();
    for j in 0..segments {
        indices.extend([0, at(1, j + 1), at(1, j)]);
        indices.extend([south, at(rings - 1, j), at(rings - 1, j + 1)]);
    }
    for i in 1..rings - 1 {
        for j in 0..segments {
            let q = [at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)];
            indices.extend([q[0], q[1], q[2], q[0], q[2], q[3]]);
        }
    }
    (positions, indices)
}

/// Rays from `origins` at every vertex, edge midpoint and a few points along every edge of the mesh,
/// and in random directions: every one must hit. Returns the number of rays.
fn assert_watertight(positions: &[[f32; 3]], indices: &[u32], origins: &[Vec3], rng: &mut Rng) {
    let bvh = Bvh::from_indexed(positions, indices).expect("valid mesh");
    assert_eq!(bvh.degenerate_count(), 0);
    let p = |i: u32| Vec3::from_array(positions[i as usize]);
    let mut targets: Vec<Vec3> = positions.iter().map(|&q| Vec3::from_array(q)).collect();
    for t in indices.chunks_exact(3) {
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            targets.push((p(a) + p(b)) * 0.5);
            targets.push(p(a).lerp(p(b), rng.unit()));
        }
    }
    let mut misses = Vec::new();
    let mut count = 0;
    for &o in origins {
        let dirs = targets
            .iter()
            .map(|&q| q - o)
            .chain((0..500).map(|_| rng.dir()));
        for d in dirs {
            let ray = Ray::new(o, d);
            count += 1;
            let hit = bvh.closest_hit(&ray, 0.0, f32::INFINITY);
            if hit.is_none_or(|h| !(h.t > 0.0 && h.t.is_finite())) || !bvh.any_hit(&ray, 0.0, 1e30)
            {
                misses.push((o, d, hit));
            }
        }
    }
    assert!(
        misses.is_empty(),
        "{} of {count} rays slipped through, e.g. {:?}",
        misses.len(),
        &misses[..misses.len().min(3)]
    );
}

#[test]
fn closed_box_is_watertight_from_inside() {
    let mut rng = Rng::new(21);
    let origins = [
        Vec3::ZERO,
        Vec3::new(0.3, -0.2, 0.7),
        Vec3::new(-0.9, 0.9, -0.9),
        Vec3::new(0.25, 0.5, 0.0),
    ];
    // Axis-aligned (edges on node planes, rays with zero components) and rotated, odd tessellation.
    let (p, i) = closed_box(8, |v| v);
    assert_watertight(&p, &i, &origins, &mut rng);
    let rot = glam::Quat::from_euler(glam::EulerRot::XYZ, 0.3, 0.7, -1.1);
    let (p, i) = closed_box(7, |v| rot * v * 3.0 + Vec3::new(5.0, -2.0, 1.0));
    let origins = origins.map(|o| rot * o * 3.0 + Vec3::new(5.0, -2.0, 1.0));
    assert_watertight(&p, &i, &origins, &mut rng);
}

#[test]
fn closed_sphere_is_watertight_from_inside() {
    let mut rng = Rng::new(22);
    let c = Vec3::new(1.0, 2.0, -3.0);
    let (p, i) = closed_sphere(24, 37, c, 2.5);
    let origins = [
        c,
        c + Vec3::new(0.5, -1.0, 0.3),
        c + Vec3::new(0.0, 2.0, 0.0),
    ];
    assert_watertight(&p, &i, &origins, &mut rng);
}

#[test]
fn huge_coordinates_are_exact_and_watertight() {
    let offset = Vec3::new(1e7, -1e7, 1e7);
    let mut rng = Rng::new(31);
    let tris: Vec<[Vec3; 3]> = random_scene(&mut rng, 800, 500.0)
        .into_iter()
        .map(|t| t.map(|p| p + offset))
        .collect();
    let bvh = Bvh::build(&tris).expect("finite");
    let rays: Vec<(Ray, f32, f32)> = random_rays(&mut rng, 1500, 500.0, &[])
        .into_iter()
        .map(|(r, a, b)| (Ray::new(r.origin() + offset, r.dir()), a, b))
        .collect();
    check_all(&tris, &bvh, &rays);
    // A box of side 2000 at the offset, seen from inside.
    let (p, i) = closed_box(6, |v| v * 1000.0 + offset);
    let origins = [offset, offset + Vec3::new(300.0, -200.0, 100.0)];
    assert_watertight(&p, &i, &origins, &mut rng);
}

#[test]
fn tiny_triangles_are_exact_and_watertight() {
    let mut rng = Rng::new(32);
    let tris = random_scene(&mut rng, 800, 1e-6);
    let bvh = Bvh::build(&tris).expect("finite");
    assert_eq!(bvh.degenerate_count(), 0);
    let rays = random_rays(&mut rng, 1500, 1e-6, &tris);
    check_all(&tris, &bvh, &rays);
    let hits = rays
        .iter()
        .filter(|(r, a, b)| bvh.any_hit(r, *a, *b))
        .count();
    assert!(hits > 100, "only {hits} hits");
    let (p, i) = closed_box(5, |v| v * 1e-6 + Vec3::splat(0.25));
    let origins = [
        Vec3::splat(0.25),
        Vec3::splat(0.25) + Vec3::new(3e-7, 1e-7, -5e-7),
    ];
    assert_watertight(&p, &i, &origins, &mut rng);
}

#[test]
fn axis_aligned_rays_on_node_planes() {
    // A grid of unit quads at z = 0; rays parallel to axes or planes through exact vertex and edge
    // coordinates (origins on box planes, zero direction components).
    let n = 16;
    let mut tris = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let p = |a: usize, b: usize| Vec3::new(a as f32, b as f32, 0.0);
            tris.push([p(i, j), p(i + 1, j), p(i + 1, j + 1)]);
            tris.push([p(i, j), p(i + 1, j + 1), p(i, j + 1)]);
        }
    }
    let bvh = Bvh::build(&tris).expect("finite");
    let mut rays = Vec::new();
    for i in 0..=2 * n {
        for j in 0..=2 * n {
            let (x, y) = (i as f32 * 0.5, j as f32 * 0.5);
            for d in [
                Vec3::NEG_Z,
                Vec3::new(1.0, 0.0, -1.0),
                Vec3::new(0.0, -0.5, -1.0),
                Vec3::new(-0.0, 0.0, -3.0),
            ] {
                rays.push((Ray::new(Vec3::new(x, y, 2.0), d), 0.0, f32::INFINITY));
            }
        }
    }
    check_all(&tris, &bvh, &rays);
    for (r, _, _) in &rays {
        let inside = |p: Vec3| (0.0..=n as f32).contains(&p.x) && (0.0..=n as f32).contains(&p.y);
        let expected = inside(r.at(2.0 / -r.dir().z));
        assert_eq!(bvh.any_hit(r, 0.0, f32::INFINITY), expected, "{r:?}");
    }
}

#[test]
fn rays_in_the_plane_of_a_triangle_miss() {
    let tris = [
        [Vec3::ZERO, Vec3::X, Vec3::Y],
        // In the plane x + y + z = 0, exactly representable.
        [
            Vec3::new(2.0, -1.0, -1.0),
            Vec3::new(-1.0, 2.0, -1.0),
            Vec3::new(-1.0, -1.0, 2.0),
        ],
    ];
    let bvh = Bvh::build(&tris[..1]).expect("finite");
    for (o, d) in [
        (Vec3::new(-1.0, 0.25, 0.0), Vec3::X),
        (Vec3::new(0.25, 0.25, 0.0), Vec3::new(1.0, -3.0, 0.0)),
        (Vec3::new(0.1, 0.2, 0.0), Vec3::new(-0.0, 1.0, 0.0)),
    ] {
        let r = Ray::new(o, d);
        assert_eq!(bvh.closest_hit(&r, f32::NEG_INFINITY, f32::INFINITY), None);
        assert!(!bvh.any_hit(&r, f32::NEG_INFINITY, f32::INFINITY));
    }
    let bvh = Bvh::build(&tris[1..]).expect("finite");
    for (o, d) in [
        (Vec3::new(1.0, -1.0, 0.0), Vec3::new(1.0, 0.0, -1.0)),
        (Vec3::new(0.0, 0.0, 0.0), Vec3::new(1.0, -2.0, 1.0)),
        (Vec3::new(-3.0, 1.0, 2.0), Vec3::new(1.0, 1.0, -2.0)),
    ] {
        let r = Ray::new(o, d);
        assert_eq!(bvh.closest_hit(&r, f32::NEG_INFINITY, f32::INFINITY), None);
        assert!(!bvh.any_hit(&r, f32::NEG_INFINITY, f32::INFINITY));
    }
    // Arbitrary planes: grazing rays may hit within rounding, but never give NaN.
    let mut rng = Rng::new(41);
    for _ in 0..2000 {
        let t = [rng.vec(-1.0, 1.0), rng.vec(-1.0, 1.0), rng.vec(-1.0, 1.0)];
        let bvh = Bvh::build(&[t]).expect("finite");
        let o = t[0].lerp(t[1], rng.range(-1.0, 2.0));
        let r = Ray::new(o, t[2] - o);
        if let Some(h) = bvh.closest_hit(&r, f32::NEG_INFINITY, f32::INFINITY) {
            assert!(
                h.t.is_finite() && h.u.is_finite() && h.v.is_finite(),
                "{h:?}"
            );
        }
    }
}

#[test]
fn rays_along_an_edge() {
    // Two triangles folded along the x axis (a ridge) and a flat pair.
    let tris = [
        [
            Vec3::ZERO,
            Vec3::new(4.0, 0.0, 0.0),
            Vec3::new(0.0, 1.0, 1.0),
        ],
        [
            Vec3::ZERO,
            Vec3::new(4.0, 0.0, 0.0),
            Vec3::new(0.0, -1.0, 1.0),
        ],
        [
            Vec3::new(0.0, 5.0, 0.0),
            Vec3::new(1.0, 6.0, 0.0),
            Vec3::new(0.0, 7.0, 0.0),
        ],
    ];
    let bvh = Bvh::build(&tris).expect("finite");
    for (o, d) in [
        (Vec3::new(-1.0, 0.0, 0.0), Vec3::X),
        (Vec3::new(1.0, 0.0, 0.0), Vec3::NEG_X),
        (Vec3::new(-1.0, 4.0, 0.0), Vec3::new(1.0, 1.0, 0.0)),
        (Vec3::new(-1.0, 5.0, 0.0), Vec3::new(0.0, 1.0, 0.0)),
    ] {
        let r = Ray::new(o, d);
        assert_eq!(
            bvh.closest_hit(&r, f32::NEG_INFINITY, f32::INFINITY),
            None,
            "{r:?}"
        );
        assert!(!bvh.any_hit(&r, f32::NEG_INFINITY, f32::INFINITY));
    }
    // Across the ridge edge: exactly on the shared edge, hits one of the two.
    let r = Ray::new(Vec3::new(2.0, 0.0, 3.0), Vec3::NEG_Z);
    let h = bvh
        .closest_hit(&r, 0.0, f32::INFINITY)
        .expect("hits the edge");
    assert!(h.triangle < 2 && h.t == 3.0, "{h:?}");
    // Edges of random triangles, from random points along the edge line.
    let mut rng = Rng::new(42);
    for _ in 0..2000 {
        let t = [rng.vec(-1.0, 1.0), rng.vec(-1.0, 1.0), rng.vec(-1.0, 1.0)];
        let o = t[0].lerp(t[1], rng.range(-1.0, 2.0));
        let r = Ray::new(o, t[1] - t[0]);
        if let Some((t, u, v)) = intersect_triangle(&t, &r, f32::NEG_INFINITY, f32::INFINITY) {
            assert!(t.is_finite() && u.is_finite() && v.is_finite());
        }
    }
}

#[test]
fn degenerate_triangles_are_accepted_and_never_hit() {
    let p = Vec3::new(0.3, 0.1, 0.7);
    let degenerate = [
        [Vec3::ZERO; 3],
        [p, p, p],
        [Vec3::ZERO, Vec3::X, Vec3::X],
        [Vec3::ZERO, Vec3::splat(1.0), Vec3::splat(2.0)],
        [
            Vec3::new(1.0, 2.0, 3.0),
            Vec3::new(2.0, 4.0, 5.0),
            Vec3::new(3.0, 6.0, 7.0),
        ],
        [p, p * 4.0, p * 2.0],
        [p * -0.5, p * 0.25, p * 8.0],
        [Vec3::X, Vec3::Y, Vec3::X],
    ];
    for t in &degenerate {
        assert!(is_degenerate(t), "{t:?}");
    }
    let good = [
        Vec3::new(5.0, 0.0, 0.0),
        Vec3::new(6.0, 0.0, 0.0),
        Vec3::new(5.0, 1.0, 0.0),
    ];
    let mut tris = degenerate.to_vec();
    tris.push(good);
    let bvh = Bvh::build(&tris).expect("degenerate triangles are accepted");
    assert_eq!(bvh.degenerate_count(), degenerate.len());
    assert_eq!(bvh.triangle_count(), tris.len());
    let only = Bvh::build(&degenerate).expect("accepted");
    let mut rng = Rng::new(51);
    for t in &degenerate {
        for _ in 0..300 {
            let o = rng.vec(-3.0, 3.0);
            let target = match rng.below(3) {
                0 => t[rng.below(3)],
                1 => (t[0] + t[1]) * 0.5,
                _ => t[0].lerp(t[2], rng.unit()),
            };
            let r = Ray::new(o, target - o);
            let h = bvh.closest_hit(&r, f32::NEG_INFINITY, f32::INFINITY);
            assert!(h.is_none_or(|h| h.triangle == degenerate.len()), "{h:?}");
            assert!(!only.any_hit(&r, f32::NEG_INFINITY, f32::INFINITY));
        }
    }
    let r = Ray::new(Vec3::new(5.25, 0.25, 1.0), Vec3::NEG_Z);
    let h = bvh
        .closest_hit(&r, 0.0, f32::INFINITY)
        .expect("the good one");
    assert_eq!(h.triangle, degenerate.len());
    // Only degenerate triangles: an empty tree.
    let bvh = Bvh::build(&degenerate).expect("accepted");
    assert_eq!(bvh.bounds(), None);
    assert!(!bvh.any_hit(&r, f32::NEG_INFINITY, f32::INFINITY));
}

#[test]
fn non_finite_vertices_are_rejected_with_their_index() {
    let mut tris = vec![[Vec3::ZERO, Vec3::X, Vec3::Y]; 10];
    tris[5][1].y = f32::NAN;
    assert_eq!(
        Bvh::build(&tris).map(|_| ()),
        Err(RaycastError::NonFiniteVertex { triangle: 5 })
    );
    tris[5][1].y = 0.0;
    tris[7][2].z = f32::NEG_INFINITY;
    assert_eq!(
        Bvh::build(&tris).map(|_| ()),
        Err(RaycastError::NonFiniteVertex { triangle: 7 })
    );
    let e = Bvh::build(&tris).err().map(|e| e.to_string());
    assert_eq!(e.as_deref(), Some("triangle 7 has a non-finite vertex"));

    let positions = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [f32::NAN, 0.0, 0.0],
    ];
    assert_eq!(
        Bvh::from_indexed(&positions, &[0, 1, 2, 2, 1, 3]).map(|_| ()),
        Err(RaycastError::NonFiniteVertex { triangle: 1 })
    );
    assert_eq!(
        Bvh::from_indexed(&positions, &[0, 1, 2, 0, 4, 1]).map(|_| ()),
        Err(RaycastError::IndexOutOfRange {
            position: 4,
            index: 4,
            vertex_count: 4
        })
    );
    assert_eq!(
        Bvh::from_indexed(&positions, &[0, 1, 2, 0]).map(|_| ()),
        Err(RaycastError::IndexCountNotMultipleOf3 { len: 4 })
    );
    // An unused non-finite position is no error.
    let bvh = Bvh::from_indexed(&positions, &[0, 1, 2]).expect("unused NaN");
    assert_eq!(bvh.triangle_count(), 1);
}

#[test]
fn from_indexed_matches_build() {
    let (p, i) = closed_sphere(8, 12, Vec3::ZERO, 1.0);
    let tris: Vec<[Vec3; 3]> = i
        .chunks_exact(3)
        .map(|t| std::array::from_fn(|j| Vec3::from_array(p[t[j] as usize])))
        .collect();
    let a = Bvh::from_indexed(&p, &i).expect("valid");
    let b = Bvh::build(&tris).expect("valid");
    let mut rng = Rng::new(61);
    for (r, t_min, t_max) in random_rays(&mut rng, 500, 1.0, &tris) {
        assert_eq!(
            a.closest_hit(&r, t_min, t_max),
            b.closest_hit(&r, t_min, t_max)
        );
    }
}

#[test]
fn empty_scene_hits_nothing() {
    let bvh = Bvh::build(&[]).expect("empty");
    assert_eq!(bvh.bounds(), None);
    assert_eq!(
        (bvh.triangle_count(), bvh.node_count(), bvh.leaf_count()),
        (0, 0, 0)
    );
    let r = Ray::new(Vec3::ZERO, Vec3::X);
    assert_eq!(bvh.closest_hit(&r, f32::NEG_INFINITY, f32::INFINITY), None);
    assert!(!bvh.any_hit(&r, 0.0, f32::INFINITY));
    let mut out = [true; 2];
    bvh.any_hit_batch(&[r, r], &[1.0, 2.0], &mut out);
    assert_eq!(out, [false; 2]);
    let bvh = Bvh::from_indexed(&[], &[]).expect("empty");
    assert!(!bvh.any_hit(&r, 0.0, f32::INFINITY));
}

#[test]
fn t_range_is_respected() {
    // The triangle is at t = 1 (and at t = -1 behind the reversed ray).
    let bvh = Bvh::build(&[[Vec3::ZERO, Vec3::X, Vec3::Y]]).expect("finite");
    let r = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::NEG_Z);
    let hit = |a: f32, b: f32| bvh.closest_hit(&r, a, b).map(|h| h.t);
    assert_eq!(hit(0.0, f32::INFINITY), Some(1.0));
    assert_eq!(hit(0.0, 1.0), Some(1.0), "closed at t_max");
    assert_eq!(hit(1.0, 2.0), Some(1.0), "closed at t_min");
    assert_eq!(hit(0.0, 0.999), None);
    assert_eq!(hit(1.001, f32::INFINITY), None);
    assert_eq!(hit(2.0, 0.0), None, "empty interval");
    assert_eq!(hit(f32::NAN, 2.0), None);
    assert_eq!(hit(0.0, f32::NAN), None);
    assert_eq!(hit(f32::INFINITY, f32::INFINITY), None);
    for (a, b, want) in [(0.0, 1.0, true), (0.0, 0.5, false), (1.5, 9.0, false)] {
        assert_eq!(bvh.any_hit(&r, a, b), want, "[{a}, {b}]");
    }
    let back = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::Z);
    assert_eq!(bvh.closest_hit(&back, 0.0, f32::INFINITY), None);
    let h = bvh.closest_hit(&back, f32::NEG_INFINITY, 0.0);
    assert_eq!(h.map(|h| h.t), Some(-1.0));
    // Of two triangles, the nearer inside the range.
    let tris = [
        [Vec3::ZERO, Vec3::X, Vec3::Y],
        [
            Vec3::new(0.0, 0.0, -2.0),
            Vec3::new(1.0, 0.0, -2.0),
            Vec3::new(0.0, 1.0, -2.0),
        ],
    ];
    let bvh = Bvh::build(&tris).expect("finite");
    let h = |a: f32, b: f32| bvh.closest_hit(&r, a, b).map(|h| (h.t, h.triangle));
    assert_eq!(h(0.0, 10.0), Some((1.0, 0)));
    assert_eq!(h(1.5, 10.0), Some((3.0, 1)));
    assert_eq!(h(1.5, 2.5), None);
    assert!(bvh.visible(Vec3::new(0.25, 0.25, 1.0), Vec3::new(0.25, 0.25, 0.5), 1e-4));
    assert!(!bvh.visible(
        Vec3::new(0.25, 0.25, 1.0),
        Vec3::new(0.25, 0.25, -1.0),
        1e-4
    ));
}

#[test]
fn barycentrics_give_the_hit_point() {
    let mut rng = Rng::new(71);
    let tris = random_scene(&mut rng, 500, 2.0);
    let bvh = Bvh::build(&tris).expect("finite");
    let mut hits = 0;
    for (r, _, _) in random_rays(&mut rng, 2000, 2.0, &tris) {
        if let Some(h) = bvh.closest_hit(&r, 0.0, f32::INFINITY) {
            hits += 1;
            let t = tris[h.triangle];
            assert!(h.u >= 0.0 && h.v >= 0.0 && h.u + h.v <= 1.0 + 1e-6, "{h:?}");
            let p = (1.0 - h.u - h.v) * t[0] + h.u * t[1] + h.v * t[2];
            let scale = 1.0 + r.dir().length() * h.t + r.origin().length();
            assert!((p - r.at(h.t)).length() < 1e-5 * scale, "{h:?}");
        }
    }
    assert!(hits > 500);
    let bvh = Bvh::build(&[[Vec3::ZERO, Vec3::X, Vec3::Y]]).expect("finite");
    let h = bvh.closest_hit(&Ray::new(Vec3::new(0.25, 0.5, -2.0), Vec3::Z), 0.0, 9.0);
    assert_eq!(h.map(|h| (h.t, h.u, h.v)), Some((2.0, 0.25, 0.5)));
}

#[test]
fn invalid_rays_hit_nothing() {
    let bvh = Bvh::build(&[[Vec3::ZERO, Vec3::X, Vec3::Y]]).expect("finite");
    for r in [
        Ray::new(Vec3::new(0.2, 0.2, 1.0), Vec3::ZERO),
        Ray::new(Vec3::new(f32::NAN, 0.2, 1.0), Vec3::NEG_Z),
        Ray::new(
            Vec3::new(0.2, 0.2, 1.0),
            Vec3::new(0.0, f32::INFINITY, -1.0),
        ),
    ] {
        assert!(!r.is_valid());
        assert_eq!(bvh.closest_hit(&r, f32::NEG_INFINITY, f32::INFINITY), None);
        assert!(!bvh.any_hit(&r, f32::NEG_INFINITY, f32::INFINITY));
    }
}

#[test]
fn pathological_inputs_keep_the_depth_bounded() {
    // Exponentially spaced triangles (a very unbalanced SAH tree), and many identical ones.
    let mut tris: Vec<[Vec3; 3]> = (0..3000)
        .map(|i| {
            let x = 1.01f32.powi(i) - 1.0;
            [
                Vec3::new(x, 0.0, 0.0),
                Vec3::new(x, 1.0, 0.0),
                Vec3::new(x, 0.0, 1.0),
            ]
        })
        .collect();
    tris.extend(std::iter::repeat_n([Vec3::ZERO, Vec3::X, Vec3::Z], 1000));
    let bvh = Bvh::build(&tris).expect("finite");
    assert!(3 * (bvh.depth() + 1) < STACK_SIZE, "depth {}", bvh.depth());
    let mut rng = Rng::new(81);
    let rays = random_rays(&mut rng, 500, 30.0, &tris);
    check_all(&tris, &bvh, &rays);
    let r = Ray::new(Vec3::new(0.2, 1.0, 0.2), Vec3::NEG_Y);
    assert_eq!(bvh.closest_hit(&r, 0.0, 9.0).map(|h| h.t), Some(1.0));
}

#[test]
fn any_hit_batch_matches_any_hit() {
    let mut rng = Rng::new(91);
    let tris = random_scene(&mut rng, 2000, 5.0);
    let bvh = Bvh::build(&tris).expect("finite");
    let rays: Vec<Ray> = random_rays(&mut rng, 1000, 5.0, &tris)
        .into_iter()
        .map(|r| r.0)
        .collect();
    let t_max: Vec<f32> = (0..rays.len()).map(|_| rng.range(0.0, 2.0)).collect();
    let mut out = vec![false; rays.len()];
    bvh.any_hit_batch(&rays, &t_max, &mut out);
    for ((r, &t), &o) in rays.iter().zip(&t_max).zip(&out) {
        assert_eq!(o, bvh.any_hit(r, 0.0, t));
    }
    assert!(out.iter().any(|&o| o) && out.iter().any(|&o| !o));
}

#[test]
fn any_hit_packets_match_any_hit() {
    let mut rng = Rng::new(92);
    let tris = random_scene(&mut rng, 2000, 5.0);
    let bvh = Bvh::build(&tris).expect("finite");
    // Incoherent rays, 1001 of them (the last packet partial), with invalid rays and empty ranges
    // among them.
    let mut rays: Vec<Ray> = random_rays(&mut rng, 1001, 5.0, &tris)
        .into_iter()
        .map(|r| r.0)
        .collect();
    rays[3] = Ray::new(Vec3::new(f32::NAN, 0.0, 0.0), Vec3::X);
    rays[17] = Ray::new(Vec3::ZERO, Vec3::ZERO);
    let mut t_max: Vec<f32> = (0..rays.len()).map(|_| rng.range(0.0, 2.0)).collect();
    t_max[40] = f32::NAN;
    t_max[41] = -1.0;
    // Coherent packets: one direction from a grid of origins, and one origin in a fan of nearby
    // directions (a shadow ray per pixel, the hemisphere rays of one point).
    let d = Vec3::new(0.3, -1.0, 0.2);
    for i in 0..256 {
        let o = Vec3::new(
            (i % 16) as f32 * 0.3 - 2.4,
            6.0,
            (i / 16) as f32 * 0.3 - 2.4,
        );
        rays.push(Ray::new(o, d));
        t_max.push(f32::INFINITY);
    }
    // The same grid again with ranges too short to reach what blocked it: the leaves that the
    // packets before remember (their shadow cache) must not answer for these.
    for i in 0..256 {
        let o = rays[1001 + i].origin();
        rays.push(Ray::new(o, d));
        t_max.push(if i % 2 == 0 { 0.05 } else { 1.0 });
    }
    for i in 0..256 {
        let a = i as f32 * 0.01;
        rays.push(Ray::new(
            Vec3::new(0.1, 0.2, 0.3),
            Vec3::new(a.cos(), a.sin() - 0.5, 0.4),
        ));
        t_max.push(if i % 3 == 0 { 1.5 } else { f32::INFINITY });
    }
    let mut out = vec![true; rays.len()];
    bvh.any_hit_packets(&rays, &t_max, &mut out);
    for (i, ((r, &t), &o)) in rays.iter().zip(&t_max).zip(&out).enumerate() {
        assert_eq!(o, bvh.any_hit(r, 0.0, t), "ray {i}");
    }
    assert!(!out[3] && !out[17] && !out[40] && !out[41]);
    let coherent = &out[1001..];
    assert!(coherent.iter().any(|&o| o) && coherent.iter().any(|&o| !o));
    // A deep tree, and the empty scene.
    let deep: Vec<[Vec3; 3]> = (0..3000)
        .map(|i| {
            let x = 1.01f32.powi(i) - 1.0;
            [
                Vec3::new(x, 0.0, 0.0),
                Vec3::new(x, 1.0, 0.0),
                Vec3::new(x, 0.0, 1.0),
            ]
        })
        .collect();
    let bvh = Bvh::build(&deep).expect("finite");
    let rays: Vec<Ray> = (0..64)
        .map(|i| {
            Ray::new(
                Vec3::new(25.0 - i as f32 * 0.7, 0.3, 0.3),
                Vec3::new(-1.0, 0.01, 0.01),
            )
        })
        .collect();
    let t_max = vec![0.5; rays.len()];
    let mut out = vec![false; rays.len()];
    bvh.any_hit_packets(&rays, &t_max, &mut out);
    for (r, &o) in rays.iter().zip(&out) {
        assert_eq!(o, bvh.any_hit(r, 0.0, 0.5));
    }
    assert!(out.iter().any(|&o| o) && out.iter().any(|&o| !o));
    let mut out = [true; 3];
    Bvh::default().any_hit_packets(&rays[..3], &t_max[..3], &mut out);
    assert_eq!(out, [false; 3]);
}
