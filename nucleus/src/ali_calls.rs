//! The ALI calls that bring stored models to life: instancing with a full transform, primitives from a
//! Data item of the calling tabula (the Tabularium mesh format), a material's alpha mode and a camera's
//! clip range. Their signatures are in [`crate::ali::ALI_FUNCTIONS`] with the others.

use ermes::{AlphaMode, SgNodeDesc};
use psaltria::Value;
use tabularium::Serial;
use tabularium::import::mesh;

use crate::ali::{AliCall, Spawn, f, finite, u};
use crate::cellula_frame::CellulaTransform;
use crate::scene_out;

/// `ALI_SgPrimitivesFromData` flag: send the vertex colours.
const DATA_COLORS: u32 = 1;

impl AliCall<'_> {
    /// `ALI_TunnelByte(index)` and `ALI_TunnelPathByte(index)`.
    pub(crate) fn tunnel_byte(
        &mut self,
        function: crate::ali::AliFn,
        a: &[Value],
    ) -> Result<Value, String> {
        use ermes::TunnelInput;
        let index = u(a, 0) as usize;
        let (bytes, what): (&[u8], &str) = match (&self.state.tunnel, function) {
            (Some(TunnelInput::Network { bytes, .. }), crate::ali::AliFn::TunnelByte)
            | (Some(TunnelInput::File { bytes, .. }), crate::ali::AliFn::TunnelByte) => {
                (bytes, "data")
            }
            (Some(TunnelInput::File { path, .. }), crate::ali::AliFn::TunnelPathByte) => {
                (path.as_bytes(), "path")
            }
            _ => {
                return Err(
                    "no tunnel data to read: call it from _network_ or _file_ (the path only from _file_)"
                        .into(),
                );
            }
        };
        bytes
            .get(index)
            .map(|&b| Value::U32(u32::from(b)))
            .ok_or_else(|| {
                format!(
                    "{what} byte {index} is past the end ({} bytes)",
                    bytes.len()
                )
            })
    }

    /// `ALI_SgVertexColor(node, index, r, g, b, a)`.
    pub(crate) fn vertex_color(&mut self, a: &[Value]) -> Result<(), String> {
        let c: Vec<f64> = (2..6).map(|i| f(a, i)).collect();
        finite(&c, "the vertex colour")?;
        if c.iter().any(|v| !(0.0..=1.0).contains(v)) {
            return Err(format!(
                "vertex colour components must be within 0..1, got {c:?}"
            ));
        }
        let index = u(a, 1) as usize;
        let p = scene_out::primitives(self.desc(u(a, 0))?)?;
        if index >= p.positions.len() {
            return Err(format!(
                "vertex {index} does not exist (the node has {})",
                p.positions.len()
            ));
        }
        p.colors.resize(p.positions.len(), [1.0; 4]);
        p.colors[index] = [c[0] as f32, c[1] as f32, c[2] as f32, c[3] as f32];
        Ok(())
    }

    /// `ALI_InstanceCellula(serial, fixed, x, y, z, qx, qy, qz, qw, sx, sy, sz)`.
    pub(crate) fn instance_cellula(&mut self, a: &[Value]) -> Result<Value, String> {
        let serial = Serial(u64::from(u(a, 0)));
        if self.tabularium.get(serial).is_none() {
            return Err(format!("no tabula with serial {serial}"));
        }
        let v: Vec<f64> = (2..12).map(|i| f(a, i)).collect();
        finite(&v, "the transform")?;
        let q = [v[3], v[4], v[5], v[6]];
        let norm = q.iter().map(|x| x * x).sum::<f64>().sqrt();
        if !(norm > 1e-9 && norm.is_finite()) {
            return Err(format!("the rotation quaternion {q:?} has no direction"));
        }
        let transform = CellulaTransform {
            translation: [v[0], v[1], v[2]],
            rotation: if norm == 1.0 { q } else { q.map(|x| x / norm) },
            scale: [v[7], v[8], v[9]],
        };
        let params = std::mem::take(&mut self.state.pending_params);
        let params = match self.tabularium.get(serial) {
            Some(target) => crate::ali_interface::interface_params(target, params)?,
            None => params,
        };
        let instance = self.state.next_instance;
        self.state.next_instance += 1;
        self.state.spawns.push(Spawn {
            serial,
            parent: self.caller,
            params,
            transform,
            fixed: u(a, 1) != 0,
            instance,
            anchor: None,
        });
        Ok(Value::U32(instance))
    }

    /// `ALI_SgPrimitivesFromData(node, item, flags)`.
    pub(crate) fn primitives_from_data(&mut self, a: &[Value]) -> Result<Value, String> {
        let (item, flags) = (u(a, 1), u(a, 2));
        if flags & !DATA_COLORS != 0 {
            return Err(format!("unknown flags {flags:#x} (only UM_SG_DATA_COLORS)"));
        }
        let tabula = self
            .tabularium
            .get(self.serial)
            .ok_or_else(|| format!("the calling tabula {} is not loaded", self.serial))?;
        let entry = tabula.data.values().nth(item as usize).ok_or_else(|| {
            format!(
                "tabula {} has no Data item {item} (it has {})",
                tabula.qualified_name(),
                tabula.data.len()
            )
        })?;
        let data = mesh::decode(&entry.bytes)
            .map_err(|e| format!("tabula {}: {}: {e}", tabula.qualified_name(), entry.name))?;
        let count = u32::try_from(data.primitive_count()).unwrap_or(u32::MAX);
        let p = scene_out::primitives(self.desc(u(a, 0))?)?;
        p.positions = data.positions;
        p.normals = data.normals;
        p.uvs = data.uvs;
        p.uvs1 = data.uvs1;
        p.colors = if flags & DATA_COLORS != 0 {
            data.colors
        } else {
            Vec::new()
        };
        // The model's own tangents, when it has them (what a normal map is turned by).
        p.tangents = data.tangents;
        p.indices = data.indices;
        p.topology = match data.topology {
            mesh::MeshTopology::Triangles => ermes::Topology::Triangles,
            mesh::MeshTopology::Lines => ermes::Topology::Lines,
            mesh::MeshTopology::Points => ermes::Topology::Points,
        };
        Ok(Value::U32(count))
    }

    /// `ALI_SgMaterialAlpha(node, mode, cutoff)`.
    pub(crate) fn material_alpha(&mut self, a: &[Value]) -> Result<(), String> {
        let cutoff = f(a, 2);
        let alpha = match u(a, 1) {
            0 => AlphaMode::Opaque,
            1 => {
                if !(0.0..=1.0).contains(&cutoff) {
                    return Err(format!("the alpha cutoff {cutoff} is not within 0..1"));
                }
                AlphaMode::Mask {
                    cutoff: cutoff as f32,
                }
            }
            2 => AlphaMode::Blend,
            m => {
                return Err(format!(
                    "alpha mode {m} is not one of UM_SG_ALPHA_OPAQUE..UM_SG_ALPHA_BLEND"
                ));
            }
        };
        scene_out::material(self.desc(u(a, 0))?)?.alpha = alpha;
        Ok(())
    }

    /// `ALI_SgCameraClip(node, near, far)`.
    pub(crate) fn camera_clip(&mut self, a: &[Value]) -> Result<(), String> {
        let (near, far) = (f(a, 1) as f32, f(a, 2) as f32);
        finite(&[f64::from(near), f64::from(far)], "the clip distances")?;
        if !(near > 0.0 && far > near) {
            return Err(format!(
                "clip distances near {near}, far {far}: need 0 < near < far"
            ));
        }
        match self.desc(u(a, 0))? {
            SgNodeDesc::Camera(c) => {
                c.near = near;
                c.far = far;
                Ok(())
            }
            other => Err(format!(
                "expected a camera node, found a {:?} node",
                other.kind()
            )),
        }
    }
}
