//! Validation of node descriptions, run before a `SetSgNode` touches the scene.

use ermes::{
    CameraDesc, FogDesc, FogMode, LightDesc, MaterialDesc, PrimitivesDesc, SgNodeDesc, TextureDesc,
    Topology, Transform,
};

use super::error::{PrimitivesFault, TextureFault};

/// A description fault, before it is tagged with the message kind and node id.
#[derive(Debug)]
pub(crate) enum DescFault {
    Primitives(PrimitivesFault),
    Texture(TextureFault),
    Other(&'static str),
}

/// Checks a description in full; `Ok` means the renderer can consume it without further checks.
pub(crate) fn validate_desc(desc: &SgNodeDesc) -> Result<(), DescFault> {
    match desc {
        SgNodeDesc::Group { transform } | SgNodeDesc::Mesh { transform } => {
            validate_transform(transform).map_err(DescFault::Other)
        }
        SgNodeDesc::Material(m) => validate_material(m).map_err(DescFault::Other),
        SgNodeDesc::Primitives(p) => validate_primitives(p).map_err(DescFault::Primitives),
        SgNodeDesc::Texture(t) => validate_texture(t).map_err(DescFault::Texture),
        SgNodeDesc::Light(l) => validate_light(l).map_err(DescFault::Other),
        SgNodeDesc::Camera(c) => validate_camera(c).map_err(DescFault::Other),
        SgNodeDesc::Fog(f) => validate_fog(f).map_err(DescFault::Other),
        SgNodeDesc::Projector(p) => validate_camera(&p.view).map_err(DescFault::Other),
        SgNodeDesc::Shadower(s) => validate_shadower(s).map_err(DescFault::Other),
        SgNodeDesc::Lighter(l) => validate_lighter(l).map_err(DescFault::Other),
        SgNodeDesc::ViewTexture(v) => {
            if v.width == 0 || v.height == 0 || v.width > 4096 || v.height > 4096 {
                Err(DescFault::Other(
                    "view texture size must be 1..=4096 on each side",
                ))
            } else {
                Ok(())
            }
        }
    }
}

/// A lighter's order, sample count, bounces, longest edge, sky and environment scale: within range
/// and finite.
pub(crate) fn validate_lighter(l: &ermes::LighterDesc) -> Result<(), &'static str> {
    if !(1..=ermes::MAX_SH_ORDER).contains(&l.order) {
        return Err("lighter order must be 1..=8 bands");
    }
    if !ermes::SH_SAMPLES.contains(&l.samples) {
        return Err("lighter samples must be 16..=65536 per vertex");
    }
    if l.bounces > ermes::MAX_SH_BOUNCES {
        return Err("lighter bounces must be 0..=4");
    }
    if !l.max_edge.is_finite() || l.max_edge < 0.0 {
        return Err("lighter max edge must be finite and not negative");
    }
    let sky = [l.sky, l.horizon, l.ground];
    if sky.iter().any(|c| !finite(c) || c.iter().any(|&c| c < 0.0)) {
        return Err("lighter sky radiance must be finite and not negative");
    }
    if !l.environment_scale.is_finite() || l.environment_scale < 0.0 {
        return Err("lighter environment scale must be finite and not negative");
    }
    Ok(())
}

/// A shadower's map size, biases and filter parameters: finite and within range.
pub(crate) fn validate_shadower(s: &ermes::ShadowerDesc) -> Result<(), &'static str> {
    if !(16..=8192).contains(&s.map_size) {
        return Err("shadower map size must be 16..=8192 texels");
    }
    if !(1..=ermes::MAX_SHADOWERS as u32).contains(&s.cascades) {
        return Err("shadower cascades must be 1..=4");
    }
    if s.warp == ermes::ShadowWarp::Lispsm && s.cascades != 1 {
        return Err("a LiSPSM shadower warps one map: cascades must be 1");
    }
    let b = s.bias;
    if !finite(&[b.depth, b.slope, b.normal]) {
        return Err("shadower bias is not finite");
    }
    if b.depth < 0.0 || b.slope < 0.0 || b.normal < 0.0 {
        return Err("shadower biases must not be negative");
    }
    match s.filter {
        ermes::ShadowFilter::Simple => Ok(()),
        ermes::ShadowFilter::Pcf { radius } if radius <= 8 => Ok(()),
        ermes::ShadowFilter::Pcf { .. } => Err("shadower PCF radius must be 0..=8 texels"),
        ermes::ShadowFilter::Gradient { params, blur } => {
            let p = params;
            if !finite(&[p.clamp, p.scale_bias, p.fuzzy_width, blur.sigma]) {
                return Err("shadower gradient or blur parameter is not finite");
            }
            if p.clamp < 0.0 || p.scale_bias < 0.0 || p.fuzzy_width <= 0.0 {
                return Err("shadower gradient needs clamp >= 0, scale bias >= 0, fuzzy width > 0");
            }
            if blur.taps.is_multiple_of(2) || blur.taps > 31 || blur.sigma <= 0.0 {
                return Err("shadower blur needs an odd tap count 1..=31 and sigma > 0");
            }
            Ok(())
        }
    }
}

fn finite<const N: usize>(v: &[f32; N]) -> bool {
    v.iter().all(|x| x.is_finite())
}

fn validate_transform(t: &Transform) -> Result<(), &'static str> {
    if !t.translation.iter().all(|x| x.is_finite()) {
        return Err("transform translation is not finite");
    }
    if !finite(&t.rotation) {
        return Err("transform rotation is not finite");
    }
    let len2: f32 = t.rotation.iter().map(|x| x * x).sum();
    if len2 < 1e-12 {
        return Err("transform rotation is a zero quaternion");
    }
    if !finite(&t.scale) {
        return Err("transform scale is not finite");
    }
    Ok(())
}

fn validate_material(m: &MaterialDesc) -> Result<(), &'static str> {
    let ok = finite(&m.ambient)
        && finite(&m.diffuse)
        && finite(&m.specular)
        && finite(&m.emissive)
        && m.shininess.is_finite();
    if !ok {
        return Err("material has a non-finite colour or shininess");
    }
    if m.shininess < 0.0 {
        return Err("material shininess is negative");
    }
    Ok(())
}

/// Checks attribute lengths, finiteness and the index list (whole triangles or segments).
pub(crate) fn validate_primitives(p: &PrimitivesDesc) -> Result<(), PrimitivesFault> {
    let n = p.positions.len();
    let lens = [
        ("normals", p.normals.len()),
        ("uvs", p.uvs.len()),
        ("uvs1", p.uvs1.len()),
        ("colors", p.colors.len()),
        ("tangents", p.tangents.len()),
    ];
    for (attribute, len) in lens {
        if len != 0 && len != n {
            return Err(PrimitivesFault::LengthMismatch {
                attribute,
                len,
                expected: n,
            });
        }
    }
    let non_finite = |attribute: &'static str, vertex: usize| {
        Err(PrimitivesFault::NonFinite { attribute, vertex })
    };
    if let Some(v) = p.positions.iter().position(|v| !finite(v)) {
        return non_finite("positions", v);
    }
    if let Some(v) = p.normals.iter().position(|v| !finite(v)) {
        return non_finite("normals", v);
    }
    if let Some(v) = p.uvs.iter().position(|v| !finite(v)) {
        return non_finite("uvs", v);
    }
    if let Some(v) = p.uvs1.iter().position(|v| !finite(v)) {
        return non_finite("uvs1", v);
    }
    if let Some(v) = p.colors.iter().position(|v| !finite(v)) {
        return non_finite("colors", v);
    }
    if let Some(v) = p.tangents.iter().position(|v| !finite(v)) {
        return non_finite("tangents", v);
    }
    // A tangent's w is the bitangent's sign: +1 or -1 (glTF), anything else is no tangent frame.
    if let Some((vertex, t)) = p
        .tangents
        .iter()
        .enumerate()
        .find(|(_, t)| t[3] != 1.0 && t[3] != -1.0)
    {
        return Err(PrimitivesFault::TangentSign { vertex, w: t[3] });
    }
    let count = p.indices.len();
    match p.topology {
        Topology::Triangles if !count.is_multiple_of(3) => {
            return Err(PrimitivesFault::IndexCountNotTriangles { count });
        }
        Topology::Lines if !count.is_multiple_of(2) => {
            return Err(PrimitivesFault::IndexCountNotLines { count });
        }
        _ => {}
    }
    if let Some(at) = p.indices.iter().position(|&i| i as usize >= n) {
        return Err(PrimitivesFault::IndexOutOfRange {
            at,
            index: p.indices[at],
            vertex_count: n,
        });
    }
    Ok(())
}

/// Checks the size and the byte length of an RGBA8 image, and the UVs it samples.
pub(crate) fn validate_texture(t: &TextureDesc) -> Result<(), TextureFault> {
    if t.uv.set >= ermes::UV_SETS {
        return Err(TextureFault::UvSet { set: t.uv.set });
    }
    let uv = &t.uv;
    if !(finite(&uv.offset) && finite(&uv.scale) && uv.rotation.is_finite()) {
        return Err(TextureFault::UvTransformNotFinite);
    }
    if t.width == 0 || t.height == 0 {
        return Err(TextureFault::ZeroSize {
            width: t.width,
            height: t.height,
        });
    }
    let expected = u64::from(t.width) * u64::from(t.height) * 4;
    if t.rgba8.len() as u64 != expected {
        return Err(TextureFault::ByteLength {
            len: t.rgba8.len(),
            width: t.width,
            height: t.height,
            expected,
        });
    }
    Ok(())
}

fn validate_light(l: &LightDesc) -> Result<(), &'static str> {
    match l {
        LightDesc::Ambient { color } => {
            if !finite(color) {
                return Err("light colour is not finite");
            }
        }
        LightDesc::Directional { direction, color } => {
            if !finite(color) || !finite(direction) {
                return Err("light colour or direction is not finite");
            }
            if direction.iter().map(|x| x * x).sum::<f32>() < 1e-12 {
                return Err("directional light has a zero direction");
            }
        }
        LightDesc::Point {
            position,
            color,
            attenuation,
        } => {
            if !position.iter().all(|x| x.is_finite()) || !finite(color) {
                return Err("point light position or colour is not finite");
            }
            validate_attenuation(attenuation)?;
        }
        LightDesc::Spot {
            position,
            direction,
            color,
            cutoff_deg,
            exponent,
            attenuation,
        } => {
            if !position.iter().all(|x| x.is_finite()) || !finite(color) || !finite(direction) {
                return Err("spot light position, direction or colour is not finite");
            }
            if direction.iter().map(|x| x * x).sum::<f32>() < 1e-12 {
                return Err("spot light has a zero direction");
            }
            if !(*cutoff_deg > 0.0 && *cutoff_deg <= 90.0) {
                return Err("spot light cutoff must be in (0, 90] degrees");
            }
            if !(exponent.is_finite() && *exponent >= 0.0) {
                return Err("spot light exponent must be finite and >= 0");
            }
            validate_attenuation(attenuation)?;
        }
    }
    Ok(())
}

fn validate_attenuation(a: &[f32; 3]) -> Result<(), &'static str> {
    if !finite(a) || a.iter().any(|&k| k < 0.0) {
        return Err("light attenuation coefficients must be finite and >= 0");
    }
    if a.iter().sum::<f32>() <= 0.0 {
        return Err("light attenuation coefficients are all zero");
    }
    Ok(())
}

fn validate_fog(f: &FogDesc) -> Result<(), &'static str> {
    if !finite(&f.color) {
        return Err("fog colour is not finite");
    }
    match f.mode {
        FogMode::Linear { start, end } => {
            if !(start.is_finite() && end.is_finite() && end > start) {
                return Err("linear fog needs finite start < end");
            }
        }
        FogMode::Exp { density } | FogMode::Exp2 { density } => {
            if !(density.is_finite() && density >= 0.0) {
                return Err("fog density must be finite and >= 0");
            }
        }
    }
    Ok(())
}

pub(crate) fn validate_camera(c: &CameraDesc) -> Result<(), &'static str> {
    if !c.eye.iter().chain(c.target.iter()).all(|x| x.is_finite()) || !finite(&c.up) {
        return Err("camera eye, target or up is not finite");
    }
    if c.eye == c.target {
        return Err("camera eye and target coincide");
    }
    if !(c.fov_y_deg > 0.0 && c.fov_y_deg < 180.0) {
        return Err("camera fov_y_deg must be in (0, 180)");
    }
    if !(c.near > 0.0 && c.far > c.near && c.far.is_finite()) {
        return Err("camera needs 0 < near < far < inf");
    }
    let d = [
        c.target[0] - c.eye[0],
        c.target[1] - c.eye[1],
        c.target[2] - c.eye[2],
    ];
    let up = c.up.map(f64::from);
    let cross = [
        d[1] * up[2] - d[2] * up[1],
        d[2] * up[0] - d[0] * up[2],
        d[0] * up[1] - d[1] * up[0],
    ];
    let dl = (d.iter().map(|x| x * x).sum::<f64>()).sqrt();
    let ul = (up.iter().map(|x| x * x).sum::<f64>()).sqrt();
    let cl = (cross.iter().map(|x| x * x).sum::<f64>()).sqrt();
    if ul == 0.0 || cl <= 1e-9 * dl * ul {
        return Err("camera up is zero or parallel to the view direction");
    }
    Ok(())
}
