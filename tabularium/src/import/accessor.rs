//! Reading glTF accessors with every bound checked: component type and element type against what the
//! attribute allows, `byteOffset`/`byteStride`/`count` against the buffer view and the buffer view
//! against its buffer (all in u64, without overflow), sparse substitutions, and the import limits on
//! element counts. Nothing is allocated before the sizes are known to fit the bytes present.

use std::borrow::Cow;

use gltf::json::Root;
use gltf::json::accessor::{ComponentType, Type};
use gltf::json::validation::Checked;

use super::error::{Ctx, ImportError};

/// What an attribute may be stored as (glTF 2.0 §3.7.2.1; with `KHR_mesh_quantization`, the wider
/// set of that extension).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Attr {
    /// POSITION: VEC3 of FLOAT; quantized, also of (normalized) BYTE, UNSIGNED_BYTE, SHORT,
    /// UNSIGNED_SHORT.
    Position,
    /// NORMAL: VEC3 of FLOAT; quantized, also of normalized BYTE or SHORT.
    Normal,
    /// TEXCOORD_n: VEC2 of FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT; quantized, also of
    /// (normalized) BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT.
    TexCoord,
    /// COLOR_n: VEC3 or VEC4 of FLOAT, or normalized UNSIGNED_BYTE / UNSIGNED_SHORT.
    Color,
    /// TANGENT: VEC4 of FLOAT; quantized, also of normalized BYTE or SHORT.
    Tangent,
    /// An animation sampler's input: SCALAR of FLOAT (seconds).
    KeyTimes,
    /// Translation or scale keys: VEC3 of FLOAT; quantized, also of (normalized) BYTE,
    /// UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT.
    KeyVec3,
    /// Rotation keys: VEC4 of FLOAT or normalized BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT.
    KeyRotation,
}

impl Attr {
    fn allows(self, ty: Type, ct: ComponentType, normalized: bool, quantized: bool) -> bool {
        let float = ct == ComponentType::F32 && !normalized;
        let unorm = matches!(ct, ComponentType::U8 | ComponentType::U16) && normalized;
        let small = matches!(
            ct,
            ComponentType::I8 | ComponentType::U8 | ComponentType::I16 | ComponentType::U16
        );
        let snorm = matches!(ct, ComponentType::I8 | ComponentType::I16) && normalized;
        match self {
            Attr::Position => ty == Type::Vec3 && (float || quantized && small),
            Attr::Normal => ty == Type::Vec3 && (float || quantized && snorm),
            Attr::TexCoord => ty == Type::Vec2 && (float || unorm || quantized && small),
            Attr::Color => matches!(ty, Type::Vec3 | Type::Vec4) && (float || unorm),
            Attr::Tangent => ty == Type::Vec4 && (float || quantized && snorm),
            Attr::KeyTimes => ty == Type::Scalar && float,
            Attr::KeyVec3 => ty == Type::Vec3 && (float || quantized && small),
            Attr::KeyRotation => ty == Type::Vec4 && (float || normalized && small),
        }
    }

    fn expected(self, quantized: bool) -> &'static str {
        match (self, quantized) {
            (Attr::Position, false) | (Attr::Normal, false) => {
                "VEC3 of FLOAT (other component types need KHR_mesh_quantization)"
            }
            (Attr::Position, true) => "VEC3 of FLOAT, BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT",
            (Attr::Normal, true) => "VEC3 of FLOAT or normalized BYTE/SHORT",
            (Attr::TexCoord, false) => {
                "VEC2 of FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT (others need KHR_mesh_quantization)"
            }
            (Attr::TexCoord, true) => "VEC2 of FLOAT, BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT",
            (Attr::Color, _) => "VEC3/VEC4 of FLOAT or normalized UNSIGNED_BYTE/UNSIGNED_SHORT",
            (Attr::Tangent, false) => {
                "VEC4 of FLOAT (other component types need KHR_mesh_quantization)"
            }
            (Attr::Tangent, true) => "VEC4 of FLOAT or normalized BYTE/SHORT",
            (Attr::KeyTimes, _) => "SCALAR of FLOAT",
            (Attr::KeyVec3, false) => "VEC3 of FLOAT (others need KHR_mesh_quantization)",
            (Attr::KeyVec3, true) => "VEC3 of FLOAT, BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT",
            (Attr::KeyRotation, _) => {
                "VEC4 of FLOAT or normalized BYTE/UNSIGNED_BYTE/SHORT/UNSIGNED_SHORT"
            }
        }
    }
}

fn component_name(ct: ComponentType) -> &'static str {
    match ct {
        ComponentType::I8 => "BYTE",
        ComponentType::U8 => "UNSIGNED_BYTE",
        ComponentType::I16 => "SHORT",
        ComponentType::U16 => "UNSIGNED_SHORT",
        ComponentType::U32 => "UNSIGNED_INT",
        ComponentType::F32 => "FLOAT",
    }
}

fn type_name(ty: Type) -> &'static str {
    match ty {
        Type::Scalar => "SCALAR",
        Type::Vec2 => "VEC2",
        Type::Vec3 => "VEC3",
        Type::Vec4 => "VEC4",
        Type::Mat2 => "MAT2",
        Type::Mat3 => "MAT3",
        Type::Mat4 => "MAT4",
    }
}

fn component_size(ct: ComponentType) -> u64 {
    match ct {
        ComponentType::I8 | ComponentType::U8 => 1,
        ComponentType::I16 | ComponentType::U16 => 2,
        ComponentType::U32 | ComponentType::F32 => 4,
    }
}

fn components(ty: Type) -> u64 {
    match ty {
        Type::Scalar => 1,
        Type::Vec2 => 2,
        Type::Vec3 => 3,
        Type::Vec4 | Type::Mat2 => 4,
        Type::Mat3 => 9,
        Type::Mat4 => 16,
    }
}

/// One component at `at` as f32, normalised when asked (glTF 2.0 §3.11). `at` is in bounds.
fn component(bytes: &[u8], at: usize, ct: ComponentType, normalized: bool) -> f32 {
    let b = |n: usize| bytes.get(at + n).copied().unwrap_or(0);
    match ct {
        ComponentType::F32 => f32::from_le_bytes([b(0), b(1), b(2), b(3)]),
        ComponentType::U32 => u32::from_le_bytes([b(0), b(1), b(2), b(3)]) as f32,
        ComponentType::U8 if normalized => f32::from(b(0)) / 255.0,
        ComponentType::U8 => f32::from(b(0)),
        ComponentType::I8 if normalized => (f32::from(b(0) as i8) / 127.0).max(-1.0),
        ComponentType::I8 => f32::from(b(0) as i8),
        ComponentType::U16 if normalized => f32::from(u16::from_le_bytes([b(0), b(1)])) / 65535.0,
        ComponentType::U16 => f32::from(u16::from_le_bytes([b(0), b(1)])),
        ComponentType::I16 if normalized => {
            (f32::from(i16::from_le_bytes([b(0), b(1)])) / 32767.0).max(-1.0)
        }
        ComponentType::I16 => f32::from(i16::from_le_bytes([b(0), b(1)])),
    }
}

fn index_value(bytes: &[u8], at: usize, ct: ComponentType) -> u32 {
    let b = |n: usize| bytes.get(at + n).copied().unwrap_or(0);
    match ct {
        ComponentType::U8 | ComponentType::I8 => u32::from(b(0)),
        ComponentType::U16 | ComponentType::I16 => u32::from(u16::from_le_bytes([b(0), b(1)])),
        ComponentType::U32 | ComponentType::F32 => u32::from_le_bytes([b(0), b(1), b(2), b(3)]),
    }
}

/// Reads accessors of one model.
pub(crate) struct Reader<'r> {
    pub ctx: &'r Ctx,
    pub root: &'r Root,
    pub buffers: &'r [Cow<'r, [u8]>],
    /// The most elements one accessor may have.
    pub max_elements: u64,
    /// Whether the model uses `KHR_mesh_quantization` (wider attribute component types).
    pub quantized: bool,
}

/// A checked window of a buffer: where elements start, their stride and size, how many.
struct Window<'b> {
    bytes: &'b [u8],
    stride: usize,
}

impl<'r> Reader<'r> {
    /// The bytes of buffer view `view` holding `count` elements of `elem` bytes from `offset`.
    fn window(
        &self,
        view: usize,
        offset: u64,
        count: u64,
        elem: u64,
        strided: bool,
        path: &str,
    ) -> Result<Window<'r>, ImportError> {
        let at = |what: String| self.ctx.accessor(path, what);
        let v = self
            .root
            .buffer_views
            .get(view)
            .ok_or_else(|| at(format!("bufferView {view} does not exist")))?;
        let buffer = self.buffers.get(v.buffer.value()).ok_or_else(|| {
            at(format!(
                "bufferViews[{view}]: buffer {} does not exist",
                v.buffer.value()
            ))
        })?;
        let v_off = v.byte_offset.map_or(0, |o| o.0);
        let v_len = v.byte_length.0;
        if v_off
            .checked_add(v_len)
            .is_none_or(|end| end > buffer.len() as u64)
        {
            return Err(at(format!(
                "bufferViews[{view}]: bytes {v_off}..+{v_len} exceed buffers[{}] ({} bytes)",
                v.buffer.value(),
                buffer.len()
            )));
        }
        let stride = match v.byte_stride {
            Some(s) if strided && s.0 != 0 => s.0 as u64,
            _ => elem,
        };
        if stride < elem {
            return Err(at(format!(
                "bufferViews[{view}]: byteStride {stride} is smaller than the {elem}-byte element"
            )));
        }
        let needed = match count {
            0 => Some(0),
            n => (n - 1)
                .checked_mul(stride)
                .and_then(|x| x.checked_add(elem)),
        };
        if needed
            .and_then(|n| n.checked_add(offset))
            .is_none_or(|end| end > v_len)
        {
            return Err(at(format!(
                "count {count} × stride {stride} from byteOffset {offset} exceeds bufferViews[{view}] ({v_len} bytes)"
            )));
        }
        let start = (v_off + offset) as usize;
        let end = (v_off + v_len) as usize;
        Ok(Window {
            bytes: &buffer[start..end],
            stride: stride as usize,
        })
    }

    fn accessor(&self, index: usize, path: &str) -> Result<&'r gltf::json::Accessor, ImportError> {
        self.root.accessors.get(index).ok_or_else(|| {
            self.ctx.accessor(
                path,
                format!(
                    "accessor {index} does not exist ({} accessors)",
                    self.root.accessors.len()
                ),
            )
        })
    }

    fn count(&self, index: usize, count: u64, path: &str) -> Result<u64, ImportError> {
        if count > self.max_elements {
            return Err(self.ctx.accessor(
                path,
                format!(
                    "accessors[{index}]: count {count} exceeds the import limit of {}",
                    self.max_elements
                ),
            ));
        }
        Ok(count)
    }

    /// A vertex attribute as `count × width` floats (width 2, 3 or 4), sparse values applied.
    pub fn floats(
        &self,
        index: usize,
        attr: Attr,
        path: &str,
    ) -> Result<(Vec<f32>, usize), ImportError> {
        let a = self.accessor(index, path)?;
        let here = format!("{path} (accessors[{index}])");
        let (Checked::Valid(ty), Checked::Valid(ct)) = (&a.type_, &a.component_type) else {
            return Err(self.ctx.accessor(&here, "invalid type or componentType"));
        };
        let (ty, ct) = (*ty, ct.0);
        if !attr.allows(ty, ct, a.normalized, self.quantized) {
            return Err(self.ctx.accessor(
                &here,
                format!(
                    "{} of {}{}, expected {}",
                    type_name(ty),
                    if a.normalized { "normalized " } else { "" },
                    component_name(ct),
                    attr.expected(self.quantized)
                ),
            ));
        }
        let count = self.count(index, a.count.0, &here)?;
        let width = components(ty) as usize;
        let csize = component_size(ct);
        let elem = csize * width as u64;
        let n = count as usize;
        let mut out = vec![0f32; n * width];
        if let Some(view) = a.buffer_view {
            let offset = a.byte_offset.map_or(0, |o| o.0);
            if !offset.is_multiple_of(csize) {
                return Err(self.ctx.accessor(
                    &here,
                    format!("byteOffset {offset} is not aligned to its components"),
                ));
            }
            let w = self.window(view.value(), offset, count, elem, true, &here)?;
            for (i, e) in out.chunks_exact_mut(width).enumerate() {
                let base = i * w.stride;
                for (k, x) in e.iter_mut().enumerate() {
                    *x = component(w.bytes, base + k * csize as usize, ct, a.normalized);
                }
            }
        }
        if let Some(sparse) = &a.sparse {
            let sp = format!("{here}.sparse");
            let m = sparse.count.0;
            if m > count {
                return Err(self.ctx.accessor(
                    &sp,
                    format!("count {m} exceeds the accessor's count {count}"),
                ));
            }
            let Checked::Valid(ict) = &sparse.indices.component_type else {
                return Err(self.ctx.accessor(&sp, "invalid indices componentType"));
            };
            let ict = ict.0;
            let iw = self.window(
                sparse.indices.buffer_view.value(),
                sparse.indices.byte_offset.0,
                m,
                component_size(ict),
                false,
                &format!("{sp}.indices"),
            )?;
            let vw = self.window(
                sparse.values.buffer_view.value(),
                sparse.values.byte_offset.0,
                m,
                elem,
                false,
                &format!("{sp}.values"),
            )?;
            for j in 0..m as usize {
                let target = index_value(iw.bytes, j * iw.stride, ict) as usize;
                let Some(e) = out.get_mut(target * width..(target + 1) * width) else {
                    return Err(self.ctx.accessor(
                        format!("{sp}.indices"),
                        format!("index {target} is out of range ({count} elements)"),
                    ));
                };
                for (k, x) in e.iter_mut().enumerate() {
                    *x = component(
                        vw.bytes,
                        j * vw.stride + k * csize as usize,
                        ct,
                        a.normalized,
                    );
                }
            }
        }
        if let Some(bad) = out.iter().position(|x| !x.is_finite()) {
            return Err(self
                .ctx
                .accessor(&here, format!("element {} is not finite", bad / width)));
        }
        Ok((out, width))
    }

    /// Triangle-list or strip indices: SCALAR UNSIGNED_BYTE/SHORT/INT, not normalized, no sparse
    /// substitution beyond what glTF allows (applied like any accessor).
    pub fn indices(&self, index: usize, path: &str) -> Result<Vec<u32>, ImportError> {
        let a = self.accessor(index, path)?;
        let here = format!("{path} (accessors[{index}])");
        let (Checked::Valid(ty), Checked::Valid(ct)) = (&a.type_, &a.component_type) else {
            return Err(self.ctx.accessor(&here, "invalid type or componentType"));
        };
        let ct = ct.0;
        if *ty != Type::Scalar
            || !matches!(
                ct,
                ComponentType::U8 | ComponentType::U16 | ComponentType::U32
            )
            || a.normalized
        {
            return Err(self.ctx.accessor(
                &here,
                format!(
                    "{} of {}{}, expected SCALAR of UNSIGNED_BYTE/UNSIGNED_SHORT/UNSIGNED_INT",
                    type_name(*ty),
                    if a.normalized { "normalized " } else { "" },
                    component_name(ct)
                ),
            ));
        }
        let count = self.count(index, a.count.0, &here)?;
        let size = component_size(ct);
        let mut out = vec![0u32; count as usize];
        if let Some(view) = a.buffer_view {
            let offset = a.byte_offset.map_or(0, |o| o.0);
            let w = self.window(view.value(), offset, count, size, false, &here)?;
            for (i, x) in out.iter_mut().enumerate() {
                *x = index_value(w.bytes, i * w.stride, ct);
            }
        }
        if let Some(sparse) = &a.sparse {
            let sp = format!("{here}.sparse");
            let m = sparse.count.0;
            if m > count {
                return Err(self.ctx.accessor(
                    &sp,
                    format!("count {m} exceeds the accessor's count {count}"),
                ));
            }
            let Checked::Valid(ict) = &sparse.indices.component_type else {
                return Err(self.ctx.accessor(&sp, "invalid indices componentType"));
            };
            let ict = ict.0;
            let iw = self.window(
                sparse.indices.buffer_view.value(),
                sparse.indices.byte_offset.0,
                m,
                component_size(ict),
                false,
                &format!("{sp}.indices"),
            )?;
            let vw = self.window(
                sparse.values.buffer_view.value(),
                sparse.values.byte_offset.0,
                m,
                size,
                false,
                &format!("{sp}.values"),
            )?;
            for j in 0..m as usize {
                let target = index_value(iw.bytes, j * iw.stride, ict) as usize;
                let Some(x) = out.get_mut(target) else {
                    return Err(self.ctx.accessor(
                        format!("{sp}.indices"),
                        format!("index {target} is out of range ({count} elements)"),
                    ));
                };
                *x = index_value(vw.bytes, j * vw.stride, ct);
            }
        }
        Ok(out)
    }

    /// The bytes of a buffer view (for embedded images).
    pub fn view_bytes(&self, view: usize, path: &str) -> Result<&'r [u8], ImportError> {
        let v = self.root.buffer_views.get(view).ok_or_else(|| {
            self.ctx
                .invalid(path, format!("bufferView {view} does not exist"))
        })?;
        let len = v.byte_length.0;
        self.window(view, 0, len.min(1), len.max(1), false, path)
            .map(|w| {
                let n = (len as usize).min(w.bytes.len());
                &w.bytes[..n]
            })
    }
}
