//! The ALI calls of render effects: fog nodes (a group's subtree render state) and the multitexture
//! combination of a material's first two textures (seed G6). Their signatures are in
//! [`crate::ali::ALI_FUNCTIONS`] with the others; the equations are those of [`ermes::FogMode`] and
//! [`ermes::TextureCombine`].

use ermes::{
    ApplyMode, CameraDesc, FogDesc, FogMode, ProjectorDesc, SamplerDesc, SgNodeDesc,
    TextureCombine, TextureFilter, TextureRole, TextureWrap, ViewTextureDesc,
};
use psaltria::Value;

use crate::ali::{AliCall, f, finite, u};
use crate::scene_out;

impl AliCall<'_> {
    /// `ALI_SgFog(node, mode, start, end, density, r, g, b)`.
    pub(crate) fn fog(&mut self, a: &[Value]) -> Result<(), String> {
        let v: Vec<f64> = (2..8).map(|i| f(a, i)).collect();
        finite(&v, "the fog")?;
        let (start, end, density) = (v[0] as f32, v[1] as f32, v[2] as f32);
        let mode = match u(a, 1) {
            0 if end > start => FogMode::Linear { start, end },
            0 => return Err(format!("linear fog needs start < end, got {start}..{end}")),
            1 | 2 if density < 0.0 => {
                return Err(format!("fog density {density} is negative"));
            }
            1 => FogMode::Exp { density },
            2 => FogMode::Exp2 { density },
            m => {
                return Err(format!(
                    "fog mode {m} is not one of UM_SG_FOG_LINEAR..UM_SG_FOG_EXP2"
                ));
            }
        };
        let color = [v[3] as f32, v[4] as f32, v[5] as f32];
        match self.desc(u(a, 0))? {
            SgNodeDesc::Fog(fog) => {
                *fog = FogDesc { mode, color };
                Ok(())
            }
            other => Err(format!(
                "expected a fog node, found a {:?} node",
                other.kind()
            )),
        }
    }

    /// `ALI_SgProjector(node, ex, ey, ez, tx, ty, tz, fov_deg, far, mode)`.
    pub(crate) fn projector(&mut self, a: &[Value]) -> Result<(), String> {
        let v: Vec<f64> = (1..9).map(|i| f(a, i)).collect();
        finite(&v, "the projector")?;
        let (fov, far) = (v[6] as f32, v[7] as f32);
        if !(1.0..=179.0).contains(&fov) {
            return Err(format!(
                "projector field of view {fov} is not within 1..179 degrees"
            ));
        }
        let reaches = far > 0.1;
        if !reaches {
            return Err(format!("projector range {far} must be more than 0.1 m"));
        }
        let mode = ApplyMode::from_index(i64::from(u(a, 9)))
            .ok_or_else(|| format!("apply mode {} is not one of UM_TEXT_F_AM_*", u(a, 9)))?;
        // In the frame of the group the projector is attached to (the caller's cellula group when
        // attached to UM_SG_CELLULA): Specus composes the group's transform.
        let eye = [v[0], v[1], v[2]];
        let target = [v[3], v[4], v[5]];
        if eye == target {
            return Err("the projector's eye and target coincide".into());
        }
        let d = [target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]];
        // Up: +Z, or +Y when projecting straight up or down.
        let up = if d[0].hypot(d[1]) <= 1e-9 * d[2].abs() {
            [0.0, 1.0, 0.0]
        } else {
            [0.0, 0.0, 1.0]
        };
        match self.desc(u(a, 0))? {
            SgNodeDesc::Projector(p) => {
                *p = ProjectorDesc {
                    view: CameraDesc {
                        eye,
                        target,
                        up,
                        fov_y_deg: fov,
                        near: 0.1,
                        far,
                    },
                    apply_mode: mode,
                };
                Ok(())
            }
            other => Err(format!(
                "expected a projector node, found a {:?} node",
                other.kind()
            )),
        }
    }

    /// `ALI_SgViewTexture(node, camera, width, height)`.
    pub(crate) fn view_texture(&mut self, a: &[Value]) -> Result<(), String> {
        let (width, height) = (u(a, 2), u(a, 3));
        if width == 0 || height == 0 || width > 4096 || height > 4096 {
            return Err(format!(
                "view texture size {width}x{height} is not within 1..4096 on each side"
            ));
        }
        let camera = self.node(u(a, 1));
        match self.state.scene.owner(camera) {
            Some(_) => {}
            None => return Err(format!("camera {camera} does not exist")),
        }
        let desc = self.desc(u(a, 0))?;
        let sampler = match desc {
            SgNodeDesc::Texture(t) => t.sampler,
            SgNodeDesc::ViewTexture(v) => v.sampler,
            other => {
                return Err(format!(
                    "expected a texture node, found a {:?} node",
                    other.kind()
                ));
            }
        };
        *desc = SgNodeDesc::ViewTexture(ViewTextureDesc {
            camera,
            width,
            height,
            sampler,
        });
        Ok(())
    }

    /// `ALI_SgTextureSampler(node, wrap, filter, mipmaps)`.
    pub(crate) fn texture_sampler(&mut self, a: &[Value]) -> Result<(), String> {
        let wrap = match u(a, 1) {
            0 => TextureWrap::Repeat,
            1 => TextureWrap::Clamp,
            2 => TextureWrap::Mirror,
            w => {
                return Err(format!(
                    "wrap {w} is not one of UM_SG_WRAP_REPEAT..UM_SG_WRAP_MIRROR"
                ));
            }
        };
        let filter = match u(a, 2) {
            0 => TextureFilter::Nearest,
            1 => TextureFilter::Linear,
            f => {
                return Err(format!(
                    "filter {f} is not UM_SG_FILTER_NEAREST or UM_SG_FILTER_LINEAR"
                ));
            }
        };
        let mipmaps = match u(a, 3) {
            0 => false,
            1 => true,
            m => return Err(format!("mipmaps must be 0 or 1, got {m}")),
        };
        let sampler = SamplerDesc {
            wrap,
            filter,
            mipmaps,
        };
        match self.desc(u(a, 0))? {
            SgNodeDesc::Texture(t) => {
                t.sampler = sampler;
                Ok(())
            }
            SgNodeDesc::ViewTexture(v) => {
                v.sampler = sampler;
                Ok(())
            }
            other => Err(format!(
                "expected a texture node, found a {:?} node",
                other.kind()
            )),
        }
    }

    /// `ALI_SgMaterialVertexColors(node, mode)`.
    pub(crate) fn material_vertex_colors(&mut self, a: &[Value]) -> Result<(), String> {
        let lit = match u(a, 1) {
            0 => false,
            1 => true,
            m => {
                return Err(format!(
                    "mode {m} is not UM_SG_VERTEX_COLORS_UNLIT or UM_SG_VERTEX_COLORS_LIT"
                ));
            }
        };
        match self.desc(u(a, 0))? {
            SgNodeDesc::Material(m) => {
                m.lit_vertex_colors = lit;
                Ok(())
            }
            other => Err(format!(
                "expected a material node, found a {:?} node",
                other.kind()
            )),
        }
    }

    /// `ALI_SgTextureMetallicRoughness(node, metallic, roughness)`.
    pub(crate) fn texture_metallic_roughness(&mut self, a: &[Value]) -> Result<(), String> {
        let (metallic, roughness) = (f(a, 1), f(a, 2));
        finite(&[metallic, roughness], "the metallic and roughness factors")?;
        if !(0.0..=1.0).contains(&metallic) || !(0.0..=1.0).contains(&roughness) {
            return Err(format!(
                "the metallic and roughness factors must be in 0..1, got {metallic} and {roughness}"
            ));
        }
        let role = TextureRole::MetallicRoughness {
            metallic: metallic as f32,
            roughness: roughness as f32,
        };
        self.set_texture_role(u(a, 0), role)
    }

    /// Gives image texture node `node` the role `role`.
    fn set_texture_role(&mut self, node: u32, role: TextureRole) -> Result<(), String> {
        self.image_texture(node)?.role = role;
        Ok(())
    }

    /// The description of image texture node `node` (a view texture or another kind is an error).
    fn image_texture(&mut self, node: u32) -> Result<&mut ermes::TextureDesc, String> {
        match self.desc(node)? {
            SgNodeDesc::Texture(t) => Ok(t),
            other => Err(format!(
                "expected an image texture node, found a {:?} node",
                other.kind()
            )),
        }
    }

    /// `ALI_SgTextureUv(node, set, offset_u, offset_v, rotation, scale_u, scale_v)`.
    pub(crate) fn texture_uv(&mut self, a: &[Value]) -> Result<(), String> {
        let set = u(a, 1);
        if set >= ermes::UV_SETS {
            return Err(format!("UV set {set} is not 0 or 1"));
        }
        let numbers = [f(a, 2), f(a, 3), f(a, 4), f(a, 5), f(a, 6)].map(|x| x as f32);
        finite(&numbers.map(f64::from), "the UV offset, rotation and scale")?;
        let [ou, ov, rotation, su, sv] = numbers;
        let uv = ermes::UvMapping {
            set,
            offset: [ou, ov],
            rotation,
            scale: [su, sv],
        };
        self.image_texture(u(a, 0))?.uv = uv;
        Ok(())
    }

    /// `ALI_SgTextureRole(node, role, strength)`.
    pub(crate) fn texture_role(&mut self, a: &[Value]) -> Result<(), String> {
        let strength = f(a, 2);
        finite(&[strength], "the map's strength")?;
        let s = strength as f32;
        let role = match u(a, 1) {
            0 => TextureRole::Color,
            1 => TextureRole::Normal { scale: s },
            2 => TextureRole::Emissive,
            3 if (0.0..=1.0).contains(&s) => TextureRole::Occlusion { strength: s },
            3 => {
                return Err(format!(
                    "an occlusion map's strength must be in 0..1, got {s}"
                ));
            }
            r => {
                return Err(format!(
                    "role {r} is not one of UM_SG_TEXTURE_COLOR..UM_SG_TEXTURE_OCCLUSION"
                ));
            }
        };
        self.set_texture_role(u(a, 0), role)
    }

    /// `ALI_SgMaterialCombine(node, combine)`.
    pub(crate) fn material_combine(&mut self, a: &[Value]) -> Result<(), String> {
        let combine = TextureCombine::from_index(i64::from(u(a, 1))).ok_or_else(|| {
            format!(
                "texture combination {} is not one of UM_TEXT_F_AM_MODULATE..UM_TEXT_F_AM_DECAL",
                u(a, 1)
            )
        })?;
        scene_out::material(self.desc(u(a, 0))?)?.combine = combine;
        Ok(())
    }
}
