//! The interleaved vertex format and its construction from a [`PrimitivesDesc`].

use bytemuck::{Pod, Zeroable};
use ermes::{PrimitivesDesc, Topology};
use glam::Vec3;

/// One interleaved vertex: position, normal, uv, colour, tangent, second uv (72 bytes). The tangent
/// (xyz, and the bitangent's sign in w, MikkTSpace's encoding) is zero unless the primitives were
/// built for a normal-mapped material ([`build_vertices_with_tangents`]).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable, PartialEq)]
pub(crate) struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub uv: [f32; 2],
    pub color: [f32; 4],
    pub tangent: [f32; 4],
    pub uv1: [f32; 2],
}

pub(crate) const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 6] = wgpu::vertex_attr_array![
    0 => Float32x3, 1 => Float32x3, 2 => Float32x2, 3 => Float32x4, 4 => Float32x4, 5 => Float32x2
];

pub(crate) fn vertex_layout() -> wgpu::VertexBufferLayout<'static> {
    wgpu::VertexBufferLayout {
        array_stride: size_of::<Vertex>() as wgpu::BufferAddress,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &VERTEX_ATTRIBUTES,
    }
}

/// Area-weighted vertex normals for triangles sent without normals; zero for lines and points (the
/// shader then lights them as a surface facing the viewer).
fn generated_normals(p: &PrimitivesDesc) -> Vec<[f32; 3]> {
    if p.topology != Topology::Triangles {
        return vec![[0.0; 3]; p.positions.len()];
    }
    let mut acc = vec![Vec3::ZERO; p.positions.len()];
    for tri in p.indices.chunks_exact(3) {
        let [a, b, c] = [tri[0], tri[1], tri[2]].map(|i| i as usize);
        let [pa, pb, pc] = [a, b, c].map(|i| Vec3::from(p.positions[i]));
        let n = (pb - pa).cross(pc - pa);
        for i in [a, b, c] {
            acc[i] += n;
        }
    }
    acc.into_iter()
        .map(|n| n.normalize_or(Vec3::Z).to_array())
        .collect()
}

/// Interleaves the attributes, filling absent normals (generated), uvs of either set (0) and colours
/// (white).
/// Returns the vertices and whether the primitives carry vertex colours (lighting off, seed G8).
pub(crate) fn build_vertices(p: &PrimitivesDesc) -> (Vec<Vertex>, bool) {
    let generated;
    let normals: &[[f32; 3]] = if p.normals.is_empty() {
        generated = generated_normals(p);
        &generated
    } else {
        &p.normals
    };
    let has_colors = !p.colors.is_empty();
    let vertices = p
        .positions
        .iter()
        .enumerate()
        .map(|(i, &position)| Vertex {
            position,
            normal: normals[i],
            uv: p.uvs.get(i).copied().unwrap_or([0.0; 2]),
            color: p.colors.get(i).copied().unwrap_or([1.0; 4]),
            tangent: [0.0; 4],
            uv1: p.uvs1.get(i).copied().unwrap_or([0.0; 2]),
        })
        .collect();
    (vertices, has_colors)
}

/// The triangle corners of an indexed mesh, for MikkTSpace, which reads and writes per corner, with
/// the UV set whose tangent frame it finds (`set` 1: `uv1`).
struct Corners<'a> {
    vertices: &'a [Vertex],
    indices: &'a [u32],
    tangents: Vec<[f32; 4]>,
    set: u32,
}

impl bevy_mikktspace::Geometry for Corners<'_> {
    fn num_faces(&self) -> usize {
        self.indices.len() / 3
    }
    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }
    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.vertices[self.indices[face * 3 + vert] as usize].position
    }
    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.vertices[self.indices[face * 3 + vert] as usize].normal
    }
    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        let v = &self.vertices[self.indices[face * 3 + vert] as usize];
        if self.set == 1 { v.uv1 } else { v.uv }
    }
    fn set_tangent(
        &mut self,
        tangent_space: Option<bevy_mikktspace::TangentSpace>,
        face: usize,
        vert: usize,
    ) {
        if let Some(t) = tangent_space {
            self.tangents[face * 3 + vert] = t.tangent_encoded();
        }
    }
}

/// The primitives re-indexed with a MikkTSpace tangent per vertex for UV set `set` (what Specus draws
/// a material whose normal map samples that set with, [`build_vertices_with_tangents`]): positions,
/// normals (generated when absent), uvs, colours, indices, and `[x, y, z, bitangent sign]` tangents.
/// For writers of files that carry tangents (glTF's `TANGENT`).
pub fn with_tangents(p: &PrimitivesDesc, set: u32) -> (PrimitivesDesc, Vec<[f32; 4]>) {
    let (vertices, indices, has_colors) = build_vertices_with_tangents(p, set);
    let desc = PrimitivesDesc {
        topology: p.topology,
        positions: vertices.iter().map(|v| v.position).collect(),
        normals: vertices.iter().map(|v| v.normal).collect(),
        uvs: if p.uvs.is_empty() {
            Vec::new()
        } else {
            vertices.iter().map(|v| v.uv).collect()
        },
        uvs1: if p.uvs1.is_empty() {
            Vec::new()
        } else {
            vertices.iter().map(|v| v.uv1).collect()
        },
        colors: if has_colors {
            vertices.iter().map(|v| v.color).collect()
        } else {
            Vec::new()
        },
        indices,
        tangents: Vec::new(),
    };
    (desc, vertices.iter().map(|v| v.tangent).collect())
}

/// [`build_vertices`] with MikkTSpace tangents (Mikkelsen 2008, the tangent space normal maps are
/// baked in, and glTF's when a file has none): computed per triangle corner, then corners of one
/// vertex with equal tangents welded again, so a vertex is split only where its tangent frame is
/// (a UV seam or a mirror). Also returns the new indices. Degenerate corners (no UV gradient) keep
/// a zero tangent, which the shader treats as "no normal map here". `set` is the UV set the normal
/// map samples; a model's own tangents are used whatever it is (glTF's belong to the normal map's).
pub(crate) fn build_vertices_with_tangents(
    p: &PrimitivesDesc,
    set: u32,
) -> (Vec<Vertex>, Vec<u32>, bool) {
    let (mut vertices, has_colors) = build_vertices(p);
    let indices: Vec<u32> = p
        .indices
        .iter()
        .copied()
        .filter(|&i| (i as usize) < vertices.len())
        .collect();
    let indices = &indices[..indices.len() / 3 * 3];
    // The model's own tangents, when it has them (glTF: used as given).
    if p.tangents.len() == p.positions.len() && !p.tangents.is_empty() {
        for (v, t) in vertices.iter_mut().zip(&p.tangents) {
            v.tangent = *t;
        }
        return (vertices, indices.to_vec(), has_colors);
    }
    let mut corners = Corners {
        vertices: &vertices,
        indices,
        tangents: vec![[0.0; 4]; indices.len()],
        set,
    };
    let uvs = if set == 1 { &p.uvs1 } else { &p.uvs };
    if uvs.len() != p.positions.len() || bevy_mikktspace::generate_tangents(&mut corners).is_err() {
        return (vertices, indices.to_vec(), has_colors);
    }
    let mut welded: Vec<Vertex> = Vec::with_capacity(vertices.len());
    let mut out = Vec::with_capacity(indices.len());
    let mut seen: std::collections::HashMap<(u32, [u32; 4]), u32> =
        std::collections::HashMap::with_capacity(vertices.len());
    for (corner, &i) in indices.iter().enumerate() {
        let t = corners.tangents[corner];
        let key = (i, t.map(f32::to_bits));
        let index = *seen.entry(key).or_insert_with(|| {
            welded.push(Vertex {
                tangent: t,
                ..vertices[i as usize]
            });
            (welded.len() - 1) as u32
        });
        out.push(index);
    }
    (welded, out, has_colors)
}
