//! Subdivision of a lighter's large triangles (seed H9), so that per-vertex transfer has vertices
//! where shadows fall.
//!
//! Per-vertex transfer interpolates between a triangle's corners: a street plane of two triangles
//! has four transfer vectors, and the shadow of a house standing on it cannot land there at all.
//! The seed met this in UltraPort and left it. A lighter with a maximum edge length
//! (`LighterDesc::max_edge`) has every triangle of its subtree split until no edge is longer, in
//! the lighter's frame, and that refined mesh is both baked and drawn.
//!
//! **Why subdivision, and why by edge length.** Per-texel transfer needs a unique, non-overlapping
//! texture parameterisation of every lit surface (a lightmap atlas) that tabulae and imported
//! models do not have, and `order²` (or `3 · order²`) floats per texel. Subdivision needs nothing
//! but the mesh, keeps the renderer's per-vertex path (a buffer indexed by vertex, the dot product
//! in the vertex shader) and is exact for geometry: the refined triangles lie in the original
//! ones. Refining where the transfer varies (at today's shadow edges) would fit one sun: the point of
//! SH lighting is that the sun moves without a re-bake (H3), and a shadow edge can then fall
//! anywhere, so the density is uniform: set by length alone, the same for any light, and known
//! before baking (the cost of a lighter is its vertex count).
//!
//! **How.** Longest-edge bisection (Rivara, "Algorithms for refining triangular grids suitable for
//! adaptive and multigrid techniques", 1984): a triangle with an edge longer than the limit is
//! bisected at the midpoint of its longest edge, and its halves in turn, until no edge is longer.
//! An edge is therefore split exactly when it is longer than the limit, always at its midpoint,
//! whichever triangle splits it and in whatever order: the two triangles sharing it agree without
//! any propagation, and the result has no T-junction, also across seams of duplicated vertices
//! (the decision depends on the end positions alone; ties between equal edges are broken by
//! them too). Angles stay bounded (at least half the smallest original angle), and a triangle
//! already small enough is left as it is. Vertex attributes (normals, renormalised; texture
//! coordinates; colours) are interpolated at midpoints, one new vertex per split pair of vertex
//! indices. The triangle count is bounded by a budget: past it, [`SubdivideError::OverBudget`].

use std::collections::HashMap;

use ermes::PrimitivesDesc;
use glam::{DMat3, DVec3};

/// Why a mesh was not subdivided.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SubdivideError {
    /// Edges of `max_edge` would take more than `budget` triangles.
    #[error("edges of at most {max_edge} m take more than {budget} triangles")]
    OverBudget { max_edge: f64, budget: usize },
    /// An index does not name a vertex (the scene graph refuses such primitives).
    #[error("index {index} at position {position} is out of range ({vertex_count} vertices)")]
    IndexOutOfRange {
        position: usize,
        index: u32,
        vertex_count: usize,
    },
}

/// A vertex position as a key: its bits.
type PositionKey = [u32; 3];

/// The mesh being refined.
struct Refining {
    out: PrimitivesDesc,
    /// Each vertex in the lighter's frame (edge lengths are measured there).
    framed: Vec<DVec3>,
    linear: DMat3,
    /// The vertex made at the midpoint of each split pair of vertex indices (smaller first).
    mids: HashMap<(u32, u32), u32>,
}

impl Refining {
    fn position_key(&self, v: u32) -> PositionKey {
        self.out
            .positions
            .get(v as usize)
            .map_or([0; 3], |p| p.map(f32::to_bits))
    }

    fn edge_key(&self, a: u32, b: u32) -> (PositionKey, PositionKey) {
        let (ka, kb) = (self.position_key(a), self.position_key(b));
        if ka <= kb { (ka, kb) } else { (kb, ka) }
    }

    fn length2(&self, a: u32, b: u32) -> f64 {
        match (self.framed.get(a as usize), self.framed.get(b as usize)) {
            (Some(p), Some(q)) => p.distance_squared(*q),
            _ => 0.0,
        }
    }

    /// The edge `k` (from corner `k` to `k + 1`) of `t` that is longest, and its squared length;
    /// ties go to the edge whose end positions compare smallest, so that every triangle sharing
    /// the edge, on either side of a seam, decides alike.
    fn longest(&self, t: [u32; 3]) -> (usize, f64) {
        let edge = |k: usize| (t[k], t[(k + 1) % 3]);
        let mut best = (0, self.length2(t[0], t[1]));
        for k in 1..3 {
            let (a, b) = edge(k);
            let l = self.length2(a, b);
            let tie = || {
                let (c, d) = edge(best.0);
                l == best.1 && self.edge_key(a, b) < self.edge_key(c, d)
            };
            if l > best.1 || tie() {
                best = (k, l);
            }
        }
        best
    }

    /// The vertex at the midpoint of `a` and `b`, made once per pair.
    fn midpoint(&mut self, a: u32, b: u32) -> u32 {
        let pair = (a.min(b), a.max(b));
        if let Some(&m) = self.mids.get(&pair) {
            return m;
        }
        let (i, j) = (pair.0 as usize, pair.1 as usize);
        let o = &mut self.out;
        let m = o.positions.len() as u32;
        let mid3 = |x: [f32; 3], y: [f32; 3]| std::array::from_fn(|k| 0.5 * (x[k] + y[k]));
        let p = mid3(o.positions[i], o.positions[j]);
        o.positions.push(p);
        self.framed
            .push(self.linear * DVec3::from(p.map(f64::from)));
        if !o.normals.is_empty() {
            let n = mid3(o.normals[i], o.normals[j]);
            let len = n.iter().map(|c| c * c).sum::<f32>().sqrt();
            o.normals.push(if len > 0.0 {
                n.map(|c| c / len)
            } else {
                o.normals[i]
            });
        }
        if !o.uvs.is_empty() {
            let (x, y) = (o.uvs[i], o.uvs[j]);
            o.uvs.push([0.5 * (x[0] + y[0]), 0.5 * (x[1] + y[1])]);
        }
        if !o.uvs1.is_empty() {
            let (x, y) = (o.uvs1[i], o.uvs1[j]);
            o.uvs1.push([0.5 * (x[0] + y[0]), 0.5 * (x[1] + y[1])]);
        }
        if !o.colors.is_empty() {
            let (x, y) = (o.colors[i], o.colors[j]);
            o.colors.push(std::array::from_fn(|k| 0.5 * (x[k] + y[k])));
        }
        self.mids.insert(pair, m);
        m
    }
}

/// `p` with its triangles split until no edge is longer than `max_edge` once mapped by `linear`
/// (the mesh's frame to the lighter's, without translation), in at most `budget` triangles (see
/// the module doc). A `max_edge` that is not above zero leaves the mesh as it is.
pub fn subdivide(
    p: &PrimitivesDesc,
    linear: DMat3,
    max_edge: f64,
    budget: usize,
) -> Result<PrimitivesDesc, SubdivideError> {
    let n = p.positions.len();
    if let Some((position, &index)) = p
        .indices
        .iter()
        .enumerate()
        .find(|&(_, &i)| i as usize >= n)
    {
        return Err(SubdivideError::IndexOutOfRange {
            position,
            index,
            vertex_count: n,
        });
    }
    let mut out = PrimitivesDesc {
        topology: p.topology,
        positions: p.positions.clone(),
        normals: if p.normals.len() == n {
            p.normals.clone()
        } else {
            Vec::new()
        },
        uvs: if p.uvs.len() == n {
            p.uvs.clone()
        } else {
            Vec::new()
        },
        uvs1: if p.uvs1.len() == n {
            p.uvs1.clone()
        } else {
            Vec::new()
        },
        colors: if p.colors.len() == n {
            p.colors.clone()
        } else {
            Vec::new()
        },
        indices: Vec::new(),
        // New vertices have no tangent of the model's: MikkTSpace's are generated for them all.
        tangents: Vec::new(),
    };
    if max_edge.is_nan() || max_edge <= 0.0 || max_edge.is_infinite() {
        out.indices = p.indices.clone();
        return Ok(out);
    }
    let framed = p
        .positions
        .iter()
        .map(|q| linear * DVec3::from(q.map(f64::from)))
        .collect();
    out.positions.reserve(p.indices.len());
    let mut m = Refining {
        out,
        framed,
        linear,
        mids: HashMap::new(),
    };
    let max2 = max_edge * max_edge;
    let over = || SubdivideError::OverBudget { max_edge, budget };
    let mut stack: Vec<[u32; 3]> = p
        .indices
        .chunks_exact(3)
        .rev()
        .map(|t| [t[0], t[1], t[2]])
        .collect();
    let mut done: Vec<[u32; 3]> = Vec::with_capacity(stack.len());
    while let Some(t) = stack.pop() {
        let (k, len2) = m.longest(t);
        if len2 > max2 {
            let (a, b, c) = (t[k], t[(k + 1) % 3], t[(k + 2) % 3]);
            let mid = m.midpoint(a, b);
            stack.push([mid, b, c]);
            stack.push([a, mid, c]);
            if done.len() + stack.len() > budget {
                return Err(over());
            }
        } else {
            done.push(t);
        }
    }
    if done.len() > budget {
        return Err(over());
    }
    let mut out = m.out;
    out.indices = done.into_iter().flatten().collect();
    Ok(out)
}

#[cfg(test)]
#[path = "subdivide_tests.rs"]
mod tests;
