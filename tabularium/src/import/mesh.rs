//! The Tabularium mesh format: one drawable primitive (indexed triangles, line segments or points
//! with their vertex attributes) in a Data item of kind `mesh`, as the seed's LSG kept "only what
//! UltraPort uses" (seed ch. 7).
//!
//! # The format, version 1
//!
//! All numbers are little-endian; `f32` is IEEE 754 binary32. The item is exactly as long as its
//! header says, nothing follows the indices.
//!
//! ```text
//! offset size  field
//! 0      4     magic         "UMSH" (0x55 0x4d 0x53 0x48)
//! 4      2     version       u16, = 1 (MESH_FORMAT_VERSION); any other value is rejected
//! 6      2     flags         u16: bit 0 normals, bit 1 uvs, bit 2 colours, bits 3–4 the topology
//!                            (0 triangles, 1 lines, 2 points; 3 is invalid), bit 5 tangents,
//!                            bit 6 a second UV set; other bits must be 0
//! 8      4     vertex_count  u32
//! 12     4     index_count   u32, a multiple of 3 (triangles) or 2 (lines)
//! 16     ...   positions     vertex_count × 3 f32          (x, y, z; metres)
//!              normals       vertex_count × 3 f32          if flag bit 0 (unit length)
//!              uvs           vertex_count × 2 f32          if flag bit 1 (v = 0 is the image's top row)
//!              colours       vertex_count × 4 f32          if flag bit 2 (linear RGBA)
//!              tangents      vertex_count × 4 f32          if flag bit 5 (xyz, w = ±1: glTF's)
//!              uvs1          vertex_count × 2 f32          if flag bit 6 (glTF's TEXCOORD_1)
//!              indices       index_count × u32             counter-clockwise triangles (or segments,
//!                                                          or points), each < vertex_count
//! ```
//!
//! Items written before the topology bits existed have them 0: triangles, as they were.
//!
//! [`decode`] checks, in order: the magic, the version, the flags, that `index_count` makes whole
//! primitives, that the length is exactly what the counts and flags imply (computed without overflow), that
//! every float is finite and every index is below `vertex_count`. It never panics and allocates only
//! after the length check, so never more than the input's size. Every failure is a
//! [`MeshDecodeError`] naming the byte offset.

/// The magic at the start of every mesh item.
pub const MESH_MAGIC: [u8; 4] = *b"UMSH";
/// The version this code writes and reads.
pub const MESH_FORMAT_VERSION: u16 = 1;
/// Bytes before the positions.
pub const MESH_HEADER_LEN: usize = 16;

const FLAG_NORMALS: u16 = 1;
const FLAG_UVS: u16 = 2;
const FLAG_COLORS: u16 = 4;
const TOPOLOGY_SHIFT: u16 = 3;
const TOPOLOGY_MASK: u16 = 3 << TOPOLOGY_SHIFT;
const FLAG_TANGENTS: u16 = 32;
const FLAG_UVS1: u16 = 64;

/// What a mesh item's indices make.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MeshTopology {
    #[default]
    Triangles,
    Lines,
    Points,
}

impl MeshTopology {
    /// Indices per primitive.
    pub fn indices_per_primitive(self) -> usize {
        match self {
            MeshTopology::Triangles => 3,
            MeshTopology::Lines => 2,
            MeshTopology::Points => 1,
        }
    }

    fn bits(self) -> u16 {
        (self as u16) << TOPOLOGY_SHIFT
    }

    fn from_bits(flags: u16) -> Option<MeshTopology> {
        match (flags & TOPOLOGY_MASK) >> TOPOLOGY_SHIFT {
            0 => Some(MeshTopology::Triangles),
            1 => Some(MeshTopology::Lines),
            2 => Some(MeshTopology::Points),
            _ => None,
        }
    }

    fn noun(self) -> &'static str {
        match self {
            MeshTopology::Triangles => "triangles",
            MeshTopology::Lines => "line segments",
            MeshTopology::Points => "points",
        }
    }
}

/// One primitive's triangles, segments or points. `normals`, `uvs`, `colors`, `tangents` (the
/// model's own: xyz and the bitangent's sign, ±1) and `uvs1` (a second UV set) are empty or as
/// long as `positions`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MeshData {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub uvs: Vec<[f32; 2]>,
    pub colors: Vec<[f32; 4]>,
    pub indices: Vec<u32>,
    pub topology: MeshTopology,
    pub tangents: Vec<[f32; 4]>,
    pub uvs1: Vec<[f32; 2]>,
}

/// Why a mesh item could not be decoded.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("mesh data byte {offset}: {problem}")]
pub struct MeshDecodeError {
    pub offset: usize,
    pub problem: String,
}

fn fail<T>(offset: usize, problem: impl Into<String>) -> Result<T, MeshDecodeError> {
    Err(MeshDecodeError {
        offset,
        problem: problem.into(),
    })
}

impl MeshData {
    /// The number of triangles (0 for lines and points).
    pub fn triangle_count(&self) -> usize {
        match self.topology {
            MeshTopology::Triangles => self.indices.len() / 3,
            _ => 0,
        }
    }

    /// The number of primitives: triangles, segments or points.
    pub fn primitive_count(&self) -> usize {
        self.indices.len() / self.topology.indices_per_primitive()
    }

    /// The axis-aligned bounds of the positions, or `None` when there are none.
    pub fn bounds(&self) -> Option<([f32; 3], [f32; 3])> {
        let first = *self.positions.first()?;
        Some(
            self.positions
                .iter()
                .fold((first, first), |(mut lo, mut hi), p| {
                    for k in 0..3 {
                        lo[k] = lo[k].min(p[k]);
                        hi[k] = hi[k].max(p[k]);
                    }
                    (lo, hi)
                }),
        )
    }

    /// Checks the invariants [`encode`](Self::encode) relies on: attribute lengths, whole triangles,
    /// indices in range, finite floats. A description of the first violation otherwise.
    pub fn check(&self) -> Result<(), String> {
        let n = self.positions.len();
        if u32::try_from(n).is_err() || u32::try_from(self.indices.len()).is_err() {
            return Err("more than 2^32 - 1 vertices or indices".into());
        }
        for (what, len) in [
            ("normals", self.normals.len()),
            ("uvs", self.uvs.len()),
            ("colours", self.colors.len()),
            ("tangents", self.tangents.len()),
            ("second uvs", self.uvs1.len()),
        ] {
            if len != 0 && len != n {
                return Err(format!("{len} {what} for {n} positions"));
            }
        }
        if !self
            .indices
            .len()
            .is_multiple_of(self.topology.indices_per_primitive())
        {
            return Err(format!(
                "{} indices are not whole {}",
                self.indices.len(),
                self.topology.noun()
            ));
        }
        if let Some(i) = self.indices.iter().find(|&&i| i as usize >= n) {
            return Err(format!("index {i} out of range ({n} vertices)"));
        }
        let finite = self.positions.iter().flatten().all(|x| x.is_finite())
            && self.normals.iter().flatten().all(|x| x.is_finite())
            && self.uvs.iter().flatten().all(|x| x.is_finite())
            && self.colors.iter().flatten().all(|x| x.is_finite())
            && self.tangents.iter().flatten().all(|x| x.is_finite())
            && self.uvs1.iter().flatten().all(|x| x.is_finite());
        if !finite {
            return Err("a vertex attribute is not finite".into());
        }
        if let Some(t) = self.tangents.iter().find(|t| t[3] != 1.0 && t[3] != -1.0) {
            return Err(format!(
                "a tangent's w is {} (the bitangent's sign: 1 or -1)",
                t[3]
            ));
        }
        Ok(())
    }

    /// The encoded item (module doc). The data must pass [`check`](Self::check); the importer only
    /// builds data that does.
    pub fn encode(&self) -> Vec<u8> {
        let n = self.positions.len();
        let mut flags = self.topology.bits();
        if !self.normals.is_empty() {
            flags |= FLAG_NORMALS;
        }
        if !self.uvs.is_empty() {
            flags |= FLAG_UVS;
        }
        if !self.colors.is_empty() {
            flags |= FLAG_COLORS;
        }
        if !self.tangents.is_empty() {
            flags |= FLAG_TANGENTS;
        }
        if !self.uvs1.is_empty() {
            flags |= FLAG_UVS1;
        }
        let floats = n * (3 + 3 * usize::from(!self.normals.is_empty()))
            + n * (2 * usize::from(!self.uvs.is_empty())
                + 4 * usize::from(!self.colors.is_empty())
                + 4 * usize::from(!self.tangents.is_empty())
                + 2 * usize::from(!self.uvs1.is_empty()));
        let mut out = Vec::with_capacity(MESH_HEADER_LEN + 4 * (floats + self.indices.len()));
        out.extend_from_slice(&MESH_MAGIC);
        out.extend_from_slice(&MESH_FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&flags.to_le_bytes());
        out.extend_from_slice(&(n as u32).to_le_bytes());
        out.extend_from_slice(&(self.indices.len() as u32).to_le_bytes());
        let mut put = |v: &[f32]| {
            v.iter()
                .for_each(|x| out.extend_from_slice(&x.to_le_bytes()))
        };
        self.positions.iter().for_each(|p| put(p));
        self.normals.iter().for_each(|p| put(p));
        self.uvs.iter().for_each(|p| put(p));
        self.colors.iter().for_each(|p| put(p));
        self.tangents.iter().for_each(|p| put(p));
        self.uvs1.iter().for_each(|p| put(p));
        for i in &self.indices {
            out.extend_from_slice(&i.to_le_bytes());
        }
        out
    }
}

/// Reads little-endian values from a length-checked slice.
struct Cursor<'a> {
    bytes: &'a [u8],
    pos: usize,
}

impl Cursor<'_> {
    fn u32(&mut self) -> u32 {
        let mut b = [0u8; 4];
        if let Some(s) = self.bytes.get(self.pos..self.pos + 4) {
            b.copy_from_slice(s);
        }
        self.pos += 4;
        u32::from_le_bytes(b)
    }

    fn f32s<const N: usize>(&mut self, count: usize) -> Result<Vec<[f32; N]>, MeshDecodeError> {
        let mut out = Vec::with_capacity(count);
        for _ in 0..count {
            let at = self.pos;
            let mut v = [0f32; N];
            for x in &mut v {
                *x = f32::from_bits(self.u32());
            }
            if !v.iter().all(|x| x.is_finite()) {
                return fail(at, "a vertex attribute is not finite");
            }
            out.push(v);
        }
        Ok(out)
    }
}

/// Decodes a mesh item; see the module doc for what is checked.
pub fn decode(bytes: &[u8]) -> Result<MeshData, MeshDecodeError> {
    if bytes.len() < MESH_HEADER_LEN {
        return fail(
            bytes.len(),
            format!(
                "truncated header: {} of {MESH_HEADER_LEN} bytes",
                bytes.len()
            ),
        );
    }
    if bytes[..4] != MESH_MAGIC {
        return fail(0, "bad magic (not a Tabularium mesh)");
    }
    let version = u16::from_le_bytes([bytes[4], bytes[5]]);
    if version != MESH_FORMAT_VERSION {
        return fail(
            4,
            format!(
                "unsupported mesh format version {version} (this build reads version {MESH_FORMAT_VERSION})"
            ),
        );
    }
    let flags = u16::from_le_bytes([bytes[6], bytes[7]]);
    if flags & !(FLAG_NORMALS | FLAG_UVS | FLAG_COLORS | FLAG_TANGENTS | FLAG_UVS1 | TOPOLOGY_MASK)
        != 0
    {
        return fail(6, format!("unknown flags {flags:#06x}"));
    }
    let Some(topology) = MeshTopology::from_bits(flags) else {
        return fail(6, format!("unknown topology in flags {flags:#06x}"));
    };
    let mut c = Cursor { bytes, pos: 8 };
    let n = c.u32() as usize;
    let ni = c.u32() as usize;
    if !ni.is_multiple_of(topology.indices_per_primitive()) {
        return fail(
            12,
            format!("{ni} indices are not whole {}", topology.noun()),
        );
    }
    let has = |f: u16| usize::from(flags & f != 0);
    let per_vertex = 4
        * (3 + 3 * has(FLAG_NORMALS)
            + 2 * has(FLAG_UVS)
            + 4 * has(FLAG_COLORS)
            + 4 * has(FLAG_TANGENTS)
            + 2 * has(FLAG_UVS1)) as u64;
    let expected = (MESH_HEADER_LEN as u64)
        .checked_add((n as u64).saturating_mul(per_vertex))
        .and_then(|x| x.checked_add((ni as u64).checked_mul(4)?));
    if expected != Some(bytes.len() as u64) {
        return fail(
            8,
            format!(
                "{n} vertices and {ni} indices with flags {flags:#06x} do not fit the {} bytes present",
                bytes.len()
            ),
        );
    }
    let positions = c.f32s::<3>(n)?;
    let normals = if flags & FLAG_NORMALS != 0 {
        c.f32s::<3>(n)?
    } else {
        Vec::new()
    };
    let uvs = if flags & FLAG_UVS != 0 {
        c.f32s::<2>(n)?
    } else {
        Vec::new()
    };
    let colors = if flags & FLAG_COLORS != 0 {
        c.f32s::<4>(n)?
    } else {
        Vec::new()
    };
    let tangents = if flags & FLAG_TANGENTS != 0 {
        c.f32s::<4>(n)?
    } else {
        Vec::new()
    };
    let uvs1 = if flags & FLAG_UVS1 != 0 {
        c.f32s::<2>(n)?
    } else {
        Vec::new()
    };
    let mut indices = Vec::with_capacity(ni);
    for _ in 0..ni {
        let at = c.pos;
        let i = c.u32();
        if i as usize >= n {
            return fail(at, format!("index {i} out of range ({n} vertices)"));
        }
        indices.push(i);
    }
    Ok(MeshData {
        positions,
        normals,
        uvs,
        colors,
        indices,
        topology,
        tangents,
        uvs1,
    })
}

/// Area-weighted vertex normals: each triangle adds its unnormalised face normal (twice its area
/// along the normal) to its three vertices, then each sum is normalised; a vertex of degenerate
/// triangles only gets +Z. Indices must be in range (as [`MeshData::check`] requires).
pub fn area_weighted_normals(positions: &[[f32; 3]], indices: &[u32]) -> Vec<[f32; 3]> {
    let mut acc = vec![[0f64; 3]; positions.len()];
    for tri in indices.chunks_exact(3) {
        let idx = [tri[0], tri[1], tri[2]].map(|i| i as usize);
        let Some(p) = idx
            .iter()
            .map(|&i| positions.get(i).map(|v| v.map(f64::from)))
            .collect::<Option<Vec<[f64; 3]>>>()
        else {
            continue;
        };
        let e1 = [p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]];
        let e2 = [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]];
        let n = [
            e1[1] * e2[2] - e1[2] * e2[1],
            e1[2] * e2[0] - e1[0] * e2[2],
            e1[0] * e2[1] - e1[1] * e2[0],
        ];
        for i in idx {
            if let Some(a) = acc.get_mut(i) {
                (0..3).for_each(|k| a[k] += n[k]);
            }
        }
    }
    acc.into_iter()
        .map(|n| {
            let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
            if len > 0.0 && len.is_finite() {
                [
                    (n[0] / len) as f32,
                    (n[1] / len) as f32,
                    (n[2] / len) as f32,
                ]
            } else {
                [0.0, 0.0, 1.0]
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> MeshData {
        MeshData {
            positions: vec![
                [0.0, 0.0, 0.0],
                [1.0, 0.0, 0.0],
                [0.0, 1.0, 0.0],
                [1.0, 1.0, 0.5],
            ],
            normals: vec![[0.0, 0.0, 1.0]; 4],
            uvs: vec![[0.0, 1.0], [1.0, 1.0], [0.0, 0.0], [1.0, 0.0]],
            colors: vec![[1.0, 0.5, 0.25, 1.0]; 4],
            indices: vec![0, 1, 2, 2, 1, 3],
            topology: MeshTopology::Triangles,
            tangents: Vec::new(),
            uvs1: Vec::new(),
        }
    }

    #[test]
    fn round_trip_with_and_without_optional_attributes() {
        let m = sample();
        assert_eq!(m.check(), Ok(()));
        let bytes = m.encode();
        assert_eq!(&bytes[..4], b"UMSH");
        assert_eq!(bytes.len(), 16 + 4 * (12 + 12 + 8 + 16) + 6 * 4);
        assert_eq!(decode(&bytes), Ok(m.clone()));
        let bare = MeshData {
            normals: Vec::new(),
            uvs: Vec::new(),
            colors: Vec::new(),
            ..m.clone()
        };
        assert_eq!(decode(&bare.encode()), Ok(bare.clone()));
        let empty = MeshData::default();
        assert_eq!(decode(&empty.encode()), Ok(empty));
        // A model's own tangents travel too; a w that is not a sign is refused.
        let n = bare.positions.len();
        let tangents = MeshData {
            tangents: vec![[1.0, 0.0, 0.0, -1.0]; n],
            ..bare.clone()
        };
        assert_eq!(tangents.check(), Ok(()));
        assert_eq!(decode(&tangents.encode()), Ok(tangents.clone()));
        let bad = MeshData {
            tangents: vec![[1.0, 0.0, 0.0, 0.5]; n],
            ..bare
        };
        assert!(bad.check().expect_err("w 0.5").contains("sign"));
        // A second UV set travels after the tangents (flag bit 6); one of the wrong length or with
        // a NaN is refused before encoding, and a NaN in the encoded bytes names its offset.
        let uvs1 = MeshData {
            uvs1: vec![[0.25, 0.5], [0.75, 0.5], [0.25, 1.0], [0.75, 1.0]],
            ..m.clone()
        };
        assert_eq!(uvs1.check(), Ok(()));
        let encoded = uvs1.encode();
        assert_eq!(encoded.len(), bytes.len() + 4 * 2 * 4);
        assert_eq!(u16::from_le_bytes([encoded[6], encoded[7]]) & 64, 64);
        assert_eq!(decode(&encoded), Ok(uvs1.clone()));
        let short = MeshData {
            uvs1: vec![[0.0; 2]; 3],
            ..m.clone()
        };
        assert!(short.check().expect_err("3 of 4").contains("second uvs"));
        let mut nan = encoded.clone();
        let at = encoded.len() - 6 * 4 - 2 * 4;
        nan[at..at + 4].copy_from_slice(&f32::NAN.to_le_bytes());
        let e = decode(&nan).expect_err("NaN");
        assert_eq!(e.offset, at, "{e}");
    }

    #[test]
    fn every_truncation_and_extension_is_an_error() {
        let bytes = sample().encode();
        for n in 0..bytes.len() {
            assert!(decode(&bytes[..n]).is_err(), "{n}");
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(decode(&longer).is_err());
    }

    #[test]
    fn lines_and_points_round_trip_and_count_their_primitives() {
        let lines = MeshData {
            indices: vec![0, 1, 1, 2],
            topology: MeshTopology::Lines,
            ..sample()
        };
        assert_eq!(lines.check(), Ok(()));
        let bytes = lines.encode();
        assert_eq!(
            u16::from_le_bytes([bytes[6], bytes[7]]) >> 3,
            1,
            "topology bits"
        );
        assert_eq!(decode(&bytes), Ok(lines.clone()));
        assert_eq!((lines.triangle_count(), lines.primitive_count()), (0, 2));
        let points = MeshData {
            indices: vec![2, 0, 3],
            topology: MeshTopology::Points,
            ..sample()
        };
        assert_eq!(decode(&points.encode()), Ok(points.clone()));
        assert_eq!(points.primitive_count(), 3);
        // An odd count is not whole segments, for the writer and the reader.
        let odd = MeshData {
            indices: vec![0, 1, 2],
            ..lines.clone()
        };
        assert!(odd.check().expect_err("odd").contains("line segments"));
        let mut b = lines.encode();
        b[12..16].copy_from_slice(&3u32.to_le_bytes());
        let e = decode(&b).expect_err("odd");
        assert_eq!(e.offset, 12);
        assert!(e.problem.contains("line segments"), "{e}");
        // Topology 3 does not exist.
        let mut b = lines.encode();
        b[6] |= 3 << 3;
        let e = decode(&b).expect_err("topology 3");
        assert_eq!(e.offset, 6);
        assert!(e.problem.contains("topology"), "{e}");
        // Items from before the topology bits decode as triangles.
        assert_eq!(
            decode(&sample().encode()).map(|m| m.topology),
            Ok(MeshTopology::Triangles)
        );
    }

    #[test]
    fn bad_headers_indices_and_floats_are_errors() {
        let good = sample().encode();
        let mut b = good.clone();
        b[0] = b'X';
        assert_eq!(decode(&b).map_err(|e| e.offset), Err(0));
        let mut b = good.clone();
        b[4] = 2;
        let e = decode(&b).expect_err("version");
        assert!(e.problem.contains("version 2"), "{e}");
        let mut b = good.clone();
        b[6] = 0x80;
        assert_eq!(decode(&b).map_err(|e| e.offset), Err(6));
        // Huge counts never allocate: the length check fails first.
        let mut b = good.clone();
        b[8..12].copy_from_slice(&u32::MAX.to_le_bytes());
        assert_eq!(decode(&b).map_err(|e| e.offset), Err(8));
        let mut b = good.clone();
        b[12..16].copy_from_slice(&7u32.to_le_bytes());
        assert_eq!(decode(&b).map_err(|e| e.offset), Err(12));
        // The last index out of range.
        let mut b = good.clone();
        let at = b.len() - 4;
        b[at..].copy_from_slice(&4u32.to_le_bytes());
        assert_eq!(decode(&b).map_err(|e| e.offset), Err(at));
        // A NaN position.
        let mut b = good;
        b[16..20].copy_from_slice(&f32::NAN.to_le_bytes());
        assert_eq!(decode(&b).map_err(|e| e.offset), Err(16));
    }

    #[test]
    fn normals_are_area_weighted() {
        // Two triangles sharing vertex 0: a big one in the XY plane, a small one in the XZ plane.
        let positions = [
            [0.0, 0.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 2.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.5, 0.0, 0.0],
            [0.0, 0.0, 0.5],
        ];
        let n = area_weighted_normals(&positions, &[0, 1, 2, 0, 4, 5]);
        // Face normals: +Z with weight 4, -Y with weight 0.25.
        let expect = [0.0, -0.25, 4.0];
        let len = (0.25f64 * 0.25 + 16.0).sqrt();
        for k in 0..3 {
            assert!((f64::from(n[0][k]) - expect[k] / len).abs() < 1e-6, "{n:?}");
        }
        assert_eq!(n[1], [0.0, 0.0, 1.0]);
        assert_eq!(n[3], [0.0, 0.0, 1.0], "unused vertex");
        assert_eq!(n[4], [0.0, -1.0, 0.0]);
    }

    #[test]
    fn check_names_the_first_problem() {
        let mut m = sample();
        m.indices.push(9);
        assert!(m.check().is_err());
        let mut m = sample();
        m.uvs.pop();
        assert!(m.check().expect_err("uvs").contains("3 uvs"));
        let mut m = sample();
        m.positions[0][0] = f32::INFINITY;
        assert!(m.check().is_err());
    }
}
