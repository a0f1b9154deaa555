//! The interleaved vertex format and its construction from a [`PrimitivesDesc`].

use bytemuck::{Pod, Zeroable};
use ermes::PrimitivesDesc;
use glam::Vec3;

/// One interleaved vertex: position, normal, uv, colour (48 bytes).
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable, PartialEq)]
pub(crate) struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub uv: [f32; 2],
    pub color: [f32; 4],
}

pub(crate) const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 4] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x2, 3 => Float32x4];

pub(crate) fn vertex_layout() -> wgpu::VertexBufferLayout<'static> {
    wgpu::VertexBufferLayout {
        array_stride: size_of::<Vertex>() as wgpu::BufferAddress,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &VERTEX_ATTRIBUTES,
    }
}

/// Area-weighted vertex normals for primitives sent without normals.
fn generated_normals(p: &PrimitivesDesc) -> Vec<[f32; 3]> {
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

/// Interleaves the attributes, filling absent normals (generated), uvs (0) and colours (white).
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
        })
        .collect();
    (vertices, has_colors)
}
