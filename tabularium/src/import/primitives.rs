//! glTF mesh primitives to [`MeshData`]: triangle lists (strips and fans unrolled, non-indexed
//! primitives indexed), line lists (strips and loops unrolled) and points, positions, normals
//! (area-weighted for triangles when absent; lines and points without normals are lit facing the
//! viewer), the UV set the material samples, vertex colours (COLOR_0, RGB widened to RGBA). Morph
//! targets and skins are noted (the rest pose is kept).

use gltf::json::mesh::{Mode, Semantic};
use gltf::json::validation::Checked;

use super::accessor::{Attr, Reader};
use super::error::ImportError;
use super::mesh::{MeshData, MeshTopology, area_weighted_normals};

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

/// List indices (triangles, segments or points) from `mode`'s indices (glTF 2.0 §3.7.2.1).
fn lists(mode: Mode, idx: Vec<u32>) -> Result<(MeshTopology, Vec<u32>), String> {
    let topology = match mode {
        Mode::Triangles | Mode::TriangleStrip | Mode::TriangleFan => MeshTopology::Triangles,
        Mode::Lines | Mode::LineStrip | Mode::LineLoop => MeshTopology::Lines,
        Mode::Points => MeshTopology::Points,
    };
    Ok((
        topology,
        match mode {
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
            Mode::Lines => {
                if !idx.len().is_multiple_of(2) {
                    return Err(format!(
                        "{} indices (or vertices) are not whole line segments",
                        idx.len()
                    ));
                }
                idx
            }
            Mode::LineStrip | Mode::LineLoop => {
                let closing = mode == Mode::LineLoop && idx.len() > 2;
                let mut out = Vec::with_capacity(2 * idx.len());
                for w in idx.windows(2) {
                    out.extend([w[0], w[1]]);
                }
                if let (true, Some(&last), Some(&first)) = (closing, idx.last(), idx.first()) {
                    out.extend([last, first]);
                }
                out
            }
            Mode::Points => idx,
        },
    ))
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

/// Converts primitive `p` of mesh `m`; `uv_sets` are the glTF UV sets its material samples
/// ([`super::material::MaterialSpec::uv_sets`]: at most two, kept as the mesh's sets 0 and 1).
pub(crate) fn convert(
    reader: &Reader<'_>,
    m: usize,
    p: usize,
    uv_sets: &[u32],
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
    let (topology, indices) = lists(mode, indices)
        .map_err(|problem| reader.ctx.accessor(format!("{path}.indices"), problem))?;
    if let Some(bad) = indices.iter().find(|&&i| i as usize >= n) {
        return Err(reader.ctx.accessor(
            format!("{path}.indices"),
            format!("index {bad} is out of range: POSITION has {n} vertices"),
        ));
    }
    if indices.is_empty() {
        let what = match topology {
            MeshTopology::Triangles => "triangles",
            MeshTopology::Lines => "line segments",
            MeshTopology::Points => "points",
        };
        return Ok(Converted::Skipped(format!("{path}: no {what}; skipped")));
    }
    let surface = topology == MeshTopology::Triangles;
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
                    } else if surface {
                        [0.0, 0.0, 1.0]
                    } else {
                        // A line or point without a direction: lit facing the viewer.
                        [0.0; 3]
                    }
                })
                .collect()
        }
        None if surface => area_weighted_normals(&positions, &indices),
        None => Vec::new(),
    };
    // The UV sets its material samples: glTF set `uv_sets[k]` becomes the mesh's set k.
    let mut sets = [Vec::new(), Vec::new()];
    for (slot, &set) in sets.iter_mut().zip(uv_sets) {
        let name = format!("TEXCOORD_{set}");
        match attribute(prim, Semantic::TexCoords(set)) {
            Some(i) => {
                let (flat, _) =
                    reader.floats(i, Attr::TexCoord, &format!("{path}.attributes.{name}"))?;
                let uvs: Vec<[f32; 2]> = chunks(&flat, 2);
                same_count(&name, uvs.len())?;
                *slot = uvs;
            }
            None if set > 0 => notes.push(format!(
                "{path}: its material samples {name}, which it lacks; drawn untextured"
            )),
            None => {}
        }
    }
    let [uvs, uvs1] = sets;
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
    // The model's own tangents (glTF: used as given, with its normals; they belong to the UVs the
    // normal map samples, which Specus turns by the map's texture transform).
    let tangents = match attribute(prim, Semantic::Tangents) {
        Some(_) if !surface || normals.is_empty() || (uvs.is_empty() && uvs1.is_empty()) => {
            Vec::new()
        }
        Some(i) => {
            let (flat, _) =
                reader.floats(i, Attr::Tangent, &format!("{path}.attributes.TANGENT"))?;
            let tangents: Vec<[f32; 4]> = chunks(&flat, 4);
            same_count("TANGENT", tangents.len())?;
            tangents
                .into_iter()
                .map(|t| {
                    let len = (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]).sqrt();
                    let sign = if t[3] < 0.0 { -1.0 } else { 1.0 };
                    if len > 1e-12 && len.is_finite() {
                        [t[0] / len, t[1] / len, t[2] / len, sign]
                    } else {
                        [1.0, 0.0, 0.0, sign]
                    }
                })
                .collect()
        }
        None => Vec::new(),
    };
    let data = MeshData {
        positions,
        normals,
        uvs,
        colors,
        indices,
        topology,
        tangents,
        uvs1,
    };
    data.check()
        .map_err(|problem| reader.ctx.accessor(&path, problem))?;
    Ok(Converted::Mesh(data))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(mode: Mode, idx: Vec<u32>, expected: Result<(MeshTopology, Vec<u32>), ()>) {
        assert_eq!(lists(mode, idx).map_err(|_| ()), expected, "{mode:?}");
    }

    #[test]
    fn strips_fans_and_loops_become_lists() {
        use MeshTopology::{Lines, Points, Triangles};
        check(
            Mode::TriangleStrip,
            vec![0, 1, 2, 3, 4],
            Ok((Triangles, vec![0, 1, 2, 2, 1, 3, 2, 3, 4])),
        );
        check(
            Mode::TriangleFan,
            vec![0, 1, 2, 3],
            Ok((Triangles, vec![0, 1, 2, 0, 2, 3])),
        );
        check(Mode::TriangleStrip, vec![0, 1], Ok((Triangles, vec![])));
        check(Mode::Triangles, vec![0, 1], Err(()));
        check(Mode::Lines, vec![3, 4, 5, 6], Ok((Lines, vec![3, 4, 5, 6])));
        check(Mode::Lines, vec![3, 4, 5], Err(()));
        check(
            Mode::LineStrip,
            vec![0, 1, 2],
            Ok((Lines, vec![0, 1, 1, 2])),
        );
        check(
            Mode::LineLoop,
            vec![0, 1, 2],
            Ok((Lines, vec![0, 1, 1, 2, 2, 0])),
        );
        check(Mode::LineLoop, vec![0, 1], Ok((Lines, vec![0, 1])));
        check(Mode::LineStrip, vec![7], Ok((Lines, vec![])));
        check(Mode::Points, vec![2, 0, 1], Ok((Points, vec![2, 0, 1])));
    }
}
