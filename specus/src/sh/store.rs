//! The SH store: finished transfer vectors kept on disk between runs (seed H8's "the precompute
//! is the problem"), so that a second run of the same world starts refined.
//!
//! A job's result is one file, `sh-<digest>.bin`, in a folder the caller chooses (the command line
//! uses `$XDG_CACHE_HOME/ultraport/sh`). The digest ([`job_digest`]) covers everything the result
//! depends on — the bake's revision, order, sample count and placement, transfer, bounces, seed, and every mesh's
//! positions, normals, indices and albedo, by bit pattern — and nothing it does not (the sun of
//! the rough pass), so a changed world never reads a stale result. The file:
//!
//! ```text
//! b"USH1" | version u32 | digest 2 x u64 | order u32 | vertices u64 | coefficients f32 x (channels x order² x vertices) | checksum u64
//! ```
//!
//! all little-endian, the checksum FNV-1a 64 of everything before it. A file that is short, of
//! another version or digest, or fails its checksum is an error naming the file, and the caller
//! computes again (and overwrites it). Files are written to a temporary name and renamed, so a
//! crash leaves the old file or none.

use std::path::{Path, PathBuf};

use super::BakeJob;
use crate::scene::Fnv1a;

const MAGIC: [u8; 4] = *b"USH1";
const VERSION: u32 = 1;
const HEADER: usize = 4 + 4 + 16 + 4 + 8;
/// The revision of the bake's algorithm, in the digest: bumped whenever the same job would give
/// other coefficients (where rays start, how bounces are estimated), so that files written by an
/// older build are not read as this one's.
const BAKE_REVISION: u64 = 3;

/// Why a stored result could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum ShStoreError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: not an SH store file (bad magic)")]
    BadMagic { path: PathBuf },
    #[error("{path}: SH store version {found} (this build reads {VERSION})")]
    Version { path: PathBuf, found: u32 },
    #[error("{path}: holds {found} bytes, expected {expected} for its job")]
    Size {
        path: PathBuf,
        expected: usize,
        found: usize,
    },
    #[error("{path}: holds another job's result (digest or order differs)")]
    OtherJob { path: PathBuf },
    #[error("{path}: checksum mismatch (the file is damaged)")]
    Checksum { path: PathBuf },
}

/// The digest of what a job's result depends on (see the module doc): two FNV-1a 64 passes with
/// different offset bases.
pub fn job_digest(job: &BakeJob) -> [u64; 2] {
    let mut out = [0; 2];
    for (o, basis) in out
        .iter_mut()
        .zip([0xcbf2_9ce4_8422_2325, 0x6c62_272e_07bb_0142])
    {
        let mut h = Fnv1a::with_basis(basis);
        h.u64s(&[
            BAKE_REVISION,
            job.order as u64,
            job.samples as u64,
            job.sampling as u64,
            u64::from(job.shadowed),
            job.seed,
            job.bounces as u64,
            job.meshes.len() as u64,
        ]);
        for m in &job.meshes {
            h.u64s(&[
                m.positions.len() as u64,
                m.normals.len() as u64,
                m.indices.len() as u64,
            ]);
            for p in m.positions.iter().chain(&m.normals) {
                h.f64s(&p.to_array());
            }
            m.indices.iter().for_each(|&i| h.u32(i));
            h.f64s(&m.albedo);
        }
        *o = h.finish();
    }
    out
}

/// The file of a digest in `dir`.
pub fn store_path(dir: &Path, digest: [u64; 2]) -> PathBuf {
    dir.join(format!("sh-{:016x}{:016x}.bin", digest[0], digest[1]))
}

fn checksum(bytes: &[u8]) -> u64 {
    let mut h = Fnv1a::default();
    h.bytes(bytes);
    h.finish()
}

/// The stored result of a job with `digest`, `order`, `channels` transfer vectors per vertex
/// ([`super::BakeJob::channels`]) and `vertices`, if `dir` has one (`Ok(None)`: no file).
pub fn load(
    dir: &Path,
    digest: [u64; 2],
    order: usize,
    channels: usize,
    vertices: usize,
) -> Result<Option<Vec<f32>>, ShStoreError> {
    let path = store_path(dir, digest);
    let bytes = match std::fs::read(&path) {
        Ok(b) => b,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(source) => return Err(ShStoreError::Io { path, source }),
    };
    let floats = order * order * channels * vertices;
    let expected = HEADER + floats * 4 + 8;
    if bytes.len() < 8 || bytes[..4] != MAGIC {
        return Err(ShStoreError::BadMagic { path });
    }
    let found = u32::from_le_bytes([bytes[4], bytes[5], bytes[6], bytes[7]]);
    if found != VERSION {
        return Err(ShStoreError::Version { path, found });
    }
    if bytes.len() != expected {
        return Err(ShStoreError::Size {
            path,
            expected,
            found: bytes.len(),
        });
    }
    let (body, sum) = bytes.split_at(expected - 8);
    let sum = u64::from_le_bytes(sum.try_into().unwrap_or_default());
    if checksum(body) != sum {
        return Err(ShStoreError::Checksum { path });
    }
    let u64_at = |at: usize| u64::from_le_bytes(body[at..at + 8].try_into().unwrap_or_default());
    let order_at = u32::from_le_bytes(body[24..28].try_into().unwrap_or_default());
    if [u64_at(8), u64_at(16)] != digest
        || order_at as usize != order
        || u64_at(28) != vertices as u64
    {
        return Err(ShStoreError::OtherJob { path });
    }
    Ok(Some(
        body[HEADER..]
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect(),
    ))
}

/// Stores a job's result (`channels · order²` coefficients per vertex) in `dir`, creating it if
/// needed.
pub fn save(
    dir: &Path,
    digest: [u64; 2],
    order: usize,
    channels: usize,
    coefficients: &[f32],
) -> Result<PathBuf, ShStoreError> {
    let path = store_path(dir, digest);
    let io = |source| ShStoreError::Io {
        path: path.clone(),
        source,
    };
    std::fs::create_dir_all(dir).map_err(io)?;
    let vertices = coefficients.len() / (order * order * channels).max(1);
    let mut bytes = Vec::with_capacity(HEADER + coefficients.len() * 4 + 8);
    bytes.extend(MAGIC);
    bytes.extend(VERSION.to_le_bytes());
    bytes.extend(digest[0].to_le_bytes());
    bytes.extend(digest[1].to_le_bytes());
    bytes.extend((order as u32).to_le_bytes());
    bytes.extend((vertices as u64).to_le_bytes());
    coefficients
        .iter()
        .for_each(|c| bytes.extend(c.to_le_bytes()));
    bytes.extend(checksum(&bytes).to_le_bytes());
    let tmp = path.with_extension(format!("tmp-{}", std::process::id()));
    std::fs::write(&tmp, &bytes).map_err(io)?;
    std::fs::rename(&tmp, &path).map_err(io)?;
    Ok(path)
}
