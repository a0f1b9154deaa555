//! glTF materials (metallic-roughness PBR) mapped onto the scene graph's Phong material (seed G9), and
//! the Carmina C function that builds one.
//!
//! The mapping, as far as the scene graph supports it:
//! - diffuse = `baseColorFactor` (RGB and opacity); ambient = its RGB (so the ambient light tints it);
//! - `baseColorTexture` → a texture node (apply mode Modulate: `C = Tex * Ill`, which is glTF's
//!   `baseColorFactor * texture * lighting`), its image from the catalogue; its `texCoord` picks the
//!   UV set stored with the mesh;
//! - specular and shininess from the factors: `specular = (1 - roughness)² · (0.04 + 0.46 · metallic)`
//!   (grey), `shininess = 2 / α² - 2` with `α = max(roughness², 0.03)`, clamped to 1..512. Metallic does
//!   not darken the diffuse colour: without environment lighting a metal would render black;
//! - emissive = `emissiveFactor · emissiveStrength` (KHR_materials_emissive_strength), times
//!   `emissiveTexture` per texel;
//! - `normalTexture` (with its scale) and `occlusionTexture` (with its strength) become texture nodes
//!   with those roles (`ALI_SgTextureRole`); Specus shades with the normal map in the frame of
//!   MikkTSpace tangents and darkens the ambient term by the occlusion;
//! - `metallicRoughnessTexture` becomes a texture node made the material's metallic-roughness map
//!   with the two factors (`ALI_SgTextureMetallicRoughness`): Specus applies the specular formula
//!   above per fragment to the factors times the texel (roughness green, metalness blue);
//! - `alphaMode` OPAQUE / MASK (with `alphaCutoff`, default 0.5) / BLEND (drawn opaque by Specus for
//!   now); KHR_materials_unlit: no diffuse or ambient, emissive = base colour, vertex colours on.
//!
//! The base colour texture's `KHR_texture_transform` (offset, rotation, scale, texCoord) is applied to
//! the primitive's UVs at import ([`UvTransform`]): a material has one texture, so that is exact.
//!
//! The surface maps sample the same UVs (a mesh keeps one set): a map whose own UV set or
//! `KHR_texture_transform` differs from the base colour texture's is noted. Dropped: samplers (Specus
//! samples with repeat and trilinear filtering). `doubleSided` needs nothing: Specus draws both sides.

use gltf::json::Root;
use gltf::json::material::AlphaMode;
use gltf::json::validation::Checked;

use super::carmina::{f32_lit, text_comment};
use super::error::{Ctx, ImportError};

/// How alpha is used.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Alpha {
    Opaque,
    Mask(f32),
    Blend,
}

/// A material as the scene graph will get it.
#[derive(Debug, Clone, PartialEq)]
pub struct MaterialSpec {
    /// The glTF index (`None`: the default material of primitives without one).
    pub index: Option<usize>,
    pub name: String,
    pub ambient: [f32; 3],
    pub diffuse: [f32; 4],
    pub specular: [f32; 3],
    pub shininess: f32,
    pub emissive: [f32; 3],
    pub alpha: Alpha,
    /// The base colour image (catalogue index) and the UV set it uses.
    pub texture: Option<(usize, u32)>,
    /// The base colour texture's `KHR_texture_transform`, applied to the UV set at import.
    pub uv_transform: Option<UvTransform>,
    /// The normal, emissive, occlusion and metallic-roughness maps (catalogue index each), sampled with the base colour
    /// texture's UV set.
    pub maps: Vec<SurfaceMap>,
    /// The UV set of the first map, used when there is no base colour texture.
    pub map_tex_coord: u32,
    pub unlit: bool,
}

/// A texture that is not a colour layer: what it does, and its image in the catalogue.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceMap {
    pub image: usize,
    pub kind: MapKind,
}

/// A surface map's kind and parameter (`ALI_SgTextureRole`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MapKind {
    /// glTF `normalTexture` with its `scale`.
    Normal(f32),
    /// `emissiveTexture`.
    Emissive,
    /// `occlusionTexture` with its `strength`.
    Occlusion(f32),
    /// `pbrMetallicRoughness.metallicRoughnessTexture` with the metallic and roughness factors.
    MetallicRoughness(f32, f32),
}

impl MapKind {
    /// The ALI call that gives texture node `t` this role.
    fn ali(self) -> String {
        let role = |name: &str, strength: f32| {
            format!("ALI_SgTextureRole(t, {name}, {})", f32_lit(strength))
        };
        match self {
            MapKind::Normal(s) => role("UM_SG_TEXTURE_NORMAL", s),
            MapKind::Emissive => role("UM_SG_TEXTURE_EMISSIVE", 0.0),
            MapKind::Occlusion(s) => role("UM_SG_TEXTURE_OCCLUSION", s),
            MapKind::MetallicRoughness(m, r) => format!(
                "ALI_SgTextureMetallicRoughness(t, {}, {})",
                f32_lit(m),
                f32_lit(r)
            ),
        }
    }
}

/// A `KHR_texture_transform`: UVs scaled, then rotated `rotation` radians counter-clockwise (in
/// UV space, whose v points down the image), then offset. The extension's example (`offset [0, 1]`,
/// `rotation π/2`, `scale 0.5`: the lower-left quadrant, turned) fixes the rotation's sense.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UvTransform {
    pub offset: [f32; 2],
    pub rotation: f32,
    pub scale: [f32; 2],
}

impl UvTransform {
    /// The transformed UV of `uv`.
    pub fn apply(&self, uv: [f32; 2]) -> [f32; 2] {
        let (sin, cos) = self.rotation.sin_cos();
        let (u, v) = (uv[0] * self.scale[0], uv[1] * self.scale[1]);
        [
            cos * u + sin * v + self.offset[0],
            -sin * u + cos * v + self.offset[1],
        ]
    }
}

/// A `KHR_texture_transform` given as raw JSON (the normal and occlusion textures' extensions, which
/// the glTF crate keeps unparsed): `None` when absent or not an object.
fn raw_uv_transform(value: Option<&gltf::json::Value>) -> Option<UvTransform> {
    let t = value?.as_object()?;
    let pair = |key: &str, default: f32| -> [f32; 2] {
        let v = t.get(key).and_then(|v| v.as_array());
        let at = |i: usize| {
            v.and_then(|v| v.get(i))
                .and_then(|x| x.as_f64())
                .map_or(default, |x| x as f32)
        };
        [at(0), at(1)]
    };
    let rotation = t
        .get("rotation")
        .and_then(|x| x.as_f64())
        .map_or(0.0, |x| x as f32);
    Some(UvTransform {
        offset: pair("offset", 0.0),
        rotation,
        scale: pair("scale", 1.0),
    })
}

impl MaterialSpec {
    /// glTF's default material: white, metallic 1, roughness 1.
    pub fn default_material() -> MaterialSpec {
        MaterialSpec {
            index: None,
            name: "default".into(),
            ambient: [1.0; 3],
            diffuse: [1.0; 4],
            specular: [0.0; 3],
            shininess: 1.0,
            emissive: [0.0; 3],
            alpha: Alpha::Opaque,
            texture: None,
            uv_transform: None,
            maps: Vec::new(),
            map_tex_coord: 0,
            unlit: false,
        }
    }

    /// The UV set the mesh must carry for this material.
    pub fn tex_coord(&self) -> u32 {
        self.texture.map_or(self.map_tex_coord, |(_, set)| set)
    }

    /// Whether it samples any image (a colour texture or a surface map).
    pub fn textured(&self) -> bool {
        self.texture.is_some() || !self.maps.is_empty()
    }

    /// A Carmina C function `u32 NAME()` that creates, initialises and returns this material's node,
    /// with its texture nodes attached: the base colour, then the surface maps. `image_constant`
    /// names a catalogue image's tabula.
    pub fn carmina(&self, fn_name: &str, image_constant: &dyn Fn(usize) -> String) -> String {
        let c3 = |c: [f32; 3], a: f32| {
            format!(
                "{}, {}, {}, {}",
                f32_lit(c[0]),
                f32_lit(c[1]),
                f32_lit(c[2]),
                f32_lit(a)
            )
        };
        let d = self.diffuse;
        let index = self
            .index
            .map_or("the glTF default material".to_string(), |i| {
                format!("glTF material {i}")
            });
        let mut s = format!(
            "/* {index} {} */\nu32 {fn_name}()\n{{\n    u32 m, t;\n    m = ALI_SgCreateNode(UM_SG_MATERIAL);\n",
            text_comment(&self.name)
        );
        s += &format!(
            "    ALI_SgMaterialColor(m, UM_SG_AMBIENT, {});\n",
            c3(self.ambient, 1.0)
        );
        s += &format!(
            "    ALI_SgMaterialColor(m, UM_SG_DIFFUSE, {});\n",
            c3([d[0], d[1], d[2]], d[3])
        );
        s += &format!(
            "    ALI_SgMaterialColor(m, UM_SG_SPECULAR, {});\n",
            c3(self.specular, 1.0)
        );
        s += &format!(
            "    ALI_SgMaterialColor(m, UM_SG_EMISSIVE, {});\n",
            c3(self.emissive, 1.0)
        );
        s += &format!(
            "    ALI_SgMaterialShininess(m, {});\n    ALI_SgMaterialApplyMode(m, UM_TEXT_F_AM_MODULATE);\n",
            f32_lit(self.shininess)
        );
        match self.alpha {
            Alpha::Opaque => {}
            Alpha::Mask(cutoff) => {
                s += &format!(
                    "    ALI_SgMaterialAlpha(m, UM_SG_ALPHA_MASK, {});\n",
                    f32_lit(cutoff)
                )
            }
            Alpha::Blend => s += "    ALI_SgMaterialAlpha(m, UM_SG_ALPHA_BLEND, 0.0);\n",
        }
        if !self.unlit {
            // Vertex colours, where a mesh has them, multiply the lit colour (glTF COLOR_0).
            s += "    ALI_SgMaterialVertexColors(m, UM_SG_VERTEX_COLORS_LIT);\n";
        }
        s += "    ALI_SgInitialize(m);\n";
        if let Some((image, _)) = self.texture {
            s += &format!(
                "    t = ALI_SgCreateNode(UM_SG_TEXTURE);\n    ALI_SgTextureFromTabula(t, {});\n    ALI_SgInitialize(t);\n    ALI_SgAttach(t, m);\n",
                image_constant(image)
            );
        }
        for map in &self.maps {
            s += &format!(
                "    t = ALI_SgCreateNode(UM_SG_TEXTURE);\n    ALI_SgTextureFromTabula(t, {});\n    {};\n    ALI_SgInitialize(t);\n    ALI_SgAttach(t, m);\n",
                image_constant(map.image),
                map.kind.ali()
            );
        }
        s += "    return m;\n}\n";
        s
    }
}

fn finite3(ctx: &Ctx, path: &str, v: [f32; 3]) -> Result<[f32; 3], ImportError> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(v)
    } else {
        Err(ctx.invalid(path, format!("{v:?} is not finite")))
    }
}

/// Loads the image of texture `texture` (the JSON path of the reference given for errors) into the
/// catalogue; its index there and its mean linear colour.
pub(crate) type ImageLoader<'l> =
    dyn FnMut(usize, &str) -> Result<(usize, [f32; 4]), ImportError> + 'l;

/// The material `index` of the model, its images loaded through `load_texture`.
pub(crate) fn material(
    ctx: &Ctx,
    root: &Root,
    index: usize,
    load_texture: &mut ImageLoader<'_>,
    notes: &mut Vec<String>,
) -> Result<MaterialSpec, ImportError> {
    let path = format!("materials[{index}]");
    let m = root
        .materials
        .get(index)
        .ok_or_else(|| ctx.invalid(&path, "does not exist"))?;
    let pbr = &m.pbr_metallic_roughness;
    let base = pbr.base_color_factor.0;
    if !base.iter().all(|x| x.is_finite()) {
        return Err(ctx.invalid(
            format!("{path}.pbrMetallicRoughness.baseColorFactor"),
            "is not finite",
        ));
    }
    let base = base.map(|x| x.clamp(0.0, 1.0));
    let metallic = pbr.metallic_factor.0;
    let roughness = pbr.roughness_factor.0;
    if !(metallic.is_finite() && roughness.is_finite()) {
        return Err(ctx.invalid(
            format!("{path}.pbrMetallicRoughness"),
            "metallicFactor or roughnessFactor is not finite",
        ));
    }
    let (metallic, roughness) = (metallic.clamp(0.0, 1.0), roughness.clamp(0.0, 1.0));
    let spec = (1.0 - roughness).powi(2) * (0.04 + 0.46 * metallic);
    let alpha_r = (roughness * roughness).max(0.03);
    let shininess = (2.0 / (alpha_r * alpha_r) - 2.0).clamp(1.0, 512.0);

    let mut uv_transform = None;
    let texture = match &pbr.base_color_texture {
        Some(info) => {
            let tpath = format!("{path}.pbrMetallicRoughness.baseColorTexture");
            let mut set = info.tex_coord;
            if let Some(t) = info
                .extensions
                .as_ref()
                .and_then(|e| e.texture_transform.as_ref())
            {
                let t = UvTransform {
                    offset: t.offset.0,
                    rotation: t.rotation.0,
                    scale: t.scale.0,
                };
                let numbers = [t.offset[0], t.offset[1], t.rotation, t.scale[0], t.scale[1]];
                if !numbers.iter().all(|x| x.is_finite()) {
                    return Err(ctx.invalid(
                        format!("{tpath}.extensions.KHR_texture_transform"),
                        "has a value that is not finite",
                    ));
                }
                uv_transform = Some(t);
                set = info
                    .extensions
                    .as_ref()
                    .and_then(|e| e.texture_transform.as_ref())
                    .and_then(|t| t.tex_coord)
                    .unwrap_or(set);
            }
            Some((load_texture(info.index.value(), &tpath)?.0, set))
        }
        None => None,
    };
    let emissive = finite3(ctx, &format!("{path}.emissiveFactor"), m.emissive_factor.0)?;
    let strength = m
        .extensions
        .as_ref()
        .and_then(|e| e.emissive_strength.as_ref())
        .map_or(1.0, |s| s.emissive_strength.0);
    if !strength.is_finite() {
        return Err(ctx.invalid(
            format!("{path}.extensions.KHR_materials_emissive_strength"),
            "is not finite",
        ));
    }
    // The surface maps, sampled with the base colour's UV set (the mesh keeps one).
    let mut maps = Vec::new();
    let mut map_sets = Vec::new();
    // Each map's own KHR_texture_transform (None: none), in the order of `map_sets`.
    let mut map_transforms: Vec<Option<UvTransform>> = Vec::new();
    let info_transform = |info: &gltf::json::texture::Info| {
        info.extensions
            .as_ref()
            .and_then(|e| e.texture_transform.as_ref())
            .map(|t| UvTransform {
                offset: t.offset.0,
                rotation: t.rotation.0,
                scale: t.scale.0,
            })
    };
    if let Some(info) = &m.normal_texture {
        let mpath = format!("{path}.normalTexture");
        if !info.scale.is_finite() {
            return Err(ctx.invalid(format!("{mpath}.scale"), "is not finite"));
        }
        let (image, _) = load_texture(info.index.value(), &mpath)?;
        maps.push(SurfaceMap {
            image,
            kind: MapKind::Normal(info.scale),
        });
        map_sets.push((mpath, info.tex_coord));
        map_transforms.push(
            info.extensions
                .as_ref()
                .and_then(|e| raw_uv_transform(e.others.get("KHR_texture_transform"))),
        );
    }
    if let Some(info) = &m.occlusion_texture {
        let mpath = format!("{path}.occlusionTexture");
        let strength = info.strength.0;
        if !(strength.is_finite() && (0.0..=1.0).contains(&strength)) {
            return Err(ctx.invalid(
                format!("{mpath}.strength"),
                format!("{strength} is not in 0..1"),
            ));
        }
        let (image, _) = load_texture(info.index.value(), &mpath)?;
        maps.push(SurfaceMap {
            image,
            kind: MapKind::Occlusion(strength),
        });
        map_sets.push((mpath, info.tex_coord));
        map_transforms.push(
            info.extensions
                .as_ref()
                .and_then(|e| raw_uv_transform(e.others.get("KHR_texture_transform"))),
        );
    }
    if let Some(info) = &pbr.metallic_roughness_texture {
        let mpath = format!("{path}.pbrMetallicRoughness.metallicRoughnessTexture");
        let (image, _) = load_texture(info.index.value(), &mpath)?;
        maps.push(SurfaceMap {
            image,
            kind: MapKind::MetallicRoughness(metallic, roughness),
        });
        map_sets.push((mpath, info.tex_coord));
        map_transforms.push(info_transform(info));
    }
    if let Some(info) = &m.emissive_texture {
        let mpath = format!("{path}.emissiveTexture");
        let (image, _) = load_texture(info.index.value(), &mpath)?;
        maps.push(SurfaceMap {
            image,
            kind: MapKind::Emissive,
        });
        map_sets.push((mpath, info.tex_coord));
        map_transforms.push(info_transform(info));
    }
    let set = texture
        .map(|(_, s)| s)
        .or(map_sets.first().map(|(_, s)| *s));
    for ((mpath, s), own) in map_sets.iter().zip(&map_transforms) {
        if Some(*s) != set {
            notes.push(format!(
                "{mpath}: uses TEXCOORD_{s}; drawn with TEXCOORD_{} (a mesh keeps one UV set)",
                set.unwrap_or(0)
            ));
        }
        // The maps sample the mesh's UVs, which carry the base colour texture's transform.
        if *own != uv_transform {
            notes.push(format!(
                "{mpath}: its KHR_texture_transform ({}) is not the base colour texture's ({}); drawn with the base colour's",
                own.map_or("none".into(), |t| format!("{t:?}")),
                uv_transform.map_or("none".into(), |t| format!("{t:?}"))
            ));
        }
    }
    let emissive = emissive.map(|e| (e * strength).clamp(0.0, 1000.0));
    let alpha = match m.alpha_mode {
        Checked::Valid(AlphaMode::Opaque) => Alpha::Opaque,
        Checked::Valid(AlphaMode::Mask) => {
            let cutoff = m.alpha_cutoff.map_or(0.5, |c| c.0);
            if !(cutoff.is_finite() && cutoff >= 0.0) {
                return Err(ctx.invalid(
                    format!("{path}.alphaCutoff"),
                    format!("{cutoff} is not >= 0"),
                ));
            }
            Alpha::Mask(cutoff.min(1.0))
        }
        Checked::Valid(AlphaMode::Blend) => Alpha::Blend,
        Checked::Invalid => return Err(ctx.invalid(format!("{path}.alphaMode"), "invalid")),
    };
    let unlit = m.extensions.as_ref().is_some_and(|e| e.unlit.is_some());
    let rgb = [base[0], base[1], base[2]];
    Ok(MaterialSpec {
        index: Some(index),
        name: m.name.clone().unwrap_or_default(),
        ambient: if unlit { [0.0; 3] } else { rgb },
        diffuse: if unlit {
            [0.0, 0.0, 0.0, base[3]]
        } else {
            base
        },
        specular: if unlit { [0.0; 3] } else { [spec; 3] },
        shininess,
        emissive: if unlit { rgb } else { emissive },
        alpha,
        texture,
        uv_transform,
        maps,
        map_tex_coord: set.unwrap_or(0),
        unlit,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_generated_function_sets_every_colour_and_the_alpha_mode() {
        let mut m = MaterialSpec::default_material();
        m.alpha = Alpha::Mask(0.25);
        m.texture = Some((0, 0));
        let src = m.carmina("material_d", &|i| format!("UM_TAB_images_img_0{i}"));
        assert!(src.contains("u32 material_d()"), "{src}");
        assert!(
            src.contains("ALI_SgMaterialAlpha(m, UM_SG_ALPHA_MASK, 0.25);"),
            "{src}"
        );
        assert!(
            src.contains("ALI_SgTextureFromTabula(t, UM_TAB_images_img_00);"),
            "{src}"
        );
        assert!(src.contains("UM_SG_DIFFUSE, 1.0, 1.0, 1.0, 1.0"), "{src}");
        let plain = MaterialSpec::default_material().carmina("material_d", &|_| unreachable!());
        assert!(
            !plain.contains("ALI_SgMaterialAlpha") && !plain.contains("TEXTURE"),
            "{plain}"
        );
    }
}
