//! A deterministic content hash of the scene (FNV-1a 64), for replay tests.
//!
//! The hash covers every live node in id order: kind, lifecycle state, parent, children in attach
//! order and the full description (floats by bit pattern). Generation counters are left out, so the
//! hash is a function of the scene's content: equal message sequences give equal hashes, and any
//! accepted change to a description changes it.

use ermes::{AlphaMode, FogMode, LightDesc, NodeId, SgNodeDesc, TextureCombine, Transform};

use super::graph::SceneGraph;

/// FNV-1a, 64-bit.
#[derive(Debug, Clone, Copy)]
pub struct Fnv1a(u64);

impl Default for Fnv1a {
    fn default() -> Self {
        Fnv1a(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv1a {
    /// A hasher from another offset basis (a second, independent pass over the same stream).
    pub fn with_basis(basis: u64) -> Fnv1a {
        Fnv1a(basis)
    }
    pub fn bytes(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
    pub fn u32(&mut self, v: u32) {
        self.bytes(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.bytes(&v.to_le_bytes());
    }
    pub fn u64s(&mut self, v: &[u64]) {
        v.iter().for_each(|&x| self.u64(x));
    }
    pub fn f32s(&mut self, v: &[f32]) {
        v.iter().for_each(|x| self.u32(x.to_bits()));
    }
    pub fn f64s(&mut self, v: &[f64]) {
        v.iter().for_each(|x| self.u64(x.to_bits()));
    }
    pub fn finish(self) -> u64 {
        self.0
    }
}

/// A 128-bit digest of a node's description: two FNV-1a 64 passes with different offset bases over
/// the same canonical stream as [`SceneGraph::scene_hash`]. The renderer keys its GPU buffers,
/// textures and materials by it, so nodes with identical content share one upload and can be drawn
/// instanced. (A deliberate collision would only make a sender's own mesh look like another.)
pub type ContentKey = [u64; 2];

/// The [`ContentKey`] of a description.
pub fn content_key(desc: &SgNodeDesc) -> ContentKey {
    let mut a = Fnv1a::default();
    let mut b = Fnv1a::with_basis(0x6c62_272e_07bb_0142);
    hash_desc(&mut a, desc);
    hash_desc(&mut b, desc);
    [a.finish(), b.finish()]
}

/// One [`ContentKey`] for an ordered list of keys (a material's texture layers).
pub fn keys_digest(keys: &[ContentKey]) -> ContentKey {
    let mut a = Fnv1a::default();
    let mut b = Fnv1a::with_basis(0x6c62_272e_07bb_0142);
    for h in [&mut a, &mut b] {
        h.u64(keys.len() as u64);
        keys.iter().for_each(|k| h.u64s(k));
    }
    [a.finish(), b.finish()]
}

fn hash_transform(h: &mut Fnv1a, t: &Transform) {
    h.f64s(&t.translation);
    h.f32s(&t.rotation);
    h.f32s(&t.scale);
}

fn hash_desc(h: &mut Fnv1a, desc: &SgNodeDesc) {
    match desc {
        SgNodeDesc::Group { transform } => {
            h.u32(1);
            hash_transform(h, transform);
        }
        SgNodeDesc::Mesh { transform } => {
            h.u32(2);
            hash_transform(h, transform);
        }
        SgNodeDesc::Material(m) => {
            h.u32(3);
            h.f32s(&m.ambient);
            h.f32s(&m.diffuse);
            h.f32s(&m.specular);
            h.f32s(&m.emissive);
            h.f32s(&[m.shininess]);
            h.u32(m.apply_mode.index());
            // Opaque adds nothing, so scenes without alpha keep the hashes they had before alpha modes.
            match m.alpha {
                AlphaMode::Opaque => {}
                AlphaMode::Mask { cutoff } => {
                    h.u32(1);
                    h.f32s(&[cutoff]);
                }
                AlphaMode::Blend => h.u32(2),
            }
            // Likewise the default texture combination adds nothing.
            if m.combine != TextureCombine::Modulate {
                h.u32(0x636f_6d62);
                h.u32(m.combine.index());
            }
        }
        SgNodeDesc::Primitives(p) => {
            h.u32(4);
            h.u64(p.positions.len() as u64);
            p.positions.iter().for_each(|v| h.f32s(v));
            h.u64(p.normals.len() as u64);
            p.normals.iter().for_each(|v| h.f32s(v));
            h.u64(p.uvs.len() as u64);
            p.uvs.iter().for_each(|v| h.f32s(v));
            h.u64(p.colors.len() as u64);
            p.colors.iter().for_each(|v| h.f32s(v));
            h.u64(p.indices.len() as u64);
            p.indices.iter().for_each(|&i| h.u32(i));
            // Triangles, the default, add nothing (hashes of earlier scenes stay as they were).
            if p.topology != ermes::Topology::Triangles {
                h.u32(0x746f_706f);
                h.u32(p.topology.index());
            }
            // A model's own tangents (none add nothing, as above).
            if !p.tangents.is_empty() {
                h.u32(0x7461_6e67);
                h.u64(p.tangents.len() as u64);
                p.tangents.iter().for_each(|v| h.f32s(v));
            }
            // The second UV set (none adds nothing).
            if !p.uvs1.is_empty() {
                h.u32(0x7576_7331);
                h.u64(p.uvs1.len() as u64);
                p.uvs1.iter().for_each(|v| h.f32s(v));
            }
        }
        SgNodeDesc::Texture(t) => {
            h.u32(5);
            h.u32(t.width);
            h.u32(t.height);
            h.u64(t.rgba8.len() as u64);
            h.bytes(&t.rgba8);
            if t.sampler != ermes::SamplerDesc::default() {
                // Default samplers hash as before, so existing scene hashes stay.
                h.u32(t.sampler.wrap as u32);
                h.u32(t.sampler.filter as u32);
                h.u32(u32::from(t.sampler.mipmaps));
            }
            // A colour layer and the default UVs add nothing, as above. The role decides how the
            // image is uploaded (data maps without sRGB decoding) and what the material does with it.
            match t.role {
                ermes::TextureRole::Color => {}
                ermes::TextureRole::Normal { scale } => {
                    h.u32(0x726f_6c01);
                    h.f32s(&[scale]);
                }
                ermes::TextureRole::Emissive => h.u32(0x726f_6c02),
                ermes::TextureRole::Occlusion { strength } => {
                    h.u32(0x726f_6c03);
                    h.f32s(&[strength]);
                }
                ermes::TextureRole::MetallicRoughness {
                    metallic,
                    roughness,
                } => {
                    h.u32(0x726f_6c04);
                    h.f32s(&[metallic, roughness]);
                }
            }
            if !t.uv.is_identity() {
                h.u32(0x7576_6d61);
                h.u32(t.uv.set);
                h.f32s(&t.uv.offset);
                h.f32s(&[t.uv.rotation]);
                h.f32s(&t.uv.scale);
            }
        }
        SgNodeDesc::Light(LightDesc::Ambient { color }) => {
            h.u32(6);
            h.f32s(color);
        }
        SgNodeDesc::Light(LightDesc::Directional { direction, color }) => {
            h.u32(7);
            h.f32s(direction);
            h.f32s(color);
        }
        SgNodeDesc::Light(LightDesc::Point {
            position,
            color,
            attenuation,
        }) => {
            h.u32(9);
            h.f64s(position);
            h.f32s(color);
            h.f32s(attenuation);
        }
        SgNodeDesc::Light(LightDesc::Spot {
            position,
            direction,
            color,
            cutoff_deg,
            exponent,
            attenuation,
        }) => {
            h.u32(10);
            h.f64s(position);
            h.f32s(direction);
            h.f32s(color);
            h.f32s(&[*cutoff_deg, *exponent]);
            h.f32s(attenuation);
        }
        SgNodeDesc::ViewTexture(v) => {
            h.u32(13);
            h.u32(v.camera.0);
            h.u32(v.width);
            h.u32(v.height);
            h.u32(v.sampler.wrap as u32);
            h.u32(v.sampler.filter as u32);
            h.u32(u32::from(v.sampler.mipmaps));
        }
        SgNodeDesc::Projector(p) => {
            h.u32(12);
            h.f64s(&p.view.eye);
            h.f64s(&p.view.target);
            h.f32s(&p.view.up);
            h.f32s(&[p.view.fov_y_deg, p.view.near, p.view.far]);
            h.u32(p.apply_mode.index());
        }
        SgNodeDesc::Lighter(l) => {
            h.u32(15);
            h.u32(l.order);
            h.u32(l.samples);
            h.u32(match l.sampling {
                ermes::ShSampling::Jittered => 0,
                ermes::ShSampling::Hammersley => 1,
            });
            h.u32(match l.transfer {
                ermes::ShTransfer::Unshadowed => 0,
                ermes::ShTransfer::Shadowed => 1,
            });
            h.u32(l.bounces);
            h.f32s(&[l.max_edge]);
            h.f32s(&l.sky);
            h.f32s(&l.horizon);
            h.f32s(&l.ground);
            h.f32s(&[l.environment_scale]);
            h.u32(l.seed as u32);
            h.u32((l.seed >> 32) as u32);
        }
        SgNodeDesc::Shadower(s) => {
            h.u32(14);
            h.u32(s.light.0);
            h.u32(s.map_size);
            h.f32s(&[s.bias.depth, s.bias.slope, s.bias.normal]);
            if s.cascades != 1 {
                h.u32(0x6373_6d00 | s.cascades);
            }
            if s.warp == ermes::ShadowWarp::Lispsm {
                h.u32(0x6c69_7370);
            }
            match s.filter {
                ermes::ShadowFilter::Simple => h.u32(0),
                ermes::ShadowFilter::Pcf { radius } => {
                    h.u32(1);
                    h.u32(radius);
                }
                ermes::ShadowFilter::Gradient { params, blur } => {
                    h.u32(2);
                    h.f32s(&[
                        params.clamp,
                        params.scale_bias,
                        params.fuzzy_width,
                        blur.sigma,
                    ]);
                    h.u32(blur.taps);
                    h.u32(u32::from(blur.depth_aware));
                }
            }
        }
        SgNodeDesc::Fog(f) => {
            h.u32(11);
            match f.mode {
                FogMode::Linear { start, end } => {
                    h.u32(0);
                    h.f32s(&[start, end]);
                }
                FogMode::Exp { density } => {
                    h.u32(1);
                    h.f32s(&[density]);
                }
                FogMode::Exp2 { density } => {
                    h.u32(2);
                    h.f32s(&[density]);
                }
            }
            h.f32s(&f.color);
        }
        SgNodeDesc::Camera(c) => {
            h.u32(8);
            h.f64s(&c.eye);
            h.f64s(&c.target);
            h.f32s(&c.up);
            h.f32s(&[c.fov_y_deg, c.near, c.far]);
        }
    }
}

impl SceneGraph {
    /// A deterministic 64-bit hash of the scene's content (see the module docs).
    pub fn scene_hash(&self) -> u64 {
        let mut h = Fnv1a::default();
        h.u64(self.nodes.len() as u64);
        // In id order (the nodes are kept in a hash map).
        for id in self.node_ids() {
            let Some(node) = self.nodes.get(&id) else {
                continue;
            };
            h.u32(id.0);
            h.u32(node.kind as u32);
            h.u32(u32::from(node.initialized));
            h.u32(u32::from(node.visible));
            match node.parent {
                Some(NodeId(p)) => {
                    h.u32(1);
                    h.u32(p);
                }
                None => h.u32(0),
            }
            h.u64(node.children.len() as u64);
            node.children.iter().for_each(|c| h.u32(c.0));
            match &node.desc {
                Some(d) => hash_desc(&mut h, d),
                None => h.u32(0),
            }
        }
        if let Some(c) = self.ultranaut_view() {
            h.u32(0x5517);
            hash_desc(&mut h, &SgNodeDesc::Camera(*c));
        }
        h.finish()
    }
}
