//! Tests of [`subdivide`]: edge lengths, area and winding kept, conformity (no T-junction, across
//! seams too), attributes, the frame's scale, the budget and degenerate input.

use std::collections::HashMap;

use ermes::PrimitivesDesc;
use glam::{DMat3, DVec3};

use super::{SubdivideError, subdivide};

/// A `w` x `h` rectangle at `origin` in the z = 0 plane, two triangles, uv = position / 10.
fn rect(origin: [f32; 2], w: f32, h: f32) -> PrimitivesDesc {
    let [x, y] = origin;
    let positions = vec![
        [x, y, 0.0],
        [x + w, y, 0.0],
        [x + w, y + h, 0.0],
        [x, y + h, 0.0],
    ];
    PrimitivesDesc {
        uvs: positions
            .iter()
            .map(|p| [p[0] / 10.0, p[1] / 10.0])
            .collect(),
        normals: vec![[0.0, 0.0, 1.0]; 4],
        colors: vec![[1.0, 0.5, 0.25, 1.0]; 4],
        positions,
        indices: vec![0, 1, 2, 0, 2, 3],
        topology: ermes::Topology::Triangles,
        tangents: Vec::new(),
        uvs1: Vec::new(),
    }
}

/// Two meshes' triangles appended into one (indices offset: a seam of duplicated vertices).
fn join(a: &PrimitivesDesc, b: &PrimitivesDesc) -> PrimitivesDesc {
    let mut p = a.clone();
    let base = a.positions.len() as u32;
    p.positions.extend(&b.positions);
    p.normals.extend(&b.normals);
    p.uvs.extend(&b.uvs);
    p.colors.extend(&b.colors);
    p.indices.extend(b.indices.iter().map(|i| i + base));
    p
}

fn tri(p: &PrimitivesDesc, t: &[u32]) -> [DVec3; 3] {
    std::array::from_fn(|k| DVec3::from(p.positions[t[k] as usize].map(f64::from)))
}

fn area_and_normal(p: &PrimitivesDesc) -> (f64, Vec<DVec3>) {
    let mut area = 0.0;
    let mut normals = Vec::new();
    for t in p.indices.chunks_exact(3) {
        let [a, b, c] = tri(p, t);
        let n = (b - a).cross(c - a);
        area += 0.5 * n.length();
        normals.push(n);
    }
    (area, normals)
}

/// Per edge (by end positions), how many triangles have it.
fn edge_uses(p: &PrimitivesDesc) -> HashMap<([u32; 3], [u32; 3]), usize> {
    let mut uses = HashMap::new();
    for t in p.indices.chunks_exact(3) {
        for k in 0..3 {
            let a = p.positions[t[k] as usize].map(f32::to_bits);
            let b = p.positions[t[(k + 1) % 3] as usize].map(f32::to_bits);
            *uses.entry(if a < b { (a, b) } else { (b, a) }).or_insert(0) += 1;
        }
    }
    uses
}

fn longest_edge(p: &PrimitivesDesc, linear: DMat3) -> f64 {
    p.indices
        .chunks_exact(3)
        .flat_map(|t| {
            let v = tri(p, t).map(|q| linear * q);
            [
                (v[0] - v[1]).length(),
                (v[1] - v[2]).length(),
                (v[2] - v[0]).length(),
            ]
        })
        .fold(0.0, f64::max)
}

/// Every edge used once lies on the boundary of `[x0, x1] x [y0, y1]`, every other twice.
fn assert_conforming(p: &PrimitivesDesc, [x0, y0, x1, y1]: [f32; 4]) {
    for ((a, b), n) in edge_uses(p) {
        let (a, b) = (a.map(f32::from_bits), b.map(f32::from_bits));
        let on = |k: usize, v: f32| a[k] == v && b[k] == v;
        let boundary = on(0, x0) || on(0, x1) || on(1, y0) || on(1, y1);
        assert_eq!(
            n,
            if boundary { 1 } else { 2 },
            "edge {a:?}-{b:?} is used {n} times (a T-junction or a hole)"
        );
    }
}

#[test]
fn a_large_rectangle_is_split_until_every_edge_is_short_keeping_its_area_and_winding() {
    let p = rect([-5.0, -3.0], 10.0, 6.0);
    let out = subdivide(&p, DMat3::IDENTITY, 1.0, 100_000).expect("within budget");
    let triangles = out.indices.len() / 3;
    assert!(longest_edge(&out, DMat3::IDENTITY) <= 1.0);
    // At least area / (largest triangle with unit edges: sqrt(3)/4).
    assert!(
        triangles as f64 >= 60.0 / (3f64.sqrt() / 4.0),
        "{triangles}"
    );
    let (area, normals) = area_and_normal(&out);
    assert!((area - 60.0).abs() < 1e-9, "{area}");
    assert!(normals.iter().all(|n| n.z > 0.0), "a triangle turned over");
    assert_conforming(&out, [-5.0, -3.0, 5.0, 3.0]);
}

#[test]
fn the_edge_is_measured_in_the_lighters_frame() {
    // A 0.7 m square: its diagonal (0.99 m) fits; ten times larger, it does not.
    let p = rect([0.0, 0.0], 0.7, 0.7);
    let scale = DMat3::from_diagonal(DVec3::new(10.0, 10.0, 10.0));
    let unscaled = subdivide(&p, DMat3::IDENTITY, 1.0, 100_000).expect("within budget");
    assert_eq!(unscaled.indices, p.indices, "a unit square already fits");
    let scaled = subdivide(&p, scale, 1.0, 100_000).expect("within budget");
    assert!(longest_edge(&scaled, scale) <= 1.0);
    assert!(
        scaled.indices.len() / 3 >= 98,
        "{}",
        scaled.indices.len() / 3
    );
}

#[test]
fn a_seam_of_duplicated_vertices_gets_no_t_junction() {
    // A large rectangle beside a small one, sharing the edge x = 10 by position only: the small
    // side needs no split of its own, so only propagation across the seam keeps them conforming.
    let big = rect([0.0, 0.0], 10.0, 8.0);
    let small = rect([10.0, 0.0], 0.5, 8.0);
    let out = subdivide(&join(&big, &small), DMat3::IDENTITY, 2.0, 100_000).expect("fits");
    assert!(longest_edge(&out, DMat3::IDENTITY) <= 2.0);
    assert_conforming(&out, [0.0, 0.0, 10.5, 8.0]);
}

#[test]
fn attributes_are_interpolated_at_the_midpoints() {
    let out = subdivide(&rect([0.0, 0.0], 7.0, 3.0), DMat3::IDENTITY, 0.5, 100_000).expect("fits");
    let n = out.positions.len();
    assert!(n > 100);
    assert_eq!(
        (out.normals.len(), out.uvs.len(), out.colors.len()),
        (n, n, n)
    );
    for i in 0..n {
        let p = out.positions[i];
        let uv = out.uvs[i];
        assert!((uv[0] - p[0] / 10.0).abs() < 1e-6 && (uv[1] - p[1] / 10.0).abs() < 1e-6);
        assert_eq!(out.normals[i], [0.0, 0.0, 1.0]);
        assert_eq!(out.colors[i], [1.0, 0.5, 0.25, 1.0]);
    }
    // Curved normals are renormalised.
    let mut bent = rect([0.0, 0.0], 4.0, 4.0);
    bent.normals = vec![
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.6, 0.0, 0.8],
    ];
    let out = subdivide(&bent, DMat3::IDENTITY, 1.0, 100_000).expect("fits");
    for n in &out.normals {
        let len = n.iter().map(|c| c * c).sum::<f32>().sqrt();
        assert!((len - 1.0).abs() < 1e-6, "{n:?}");
    }
}

#[test]
fn triangles_small_enough_and_a_limit_of_zero_or_nan_leave_the_mesh_alone() {
    let p = rect([0.0, 0.0], 1.0, 1.0);
    for max_edge in [2.0, 0.0, -1.0, f64::NAN, f64::INFINITY] {
        let out = subdivide(&p, DMat3::IDENTITY, max_edge, 10).expect("nothing to split");
        assert_eq!(out, p, "max_edge {max_edge}");
    }
}

#[test]
fn a_limit_that_would_take_too_many_triangles_is_refused() {
    let p = rect([0.0, 0.0], 1000.0, 1000.0);
    let e = subdivide(&p, DMat3::IDENTITY, 1e-3, 50_000).expect_err("over budget");
    assert_eq!(
        e,
        SubdivideError::OverBudget {
            max_edge: 1e-3,
            budget: 50_000
        }
    );
    let mut bad = p.clone();
    bad.indices[4] = 9;
    assert!(matches!(
        subdivide(&bad, DMat3::IDENTITY, 1.0, 50_000),
        Err(SubdivideError::IndexOutOfRange {
            position: 4,
            index: 9,
            vertex_count: 4
        })
    ));
}

#[test]
fn degenerate_triangles_end() {
    // Repeated vertices, collinear ones, and a triangle collapsed to a point.
    let p = PrimitivesDesc {
        positions: vec![
            [0.0; 3],
            [10.0, 0.0, 0.0],
            [20.0, 0.0, 0.0],
            [3.0, 3.0, 3.0],
        ],
        indices: vec![0, 0, 1, 0, 1, 2, 3, 3, 3],
        ..PrimitivesDesc::default()
    };
    let out = subdivide(&p, DMat3::IDENTITY, 1.0, 10_000).expect("within budget");
    assert!(longest_edge(&out, DMat3::IDENTITY) <= 1.0);
    let (area, _) = area_and_normal(&out);
    assert_eq!(area, 0.0);
}

#[test]
fn the_same_input_gives_the_same_mesh() {
    let p = join(&rect([0.0, 0.0], 9.0, 4.0), &rect([9.0, 0.0], 1.0, 4.0));
    let a = subdivide(&p, DMat3::IDENTITY, 0.7, 100_000).expect("fits");
    let b = subdivide(&p, DMat3::IDENTITY, 0.7, 100_000).expect("fits");
    assert_eq!(a, b);
}
