//! A CPU ray caster: a binned-SAH bounding-volume hierarchy over triangles, with exact, watertight
//! closest-hit and any-hit queries. It is the ground truth for shadow-map accuracy (per-pixel
//! visibility by shadow rays) and for spherical-harmonic transfer, so correctness comes first; it is
//! also fast (one core: millions of rays per second on a quarter-million triangles).
//!
//! # Use
//!
//! ```
//! use specus::raycast::{Bvh, Ray, Vec3};
//!
//! let tris = [[Vec3::ZERO, Vec3::X, Vec3::Y]];
//! let bvh = Bvh::build(&tris).expect("finite vertices");
//! let ray = Ray::new(Vec3::new(0.25, 0.25, 1.0), Vec3::NEG_Z);
//! let hit = bvh.closest_hit(&ray, 0.0, f32::INFINITY).expect("hits");
//! assert_eq!((hit.t, hit.triangle, hit.u, hit.v), (1.0, 0, 0.25, 0.25));
//! assert!(!bvh.any_hit(&ray, 0.0, 0.5)); // the hit lies beyond t_max
//! ```
//!
//! # Guarantees
//!
//! - **Watertight.** Triangles are tested with the algorithm of Woop, Benthin and Wald, "Watertight
//!   Ray/Triangle Intersection" (JCGT 2013): the ray is made the +z axis by a permutation and a
//!   shear; each vertex is transformed once and the three 2D edge functions are evaluated from the
//!   transformed vertices, so two triangles sharing an edge evaluate it to exactly opposite values
//!   (or the same, with inconsistent winding). A point on the edge (an edge function exactly 0) is
//!   inside both; when an edge function is exactly 0 in `f32`, all three are recomputed in `f64`,
//!   where the products of `f32` values are exact and the sign of the difference is right. A ray
//!   through a shared edge or vertex of a closed mesh therefore always hits one of its triangles.
//! - **Conservative boxes.** The slab test (Williams et al.: near/far plane chosen by the sign of the
//!   direction, precomputed inverse direction, `±inf` for zero components) enlarges the exit
//!   distance by `1 + 2γ₃` (Ize, "Robust BVH Ray Traversal", JCGT 2013), and every node box is grown
//!   outwards by one ulp plus `2^-20` of the scene's extent, so a ray that the triangle test accepts
//!   is never culled by the rounding of a box test. A component of the direction that is `±0` gives
//!   `0 · ∞ = NaN` when the origin lies on a slab plane; NaN is ignored by the min/max reduction, which
//!   is exactly the closed-box answer (the ray lies in the plane, the slab does not restrict it).
//! - **No false hits from degenerate input.** Degenerate triangles (zero area: repeated vertices or
//!   collinear ones, detected as an exactly zero `f64` cross product) are accepted by the build and
//!   left out of the tree, so they are never hit. A ray lying in the plane of a triangle sees it
//!   edge-on (determinant exactly 0 whenever the geometry is exactly representable) and misses. No
//!   query ever returns a NaN or infinite distance.
//! - **Typed errors.** Non-finite vertices are rejected with the triangle's index
//!   ([`RaycastError::NonFiniteVertex`]); [`Bvh::from_indexed`] names the position of an out-of-range
//!   index. Nothing panics on input.
//!
//! # Conventions
//!
//! - A ray is `origin + t · dir`; `dir` need not be normalised and `t` is in units of `|dir|`. A ray
//!   whose origin or direction is not finite, or whose direction is zero, hits nothing.
//! - Queries accept hits with `t_min <= t <= t_max` (closed interval); NaN bounds hit nothing.
//! - Barycentrics: the hit point is `(1 - u - v) · v0 + u · v1 + v · v2` of the input triangle.
//! - Both faces are hit (no back-face culling). Among hits at the same distance (a shared edge),
//!   `closest_hit` returns one of them, deterministically.
//! - Coordinates up to about `1e18` in magnitude; beyond, products of coordinates overflow `f32` and
//!   such triangles are missed rather than hit wrongly.
//!
//! # Layout and speed
//!
//! - `bvh`: the build, one thread, O(n log n). Binary binned-SAH splits (16 bins along the widest
//!   axis of the centroid bounds, 8 below 64 triangles; the cost counts packets of four triangles)
//!   gathered four at a time into a four-wide tree: 128-byte nodes holding their four children's
//!   boxes as structure of arrays, so one node is one SIMD box test. Leaves hold at most [`MAX_LEAF`]
//!   triangles, copied in leaf order into a packet of four (structure of arrays) for one SIMD
//!   triangle test. The depth is bounded (object-median splits below a depth limit) so traversal
//!   uses a fixed stack of [`STACK_SIZE`] entries. (A first version used the classic binary tree of
//!   32-byte nodes: a shadow ray of the benchmark visited 28 nodes there, and visits 13 here.)
//! - `traverse`: the queries: closest hit nearest child first, any hit with early exit, and
//!   [`Bvh::any_hit_batch`], which traces [`BATCH_LANES`] rays in turn to overlap their memory
//!   latency, and [`Bvh::any_hit_packets`], which traces [`PACKET_RAYS`] coherent rays as one
//!   packet (each node fetched once for all of them; SH transfer uses it for a point's hemisphere),
//!   first testing each packet against the two leaves that last blocked a ray (a shadow cache:
//!   neighbouring shadow rays are mostly blocked by the same triangles; on the benchmark's pixel
//!   shadow rays, 89 % of them blocked, it took the packets from 5.1 to 12.2 M rays/s per core).
//! - `triangle`: the rays (precomputed permutation, shear and inverse direction), the watertight test
//!   for one triangle ([`intersect_triangle`], also the brute-force reference) and for a packet.
//!
//! Measured by `ultraport bench raycast` (see `src/bench/raycast.rs`).

mod bvh;
mod sort_network;
mod traverse;
mod triangle;

#[cfg(test)]
mod tests;

pub use bvh::{Bvh, MAX_LEAF, STACK_SIZE, is_degenerate};
pub use glam::Vec3;
pub use traverse::{BATCH_LANES, PACKET_RAYS};
pub use triangle::{Ray, intersect_triangle};

/// A ray-triangle intersection.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Hit {
    /// Distance along the ray, in units of the ray direction's length.
    pub t: f32,
    /// Index of the triangle in the input of [`Bvh::build`] (or the triangle number, index position
    /// / 3, for [`Bvh::from_indexed`]).
    pub triangle: usize,
    /// Barycentric weight of the second vertex.
    pub u: f32,
    /// Barycentric weight of the third vertex.
    pub v: f32,
}

/// Why a BVH could not be built.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RaycastError {
    /// A vertex coordinate is NaN or infinite.
    #[error("triangle {triangle} has a non-finite vertex")]
    NonFiniteVertex { triangle: usize },
    /// An index of [`Bvh::from_indexed`] is not below the number of positions.
    #[error("index {index} at position {position} is out of range ({vertex_count} positions)")]
    IndexOutOfRange {
        position: usize,
        index: u32,
        vertex_count: usize,
    },
    /// The index count of [`Bvh::from_indexed`] is not a multiple of 3.
    #[error("{len} indices do not make whole triangles (not a multiple of 3)")]
    IndexCountNotMultipleOf3 { len: usize },
    /// More triangles than 32-bit triangle ids can name.
    #[error("{count} triangles are more than a BVH can hold ({max})")]
    TooManyTriangles { count: usize, max: usize },
}
