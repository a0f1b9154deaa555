//! Real spherical harmonics (seed ch. 5, spec H1–H4): the basis of any order, Monte Carlo
//! projection with jittered or low-discrepancy samples, the clamped cosine's analytic zonal
//! coefficients, and rotation matrices for the coefficients of each band. Everything here is `f64`
//! (the precompute's precision); the GPU takes `f32` coefficients.
//!
//! # Conventions
//!
//! - An *order* `n` holds bands `l = 0..n`, `n²` coefficients; coefficient `i = l(l+1) + m` for
//!   `-l <= m <= l` ([`index`]). The default order is 4 (16 coefficients).
//! - Directions are unit vectors `(x, y, z)` with `z = cos θ` and `φ = atan2(y, x)`.
//! - Real harmonics without the Condon–Shortley phase: `Y_l^0 = K_l^0 P_l^0(z)`,
//!   `Y_l^m = √2 K_l^m P_l^m(z) cos(mφ)` and `Y_l^-m = √2 K_l^m P_l^m(z) sin(mφ)` for `m > 0`, so
//!   band 1 is `√(3/4π) (y, z, x)`. They are orthonormal over the sphere.
//! - `K_l^m P_l^m` is computed directly by the normalised recurrences (below), never from
//!   factorials, so the basis is finite and accurate to high order (tested to `l = 40`).
//!
//! # Modules
//!
//! - `basis`: evaluation ([`eval`], [`eval_into`]).
//! - `sampling`: sample directions ([`Sampling`]: jittered strata as in the seed, or a Hammersley set
//!   with a random (Cranley–Patterson) shift).
//! - `project`: projection of a function ([`project`]) and the clamped cosine's zonal
//!   coefficients ([`clamped_cosine_zonal`]).
//! - `transfer`: diffuse transfer vectors, [`unshadowed`] (exact, by the addition theorem) and
//!   [`shadowed`] (visibility traced with [`crate::raycast`]).
//! - `bake`: [`Baker`], the progressive precompute of a lighter's per-vertex transfer on worker
//!   threads (a rough pass towards the sun, then the full integral).
//! - `interreflect`: one bounce of interreflected transfer ([`bounced`]), the seed's H5.
//! - `environment`: an equirectangular radiance map projected to SH ([`project_equirect`], exact
//!   solid angles per texel; not yet reachable from a lighter).
//! - `light`: a directional light's coefficients ([`directional`]) and relighting ([`shade`]).
//! - `subdivide`: [`subdivide`], the conforming refinement of a lighter's large triangles (H9), so
//!   that per-vertex transfer has vertices where shadows fall.
//! - `store`: finished results on disk between runs ([`save`], [`load`], keyed by [`job_digest`]).
//! - `rotation`: [`Rotation`], the block-diagonal matrix that rotates coefficients, band by band, by
//!   the recurrence of Ivanic and Ruedenberg (J. Phys. Chem. 1996, with the 1998 errata).

mod bake;
mod basis;
mod environment;
mod interreflect;
mod light;
mod project;
mod rotation;
mod sampling;
mod store;
mod subdivide;
mod transfer;

#[cfg(test)]
mod interreflect_tests;
#[cfg(test)]
mod tests;

pub use bake::{BakeChunk, BakeJob, BakeMesh, BakePass, Baker, CHUNK, bounce_samples};
pub use basis::{eval, eval_into};
pub use environment::{EnvironmentError, project_equirect, project_equirect_channels};
pub use interreflect::{BounceSurfaces, bounced};
pub use light::{directional, shade, sky};
pub(crate) use project::gauss_legendre;
pub use project::{clamped_cosine_zonal, project};
pub use rotation::Rotation;
pub use sampling::{Sample, Sampling, samples};
pub use store::{ShStoreError, job_digest, load, save, store_path};
pub use subdivide::{SubdivideError, subdivide};
pub use transfer::{HemisphereSet, shadowed, shadowed_in, unshadowed};

/// The default order: four bands, 16 coefficients (the seed's).
pub const DEFAULT_ORDER: usize = 4;

/// The coefficient of band `l`, index `m` (`-l <= m <= l`).
pub const fn index(l: usize, m: isize) -> usize {
    ((l * (l + 1)) as isize + m) as usize
}

/// The number of coefficients of an order (`order` bands).
pub const fn coefficient_count(order: usize) -> usize {
    order * order
}
