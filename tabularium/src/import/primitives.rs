//! glTF mesh primitives to [`MeshData`]: triangle lists (strips and fans unrolled, non-indexed
//! primitives indexed), positions, normals (area-weighted when absent), the UV set the material
//! samples, vertex colours (COLOR_0, RGB widened to RGBA). Points and lines are not drawable by the
//! scene graph and are skipped with a note; so are morph targets and skins (the rest pose is kept).

use gltf::json::mesh::{Mode, Semantic};
use gltf::json::validation::Checked;

use super::accessor::{Attr, Reader};
use super::error::ImportError;
use super::material::UvTransform;
use super::mesh::{MeshData, area_weighted_normals};

/// What became of one primitive.
#[derive(Debug)]
pub(crate) enum Converted {
    Mesh(MeshData),
    /// Not drawable; the note says why.
    Skipped(String),
}

fn attribute(prim: &gltf::json::mesh::Primitive, semantic: Semantic) -> Option<usize> {
    prim.attributes
        .get(&Checked::Valid(semantic))
        .map(|i| i.value())
}

/// Triangle-list indices from `mode`'s indices (glTF 2.0 §3.7.2.1).
fn triangles(mode: Mode, idx: Vec<u32>) -> Result<Vec<u32>, String> {
    Ok(match mode {
        Mode::Triangles => {
            if !idx.len().is_multiple_of(3) {
                return Err(format!(
                    "{} indices (or vertices) are not whole triangles",
                    idx.len()
                ));
            }
            idx
        }
        Mode::TriangleStrip => {
            let mut out = Vec::with_capacity(idx.len().saturating_sub(2) * 3);
            for i in 0..idx.len().saturating_sub(2) {
                if i.is_multiple_of(2) {
                    out.extend([idx[i], idx[i + 1], idx[i + 2]]);
                } else {
                    out.extend([idx[i + 1], idx[i], idx[i + 2]]);
                }
            }
            out
        }
        Mode::TriangleFan => {
            let mut out = Vec::with_capacity(idx.len().saturating_sub(2) * 3);
            for i in 1..idx.len().saturating_sub(1) {
                out.extend([idx[0], idx[i], idx[i + 1]]);
            }
            out
        }
        Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip => Vec::new(),
    })
}

fn chunks<const N: usize>(flat: &[f32], width: usize) -> Vec<[f32; N]> {
    flat.chunks_exact(width)
        .map(|c| {
            let mut v = [1f32; N];
            v.iter_mut().zip(c).for_each(|(d, s)| *d = *s);
            v
        })
        .collect()
}

/// Converts primitive `p` of mesh `m`; `tex_coord` is the UV set its material samples, transformed by
/// `uv_transform` (`KHR_texture_transform`).
pub(crate) fn convert(
    reader: &Reader<'_>,
    m: usize,
    p: usize,
    tex_coord: u32,
    uv_transform: Option<&UvTransform>,
    notes: &mut Vec<String>,
) -> Result<Converted, ImportError> {
    let path = format!("meshes[{m}].primitives[{p}]");
    let prim = reader
        .root
        .meshes
        .get(m)
        .and_then(|mesh| mesh.primitives.get(p))
        .ok_or_else(|| reader.ctx.invalid(&path, "does not exist"))?;
    let mode = match prim.mode {
        Checked::Valid(mode) => mode,
        Checked::Invalid => return Err(reader.ctx.invalid(format!("{path}.mode"), "invalid")),
    };
    if matches!(
        mode,
        Mode::Points | Mode::Lines | Mode::LineLoop | Mode::LineStrip
    ) {
        return Ok(Converted::Skipped(format!(
            "{path}: mode {mode:?} is not drawn (triangles only); skipped"
        )));
    }
    let position = attribute(prim, Semantic::Positions).ok_or_else(|| {
        reader
            .ctx
            .invalid(format!("{path}.attributes"), "has no POSITION")
    })?;
    let (flat, _) = reader.floats(
        position,
        Attr::Position,
        &format!("{path}.attributes.POSITION"),
    )?;
    let positions: Vec<[f32; 3]> = chunks(&flat, 3);
    let n = positions.len();
    if u32::try_from(n).is_err() {
        return Err(reader
            .ctx
            .limit(format!("{path}: vertex count {n}"), u64::from(u32::MAX)));
    }
    let same_count = |what: &str, len: usize| -> Result<(), ImportError> {
        if len == n {
            Ok(())
        } else {
            Err(reader.ctx.accessor(
                format!("{path}.attributes.{what}"),
                format!("has {len} elements, POSITION has {n}"),
            ))
        }
    };
    let indices = match prim.indices {
        Some(i) => reader.indices(i.value(), &format!("{path}.indices"))?,
        None => (0..n as u32).collect(),
    };
    let indices = triangles(mode, indices)
        .map_err(|problem| reader.ctx.accessor(format!("{path}.indices"), problem))?;
    if let Some(bad) = indices.iter().find(|&&i| i as usize >= n) {
        return Err(reader.ctx.accessor(
            format!("{path}.indices"),
            format!("index {bad} is out of range: POSITION has {n} vertices"),
        ));
    }
    if indices.is_empty() {
        return Ok(Converted::Skipped(format!("{path}: no triangles; skipped")));
    }
    let normals = match attribute(prim, Semantic::Normals) {
        Some(i) => {
            let (flat, _) = reader.floats(i, Attr::Normal, &format!("{path}.attributes.NORMAL"))?;
            let normals: Vec<[f32; 3]> = chunks(&flat, 3);
            same_count("NORMAL", normals.len())?;
            normals
                .into_iter()
                .map(|v| {
                    let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                    if len > 1e-12 && len.is_finite() {
                        v.map(|x| x / len)
                    } else {
                        [0.0, 0.0, 1.0]
                    }
                })
                .collect()
        }
        None => area_weighted_normals(&positions, &indices),
    };
    let uvs = match attribute(prim, Semantic::TexCoords(tex_coord)) {
        Some(i) => {
            let name = format!("TEXCOORD_{tex_coord}");
            let (flat, _) =
                reader.floats(i, Attr::TexCoord, &format!("{path}.attributes.{name}"))?;
            let mut uvs: Vec<[f32; 2]> = chunks(&flat, 2);
            same_count(&name, uvs.len())?;
            if let Some(t) = uv_transform {
                uvs.iter_mut().for_each(|uv| *uv = t.apply(*uv));
            }
            uvs
        }
        None => {
            if uv_transform.is_some() || tex_coord > 0 {
                notes.push(format!(
                    "{path}: its material samples TEXCOORD_{tex_coord}, which it lacks; drawn untextured"
                ));
            }
            Vec::new()
        }
    };
    let colors = match attribute(prim, Semantic::Colors(0)) {
        Some(i) => {
            let (flat, width) =
                reader.floats(i, Attr::Color, &format!("{path}.attributes.COLOR_0"))?;
            let colors: Vec<[f32; 4]> = chunks(&flat, width);
            same_count("COLOR_0", colors.len())?;
            colors
        }
        None => Vec::new(),
    };
    let data = MeshData {
        positions,
        normals,
        uvs,
        colors,
        indices,
    };
    data.check()
        .map_err(|problem| reader.ctx.accessor(&path, problem))?;
    Ok(Converted::Mesh(data))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strips_and_fans_become_lists() {
        assert_eq!(
            triangles(Mode::TriangleStrip, vec![0, 1, 2, 3, 4]),
            Ok(vec![0, 1, 2, 2, 1, 3, 2, 3, 4])
        );
        assert_eq!(
            triangles(Mode::TriangleFan, vec![0, 1, 2, 3]),
            Ok(vec![0, 1, 2, 0, 2, 3])
        );
        assert_eq!(triangles(Mode::TriangleStrip, vec![0, 1]), Ok(vec![]));
        assert!(triangles(Mode::Triangles, vec![0, 1]).is_err());
    }
}
