//! glTF materials (metallic-roughness PBR) mapped onto the scene graph's Phong material (seed G9), and
//! the Carmina C function that builds one.
//!
//! The mapping, as far as the scene graph supports it:
//! - diffuse = `baseColorFactor` (RGB and opacity); ambient = its RGB (so the ambient light tints it);
//! - `baseColorTexture` → a texture node (apply mode Modulate: `C = Tex * Ill`, which is glTF's
//!   `baseColorFactor * texture * lighting`), its image from the catalogue;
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
//! Every texture keeps its own `texCoord` and `KHR_texture_transform` (offset, rotation, scale, and
//! the extension's `texCoord` override): its texture node samples that UV set through that transform
//! (`ALI_SgTextureUv`, applied per fragment by Specus, [`TexCoordRef`]). A mesh carries two UV sets:
//! the material's distinct glTF sets in ascending order become sets 0 and 1 of its primitives
//! ([`MaterialSpec::uv_sets`]); a third is noted and drawn with the first. Dropped: samplers (Specus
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
    /// The base colour image (catalogue index) and the UVs it samples.
    pub texture: Option<(usize, TexCoordRef)>,
    /// The normal, emissive, occlusion and metallic-roughness maps (catalogue index each).
    pub maps: Vec<SurfaceMap>,
    pub unlit: bool,
}

/// The UV sets a mesh carries (Specus's `ermes::UV_SETS`).
pub const UV_SETS: usize = 2;

/// The UVs a texture reference samples: the glTF `TEXCOORD_<set>` and its `KHR_texture_transform`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TexCoordRef {
    pub set: u32,
    pub transform: Option<UvTransform>,
}

/// A texture that is not a colour layer: what it does, its image in the catalogue and its UVs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SurfaceMap {
    pub image: usize,
    pub kind: MapKind,
    pub uv: TexCoordRef,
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
    /// No transform: offset 0, rotation 0, scale 1.
    pub const IDENTITY: UvTransform = UvTransform {
        offset: [0.0; 2],
        rotation: 0.0,
        scale: [1.0; 2],
    };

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

/// A `KHR_texture_transform` as JSON (the glTF crate parses it for some texture references and keeps
/// it raw for the normal and occlusion textures): its transform and its `texCoord` override, checked
/// finite. `None` when absent.
fn uv_transform_json(
    ctx: &Ctx,
    path: &str,
    value: Option<&gltf::json::Value>,
) -> Result<Option<(UvTransform, Option<u32>)>, ImportError> {
    let Some(value) = value else {
        return Ok(None);
    };
    let path = format!("{path}.extensions.KHR_texture_transform");
    let t = value
        .as_object()
        .ok_or_else(|| ctx.invalid(&path, "is not an object"))?;
    let number = |key: &str, v: &gltf::json::Value| {
        v.as_f64()
            .map(|x| x as f32)
            .filter(|x| x.is_finite())
            .ok_or_else(|| ctx.invalid(format!("{path}.{key}"), "is not a finite number"))
    };
    let pair = |key: &str, default: f32| -> Result<[f32; 2], ImportError> {
        match t.get(key) {
            None => Ok([default; 2]),
            Some(v) => match v.as_array().map(Vec::as_slice) {
                Some([a, b]) => Ok([number(key, a)?, number(key, b)?]),
                _ => Err(ctx.invalid(format!("{path}.{key}"), "is not two numbers")),
            },
        }
    };
    let rotation = t
        .get("rotation")
        .map_or(Ok(0.0), |v| number("rotation", v))?;
    let set = match t.get("texCoord") {
        None => None,
        Some(v) => Some(
            v.as_u64()
                .and_then(|x| u32::try_from(x).ok())
                .ok_or_else(|| ctx.invalid(format!("{path}.texCoord"), "is not a set index"))?,
        ),
    };
    let transform = UvTransform {
        offset: pair("offset", 0.0)?,
        rotation,
        scale: pair("scale", 1.0)?,
    };
    Ok(Some((transform, set)))
}

/// The UVs texture reference `path` samples: its `texCoord`, and its `KHR_texture_transform`
/// (given as JSON), whose own `texCoord` overrides it.
fn tex_coord_ref(
    ctx: &Ctx,
    path: &str,
    tex_coord: u32,
    transform: Option<&gltf::json::Value>,
) -> Result<TexCoordRef, ImportError> {
    Ok(match uv_transform_json(ctx, path, transform)? {
        Some((t, set)) => TexCoordRef {
            set: set.unwrap_or(tex_coord),
            transform: Some(t),
        },
        None => TexCoordRef {
            set: tex_coord,
            transform: None,
        },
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
            maps: Vec::new(),
            unlit: false,
        }
    }

    /// The UVs of each texture reference: the base colour's, then the maps'.
    fn tex_coord_refs(&self) -> impl Iterator<Item = TexCoordRef> + '_ {
        self.texture
            .iter()
            .map(|(_, uv)| *uv)
            .chain(self.maps.iter().map(|m| m.uv))
    }

    /// The glTF UV sets the mesh carries for this material, in ascending order: at most two (the
    /// primitives' sets 0 and 1, [`ermes::UvMapping::set`]).
    /// Without textures, TEXCOORD_0 (a model's UVs are kept for what may texture it).
    pub fn uv_sets(&self) -> Vec<u32> {
        let mut sets = self.sampled_sets();
        if sets.is_empty() {
            sets.push(0);
        }
        sets.truncate(UV_SETS);
        sets
    }

    /// Every glTF UV set its textures sample, in ascending order.
    fn sampled_sets(&self) -> Vec<u32> {
        let mut sets: Vec<u32> = self.tex_coord_refs().map(|r| r.set).collect();
        sets.sort_unstable();
        sets.dedup();
        sets
    }

    /// The primitives' UV set (0 or 1) that holds glTF set `set`; a set beyond the two kept is
    /// drawn with the first.
    fn slot_of(&self, set: u32) -> u32 {
        self.uv_sets()
            .iter()
            .position(|&s| s == set)
            .map_or(0, |i| i as u32)
    }

    /// The `ALI_SgTextureUv` call for texture node `t` sampling `uv`, when it is not the default.
    fn uv_call(&self, uv: &TexCoordRef) -> String {
        let slot = self.slot_of(uv.set);
        let t = uv.transform.unwrap_or(UvTransform::IDENTITY);
        if slot == 0 && t == UvTransform::IDENTITY {
            return String::new();
        }
        format!(
            "    ALI_SgTextureUv(t, {slot}, {}, {}, {}, {}, {});\n",
            f32_lit(t.offset[0]),
            f32_lit(t.offset[1]),
            f32_lit(t.rotation),
            f32_lit(t.scale[0]),
            f32_lit(t.scale[1])
        )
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
        if let Some((image, uv)) = &self.texture {
            s += &format!(
                "    t = ALI_SgCreateNode(UM_SG_TEXTURE);\n    ALI_SgTextureFromTabula(t, {});\n{}    ALI_SgInitialize(t);\n    ALI_SgAttach(t, m);\n",
                image_constant(*image),
                self.uv_call(uv)
            );
        }
        for map in &self.maps {
            s += &format!(
                "    t = ALI_SgCreateNode(UM_SG_TEXTURE);\n    ALI_SgTextureFromTabula(t, {});\n    {};\n{}    ALI_SgInitialize(t);\n    ALI_SgAttach(t, m);\n",
                image_constant(map.image),
                map.kind.ali(),
                self.uv_call(&map.uv)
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

    // Each texture reference with its own UVs (the glTF crate parses the transform of some kinds
    // of reference and keeps it raw for others).
    let parsed = |mpath: &str,
                  tex_coord: u32,
                  t: Option<&gltf::json::extensions::texture::TextureTransform>|
     -> Result<TexCoordRef, ImportError> {
        let Some(t) = t else {
            return Ok(TexCoordRef {
                set: tex_coord,
                transform: None,
            });
        };
        let transform = UvTransform {
            offset: t.offset.0,
            rotation: t.rotation.0,
            scale: t.scale.0,
        };
        let numbers = [t.offset.0, t.scale.0, [t.rotation.0; 2]];
        if !numbers.iter().flatten().all(|x| x.is_finite()) {
            return Err(ctx.invalid(
                format!("{mpath}.extensions.KHR_texture_transform"),
                "has a value that is not finite",
            ));
        }
        Ok(TexCoordRef {
            set: t.tex_coord.unwrap_or(tex_coord),
            transform: Some(transform),
        })
    };
    let texture = match &pbr.base_color_texture {
        Some(info) => {
            let tpath = format!("{path}.pbrMetallicRoughness.baseColorTexture");
            let transform = info
                .extensions
                .as_ref()
                .and_then(|e| e.texture_transform.as_ref());
            let uv = parsed(&tpath, info.tex_coord, transform)?;
            Some((load_texture(info.index.value(), &tpath)?.0, uv))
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
    let mut maps = Vec::new();
    if let Some(info) = &m.normal_texture {
        let mpath = format!("{path}.normalTexture");
        if !info.scale.is_finite() {
            return Err(ctx.invalid(format!("{mpath}.scale"), "is not finite"));
        }
        let raw = info
            .extensions
            .as_ref()
            .and_then(|e| e.others.get("KHR_texture_transform"));
        let uv = tex_coord_ref(ctx, &mpath, info.tex_coord, raw)?;
        let (image, _) = load_texture(info.index.value(), &mpath)?;
        maps.push(SurfaceMap {
            image,
            kind: MapKind::Normal(info.scale),
            uv,
        });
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
        let raw = info
            .extensions
            .as_ref()
            .and_then(|e| e.others.get("KHR_texture_transform"));
        let uv = tex_coord_ref(ctx, &mpath, info.tex_coord, raw)?;
        let (image, _) = load_texture(info.index.value(), &mpath)?;
        maps.push(SurfaceMap {
            image,
            kind: MapKind::Occlusion(strength),
            uv,
        });
    }
    let info_uv = |info: &gltf::json::texture::Info, mpath: &str| {
        let transform = info
            .extensions
            .as_ref()
            .and_then(|e| e.texture_transform.as_ref());
        parsed(mpath, info.tex_coord, transform)
    };
    if let Some(info) = &pbr.metallic_roughness_texture {
        let mpath = format!("{path}.pbrMetallicRoughness.metallicRoughnessTexture");
        let uv = info_uv(info, &mpath)?;
        let (image, _) = load_texture(info.index.value(), &mpath)?;
        maps.push(SurfaceMap {
            image,
            kind: MapKind::MetallicRoughness(metallic, roughness),
            uv,
        });
    }
    if let Some(info) = &m.emissive_texture {
        let mpath = format!("{path}.emissiveTexture");
        let uv = info_uv(info, &mpath)?;
        let (image, _) = load_texture(info.index.value(), &mpath)?;
        maps.push(SurfaceMap {
            image,
            kind: MapKind::Emissive,
            uv,
        });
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
    let spec = MaterialSpec {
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
        maps,
        unlit,
    };
    // A mesh keeps two UV sets: the references to a third are drawn with the first.
    let sets = spec.sampled_sets();
    if sets.len() > UV_SETS {
        let names = |sets: &[u32]| {
            sets.iter()
                .map(|s| format!("TEXCOORD_{s}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        notes.push(format!(
            "{path}: samples {}; a mesh keeps two UV sets, so {} drawn with TEXCOORD_{}",
            names(&sets),
            names(&sets[UV_SETS..]),
            sets[0]
        ));
    }
    Ok(spec)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_generated_function_sets_every_colour_and_the_alpha_mode() {
        let mut m = MaterialSpec::default_material();
        m.alpha = Alpha::Mask(0.25);
        m.texture = Some((0, TexCoordRef::default()));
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
        assert!(
            !src.contains("ALI_SgTextureUv"),
            "default UVs: no call\n{src}"
        );
    }

    #[test]
    fn each_texture_samples_its_own_set_and_transform() {
        let mut m = MaterialSpec::default_material();
        let turned = UvTransform {
            offset: [0.5, 0.0],
            rotation: 1.5,
            scale: [2.0, 3.0],
        };
        // glTF sets 2 and 5 become the mesh's sets 0 and 1.
        m.texture = Some((
            0,
            TexCoordRef {
                set: 2,
                transform: None,
            },
        ));
        m.maps.push(SurfaceMap {
            image: 1,
            kind: MapKind::Normal(1.0),
            uv: TexCoordRef {
                set: 5,
                transform: Some(turned),
            },
        });
        m.maps.push(SurfaceMap {
            image: 2,
            kind: MapKind::Emissive,
            uv: TexCoordRef {
                set: 2,
                transform: Some(UvTransform::IDENTITY),
            },
        });
        assert_eq!(m.uv_sets(), vec![2, 5]);
        let src = m.carmina("material_u", &|i| format!("IMG{i}"));
        let calls: Vec<&str> = src
            .lines()
            .filter(|l| l.contains("ALI_SgTextureUv"))
            .map(str::trim)
            .collect();
        assert_eq!(
            calls,
            ["ALI_SgTextureUv(t, 1, 0.5, 0.0, 1.5, 2.0, 3.0);"],
            "{src}"
        );
        // The call is the normal map's, before its node is initialised.
        let map = src.find("IMG1").expect("the normal map");
        let call = src.find("ALI_SgTextureUv").expect("the call");
        let init = map + src[map..].find("ALI_SgInitialize(t)").expect("initialised");
        assert!(map < call && call < init, "{src}");
        // A third set is drawn with the first.
        m.maps[0].uv.set = 7;
        m.texture = Some((
            0,
            TexCoordRef {
                set: 0,
                transform: None,
            },
        ));
        assert_eq!(m.uv_sets(), vec![0, 2]);
        assert_eq!(m.slot_of(7), 0);
    }
}
