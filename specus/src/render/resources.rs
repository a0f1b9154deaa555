//! GPU resources mirrored from scene nodes, keyed by the nodes' content digests.
//!
//! Primitives, textures and materials are cached by [`ContentKey`]: nodes with identical content
//! share one upload (so a city of repeated buildings holds each building mesh once, and its copies
//! can be drawn instanced). `prepare_*` uploads what is not resident; [`Resources::sweep`] frees what
//! no live node describes any more (deleted or changed nodes), and runs only when the scene changed.

use std::collections::{HashMap, HashSet};

use ermes::{MAX_TEXTURE_LAYERS, MaterialDesc, NodeId, SgNodeDesc, SgNodeKind, TextureDesc};
use rustc_hash::FxHashMap;

use super::RenderError;
use super::geometry::Geometry;
pub(crate) use super::geometry::GpuPrimitives;
use super::indirect::IndirectDraws;
use super::material_table::MaterialTable;
use super::mipmap::mip_chain_encoded;
use super::pipeline::{MeshPipeline, SAMPLER_BINDING, TEXTURE_BINDINGS};
use super::uniforms::{MaterialUniforms, SurfaceMaps};
use super::vertex::{build_vertices, build_vertices_with_tangents};
use crate::gpu::Gpu;
use crate::scene::{ContentKey, Drawable, SceneGraph, keys_digest};

/// Counters of the renderer's GPU work, cumulative since it was created (uploads) or current
/// (resident, last frame).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RenderStats {
    pub primitives_uploads: u64,
    pub texture_uploads: u64,
    pub material_uploads: u64,
    pub resident_primitives: usize,
    pub resident_textures: usize,
    pub resident_materials: usize,
    /// The geometry arena's shared buffers: slabs open, their bytes, and growths so far (each
    /// moved a slab's meshes into buffers twice as large).
    pub geometry_slabs: usize,
    pub geometry_bytes: u64,
    pub geometry_growths: usize,
    /// Draw calls in the last frame (one per instanced batch).
    pub draws: usize,
    /// The GPU commands the main pass issued for them: one per run of batches of one pipeline,
    /// material and slab with indirect multi-draws, else one per batch; likewise the shadow maps'.
    pub draw_commands: usize,
    pub shadow_draw_commands: usize,
    /// Objects (mesh elements) that passed frustum culling in the last frame.
    pub visible_objects: usize,
    /// Objects culled (outside the frustum) in the last frame.
    pub culled_objects: usize,
    /// Triangles submitted in the last frame (over all instances).
    pub triangles: u64,
    /// Last frame's shadow maps drawn, casters drawn into them (after the light-side culler), their
    /// draw calls and triangles.
    pub shadow_maps: usize,
    pub shadow_casters: usize,
    pub shadow_draws: usize,
    pub shadow_triangles: u64,
    /// Vertices lit by the frame's lighters, and those whose full SH transfer is done.
    pub sh_vertices: usize,
    pub sh_refined: usize,
    /// Those with a transfer yet (rough or refined): all of them from the first frame that is SH
    /// shaded everywhere.
    pub sh_shaded: usize,
    /// Vertices whose SH transfer was read from the store instead of computed, over the
    /// renderer's life.
    pub sh_stored: usize,
    /// Wall time of the last frame's CPU build, in ns: extraction, culling, uploads, the draw plan,
    /// per-instance data and command encoding.
    pub build_ns: u64,
    /// The parts of `build_ns`: the extraction (with the uploads and the SH jobs it starts, when
    /// the scene changed; else the re-read of cameras and lights), the frustum culling, the shadow
    /// planning (each shadower's light fitted to what is seen and its casters culled), the draw
    /// plans with their per-instance data, and the encoding of the passes (the shadow maps and the
    /// view textures submitted on the way). The rest of `build_ns` is the SH frame work, uniforms,
    /// projector and bind groups.
    pub extract_ns: u64,
    pub cull_ns: u64,
    pub shadow_plan_ns: u64,
    pub plan_ns: u64,
    /// Of `plan_ns`: writing the per-instance data and the indirect arguments to the GPU.
    pub upload_ns: u64,
    pub encode_ns: u64,
    /// Wall time of the last frame's `queue.submit`, in ns (on a GL backend it includes the driver's
    /// processing of the commands).
    pub submit_ns: u64,
    /// Whether the last frame extracted the scene anew (its structure or meshes changed), and the
    /// drawables it moved, showed or hid without re-extracting otherwise.
    pub reextracted: bool,
    pub moved_drawables: usize,
}

impl RenderStats {
    /// The fraction of the lighters' full SH precompute done (1 without lighters).
    pub fn sh_progress(&self) -> f32 {
        if self.sh_vertices == 0 {
            1.0
        } else {
            self.sh_refined as f32 / self.sh_vertices as f32
        }
    }
}

/// What a material bind group is built from: the material's content (`None`: the default material of
/// meshes without one) and the digest of its texture layers' contents (`None`: no texture).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct MaterialKey {
    pub material: Option<ContentKey>,
    pub textures: Option<ContentKey>,
}

impl MaterialKey {
    pub fn of(d: &Drawable) -> MaterialKey {
        Self::new(d.material_key, &d.texture_keys)
    }

    pub fn new(material: Option<ContentKey>, textures: &[ContentKey]) -> MaterialKey {
        MaterialKey {
            material,
            textures: (!textures.is_empty()).then(|| keys_digest(textures)),
        }
    }
}

/// The UV set the drawable's normal map samples, when its material has one (its primitives then
/// need tangents for that set).
pub(crate) fn normal_map_set(d: &Drawable) -> Option<u32> {
    d.texture_roles
        .iter()
        .zip(&d.texture_uvs)
        .find(|(r, _)| matches!(r, ermes::TextureRole::Normal { .. }))
        .map(|(_, uv)| uv.set)
}

/// The key of the vertex buffers of primitives `key` built with tangents for UV set `set` (a
/// normal-mapped material's).
pub(crate) fn tangent_key(key: ContentKey, set: u32) -> ContentKey {
    [
        key[0] ^ 0x7461_6e67_656e_7473 ^ u64::from(set),
        key[1].rotate_left(17),
    ]
}

/// The key under which the drawable's vertex buffers are resident: its primitives' content, or
/// [`tangent_key`] of it when its material is normal-mapped.
pub(crate) fn vertex_key(d: &Drawable) -> ContentKey {
    match normal_map_set(d) {
        Some(set) => tangent_key(d.primitives_key, set),
        None => d.primitives_key,
    }
}

#[derive(Debug)]
pub(crate) struct GpuMaterial {
    /// Its textures and sampler (bind group 1), shared by the materials with the same ones, and
    /// the number naming that set.
    pub bind_group: wgpu::BindGroup,
    pub texture_set: u64,
    /// Its uniforms' slot in the material table.
    pub slot: u32,
    /// Alpha-masked: coverage-only passes (shadow depth, shadow mask) must cut it out too.
    pub masked: bool,
}

/// What a textures' bind group holds: the texture of each slot (`None`: white) and the sampler.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
struct TextureSetKey {
    layers: [Option<ContentKey>; MAX_TEXTURE_LAYERS],
    sampler: ermes::SamplerDesc,
}

/// All node-derived GPU resources of a renderer.
#[derive(Debug)]
pub(crate) struct Resources {
    /// The meshes' vertices and indices, in shared buffers.
    pub geometry: Geometry,
    /// The materials' uniforms, by slot.
    pub material_table: MaterialTable,
    /// The textures' bind groups by what they hold, each with its number.
    texture_sets: HashMap<TextureSetKey, (u64, wgpu::BindGroup)>,
    next_texture_set: u64,
    /// The frame's indirect draw arguments.
    pub indirect: IndirectDraws,
    textures: HashMap<ContentKey, wgpu::TextureView>,
    materials: FxHashMap<MaterialKey, GpuMaterial>,
    white: wgpu::TextureView,
    sampler: wgpu::Sampler,
    /// Clamped to the edge: a projector's image does not repeat at its frustum's border.
    projector_sampler: wgpu::Sampler,
    /// The render targets of view textures, by content key (their colour is in `textures` too).
    pub view_targets: HashMap<ContentKey, super::targets::Targets>,
    /// The sample count of the pipeline (view targets are drawn with it).
    samples: u32,
    /// The samplers of textures with other than the default settings.
    samplers: HashMap<ermes::SamplerDesc, wgpu::Sampler>,
    /// The scene generation of the last sweep: no change, nothing to free.
    swept_at: Option<u64>,
    pub stats: RenderStats,
}

impl Resources {
    pub fn new(gpu: &Gpu, samples: u32) -> Resources {
        let (device, queue) = (&gpu.device, &gpu.queue);
        let white_desc = TextureDesc {
            width: 1,
            height: 1,
            rgba8: vec![255; 4],
            sampler: Default::default(),
            role: ermes::TextureRole::Color,
            uv: Default::default(),
        };
        let white = upload_texture(device, queue, &white_desc, "specus white");
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("specus repeat trilinear"),
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            address_mode_w: wgpu::AddressMode::Repeat,
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            mipmap_filter: wgpu::MipmapFilterMode::Linear,
            // Anisotropic filtering is off: lavapipe's anisotropic path over-blurs magnified
            // texels, and plain trilinear keeps images identical across drivers.
            anisotropy_clamp: 1,
            ..Default::default()
        });
        let projector_sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("specus projector clamp bilinear"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        Resources {
            view_targets: HashMap::new(),
            samples,
            projector_sampler,
            samplers: HashMap::new(),
            geometry: Geometry::new(device),
            material_table: MaterialTable::new(device),
            texture_sets: HashMap::new(),
            next_texture_set: 0,
            indirect: IndirectDraws::new(gpu),
            textures: HashMap::new(),
            materials: FxHashMap::default(),
            white,
            sampler,
            swept_at: None,
            stats: RenderStats::default(),
        }
    }

    /// Makes the projector's texture resident; returns its view (the white texture when there is
    /// none) and the sampler.
    pub fn projector_texture(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &SceneGraph,
        texture: Option<(ermes::NodeId, ContentKey)>,
    ) -> Result<(&wgpu::TextureView, &wgpu::Sampler), RenderError> {
        if let Some((id, key)) = texture {
            self.prepare_texture(device, queue, scene, id, key)?;
        }
        let view = texture
            .and_then(|(_, k)| self.textures.get(&k))
            .unwrap_or(&self.white);
        Ok((view, &self.projector_sampler))
    }

    /// The view and sampler of a resident projector texture (the white texture when `None` or not
    /// resident).
    pub fn projector_view(
        &self,
        texture: Option<ContentKey>,
    ) -> (&wgpu::TextureView, &wgpu::Sampler) {
        let view = texture
            .and_then(|k| self.textures.get(&k))
            .unwrap_or(&self.white);
        (view, &self.projector_sampler)
    }

    pub fn primitives(&self, key: &ContentKey) -> Option<&GpuPrimitives> {
        self.geometry.get(key)
    }

    pub fn material(&self, key: &MaterialKey) -> Option<&GpuMaterial> {
        self.materials.get(key)
    }

    /// Makes the drawable's primitives resident if no node of the same content is.
    pub fn prepare_primitives(
        &mut self,
        gpu: &Gpu,
        scene: &SceneGraph,
        d: &Drawable,
    ) -> Result<(), RenderError> {
        let key = vertex_key(d);
        if self.geometry.contains(&key) {
            return Ok(());
        }
        let Some(SgNodeDesc::Primitives(desc)) = scene.node(d.primitives).and_then(|n| n.desc())
        else {
            return Ok(());
        };
        // Tangents (MikkTSpace) are made for triangles; lines and points keep their normals.
        if let (Some(set), ermes::Topology::Triangles) = (normal_map_set(d), desc.topology) {
            if desc.indices.is_empty() {
                return Ok(());
            }
            let (vertices, indices, has_colors) = build_vertices_with_tangents(desc, set);
            let flags = (has_colors, desc.topology);
            self.upload_primitives(gpu, d.primitives, key, &vertices, &indices, flags)
        } else {
            self.prepare_primitives_desc(gpu, d.primitives, key, desc)
        }
    }

    /// Makes `desc` resident under `key` unless it is: primitives that no node holds as such (a
    /// lighter's subdivided meshes, [`super::sh_lighting`]). `node` names them in errors.
    pub fn prepare_primitives_desc(
        &mut self,
        gpu: &Gpu,
        node: NodeId,
        key: ContentKey,
        desc: &ermes::PrimitivesDesc,
    ) -> Result<(), RenderError> {
        if self.geometry.contains(&key) || desc.indices.is_empty() {
            return Ok(());
        }
        let (vertices, has_colors) = build_vertices(desc);
        let flags = (has_colors, desc.topology);
        self.upload_primitives(gpu, node, key, &vertices, &desc.indices, flags)
    }

    fn upload_primitives(
        &mut self,
        gpu: &Gpu,
        node: NodeId,
        key: ContentKey,
        vertices: &[super::vertex::Vertex],
        indices: &[u32],
        flags: (bool, ermes::Topology),
    ) -> Result<(), RenderError> {
        self.geometry
            .insert(&gpu.device, &gpu.queue, node, key, vertices, indices, flags)?;
        self.stats.primitives_uploads += 1;
        Ok(())
    }

    /// Uploads (each with a full mip chain) the textures of the drawable's material not resident.
    pub fn prepare_textures(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &SceneGraph,
        d: &Drawable,
    ) -> Result<(), RenderError> {
        for (&id, &key) in d.textures.iter().zip(&d.texture_keys) {
            self.prepare_texture(device, queue, scene, id, key)?;
        }
        Ok(())
    }

    fn prepare_texture(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &SceneGraph,
        id: ermes::NodeId,
        key: ContentKey,
    ) -> Result<(), RenderError> {
        if self.textures.contains_key(&key) {
            return Ok(());
        }
        if let Some(SgNodeDesc::ViewTexture(v)) = scene.node(id).and_then(|n| n.desc()) {
            let t = super::targets::Targets::new(device, v.width, v.height, self.samples);
            self.textures.insert(key, t.resolve_view.clone());
            self.view_targets.insert(key, t);
            return Ok(());
        }
        let Some(SgNodeDesc::Texture(desc)) = scene.node(id).and_then(|n| n.desc()) else {
            return Ok(());
        };
        let max = device.limits().max_texture_dimension_2d;
        if desc.width > max || desc.height > max {
            return Err(RenderError::TextureTooLarge {
                id,
                width: desc.width,
                height: desc.height,
                max,
            });
        }
        let view = upload_texture(device, queue, desc, "specus texture");
        self.textures.insert(key, view);
        self.stats.texture_uploads += 1;
        Ok(())
    }

    /// Builds the material's uniform buffer and bind group if no material of the same content and
    /// texture is resident.
    pub fn prepare_material(&mut self, gpu: &Gpu, p: &MeshPipeline, d: &Drawable) {
        let key = MaterialKey::of(d);
        if self.materials.contains_key(&key) {
            return;
        }
        let device = &gpu.device;
        // Colour layers in order; the surface maps, when there are any, take the last four slots
        // (metallic-roughness, occlusion, emissive, normal) and leave four for colour. Each with
        // its content key (`None`: the white texture).
        type Layer<'t> = (&'t wgpu::TextureView, ermes::UvMapping, Option<ContentKey>);
        let white: Layer<'_> = (&self.white, ermes::UvMapping::default(), None);
        let mut layers: Vec<Layer<'_>> = Vec::new();
        let mut maps: [Option<Layer<'_>>; 4] = [None; 4];
        let mut surface = SurfaceMaps::default();
        let textures = d
            .texture_keys
            .iter()
            .zip(&d.texture_roles)
            .zip(&d.texture_uvs);
        for ((tkey, role), &uv) in textures {
            let Some(view) = self.textures.get(tkey) else {
                continue;
            };
            match *role {
                ermes::TextureRole::Color => layers.push((view, uv, Some(*tkey))),
                ermes::TextureRole::MetallicRoughness {
                    metallic,
                    roughness,
                } => {
                    maps[0] = Some((view, uv, Some(*tkey)));
                    surface.metallic_roughness = Some((metallic, roughness));
                }
                ermes::TextureRole::Occlusion { strength } => {
                    maps[1] = Some((view, uv, Some(*tkey)));
                    surface.occlusion = Some(strength);
                }
                ermes::TextureRole::Emissive => {
                    maps[2] = Some((view, uv, Some(*tkey)));
                    surface.emissive = true;
                }
                ermes::TextureRole::Normal { scale } => {
                    maps[3] = Some((view, uv, Some(*tkey)));
                    surface.normal = Some(scale);
                }
            }
        }
        let with_maps = maps.iter().any(Option::is_some);
        layers.truncate(if with_maps {
            ermes::MAX_COLOR_LAYERS_WITH_MAPS
        } else {
            MAX_TEXTURE_LAYERS
        });
        let colour_layers = layers.len();
        if with_maps {
            layers.resize(ermes::MAX_COLOR_LAYERS_WITH_MAPS, white);
            layers.extend(maps.iter().map(|m| m.unwrap_or(white)));
        }
        let mut slot_uvs = [ermes::UvMapping::default(); MAX_TEXTURE_LAYERS];
        for (slot, (_, uv, _)) in slot_uvs.iter_mut().zip(&layers) {
            *slot = *uv;
        }
        let desc: MaterialDesc = d.material_desc;
        if d.sampler != ermes::SamplerDesc::default() && !self.samplers.contains_key(&d.sampler) {
            self.samplers
                .insert(d.sampler, make_sampler(device, &d.sampler));
        }
        let sampler = self.samplers.get(&d.sampler).unwrap_or(&self.sampler);
        let uniforms = MaterialUniforms::new(&desc, colour_layers as u32, &surface, &slot_uvs);
        let slot = self.material_table.insert(device, &gpu.queue, uniforms);
        // The textures' bind group, shared by the materials with the same textures and sampler.
        // Layer k is at binding TEXTURE_BINDINGS[k]; absent layers are the white texture (unused).
        let set_key = TextureSetKey {
            layers: std::array::from_fn(|k| layers.get(k).and_then(|l| l.2)),
            sampler: d.sampler,
        };
        let next_id = &mut self.next_texture_set;
        let set = self.texture_sets.entry(set_key).or_insert_with(|| {
            let id = *next_id;
            *next_id += 1;
            let mut entries = vec![wgpu::BindGroupEntry {
                binding: SAMPLER_BINDING,
                resource: wgpu::BindingResource::Sampler(sampler),
            }];
            for (k, &binding) in TEXTURE_BINDINGS.iter().enumerate() {
                let view = layers.get(k).map_or(&self.white, |l| l.0);
                entries.push(wgpu::BindGroupEntry {
                    binding,
                    resource: wgpu::BindingResource::TextureView(view),
                });
            }
            let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("specus textures"),
                layout: &p.material_layout,
                entries: &entries,
            });
            (id, bind_group)
        });
        let (texture_set, bind_group) = (set.0, set.1.clone());
        let masked = matches!(desc.alpha, ermes::AlphaMode::Mask { .. });
        self.materials.insert(
            key,
            GpuMaterial {
                bind_group,
                texture_set,
                slot,
                masked,
            },
        );
        self.stats.material_uploads += 1;
    }

    /// Frees the resources whose content no live node describes any more (deleted or changed
    /// nodes), but for the primitives in `derived` (what the renderer made of nodes' primitives).
    /// The default material is kept only while some mesh lacks a material. Skipped when the
    /// scene has not changed since the last sweep.
    pub fn sweep(&mut self, scene: &SceneGraph, derived: impl IntoIterator<Item = ContentKey>) {
        if self.swept_at == Some(scene.generation()) {
            return;
        }
        self.swept_at = Some(scene.generation());
        let mut prims: HashSet<ContentKey> = derived.into_iter().collect();
        let mut textures = HashSet::new();
        let mut materials = HashSet::new();
        for id in scene.node_ids_any_order() {
            let Some(n) = scene.node(id) else { continue };
            let child = |kind: SgNodeKind| {
                n.children()
                    .iter()
                    .find(|c| scene.node(**c).is_some_and(|c| c.kind() == kind))
            };
            match n.kind() {
                SgNodeKind::Primitives => {
                    prims.extend(n.content());
                    // Their tangent-carrying variants, when a normal-mapped material drew them.
                    for set in 0..ermes::UV_SETS {
                        prims.extend(n.content().map(|k| tangent_key(k, set)));
                    }
                }
                SgNodeKind::Texture => textures.extend(n.content()),
                SgNodeKind::Material => {
                    let layers: Vec<ContentKey> = n
                        .children()
                        .iter()
                        .filter_map(|c| scene.node(*c))
                        .filter(|c| c.kind() == SgNodeKind::Texture)
                        .filter_map(|c| c.content())
                        .collect();
                    materials.insert(MaterialKey::new(n.content(), &layers));
                }
                SgNodeKind::Mesh if child(SgNodeKind::Material).is_none() => {
                    materials.insert(MaterialKey::new(None, &[]));
                }
                _ => {}
            }
        }
        self.geometry.retain(|k| prims.contains(k));
        self.textures.retain(|k, _| textures.contains(k));
        let table = &mut self.material_table;
        self.materials.retain(|k, m| {
            let keep = materials.contains(k);
            if !keep {
                table.free(m.slot);
            }
            keep
        });
        let sets: HashSet<u64> = self.materials.values().map(|m| m.texture_set).collect();
        self.texture_sets.retain(|_, (id, _)| sets.contains(id));
        self.count_resident();
    }

    /// Refreshes the resident counters of [`RenderStats`].
    pub fn count_resident(&mut self) {
        self.stats.resident_primitives = self.geometry.len();
        self.stats.geometry_slabs = self.geometry.slab_count();
        self.stats.geometry_bytes = self.geometry.memory_bytes();
        self.stats.geometry_growths = self.geometry.growths;
        self.stats.resident_textures = self.textures.len();
        self.stats.resident_materials = self.materials.len();
    }
}

/// Creates an Rgba8UnormSrgb texture with its full mip chain (generated on the CPU in linear light).
/// A sampler with the settings `s` (anisotropy off, as for the default sampler).
fn make_sampler(device: &wgpu::Device, s: &ermes::SamplerDesc) -> wgpu::Sampler {
    let wrap = match s.wrap {
        ermes::TextureWrap::Repeat => wgpu::AddressMode::Repeat,
        ermes::TextureWrap::Clamp => wgpu::AddressMode::ClampToEdge,
        ermes::TextureWrap::Mirror => wgpu::AddressMode::MirrorRepeat,
    };
    let filter = match s.filter {
        ermes::TextureFilter::Nearest => wgpu::FilterMode::Nearest,
        ermes::TextureFilter::Linear => wgpu::FilterMode::Linear,
    };
    let mipmap_filter = match s.filter {
        ermes::TextureFilter::Nearest => wgpu::MipmapFilterMode::Nearest,
        ermes::TextureFilter::Linear => wgpu::MipmapFilterMode::Linear,
    };
    device.create_sampler(&wgpu::SamplerDescriptor {
        label: Some("specus texture sampler"),
        address_mode_u: wrap,
        address_mode_v: wrap,
        address_mode_w: wrap,
        mag_filter: filter,
        min_filter: filter,
        mipmap_filter,
        // Without mipmaps: only the full-size level is ever read.
        lod_max_clamp: if s.mipmaps { 32.0 } else { 0.0 },
        anisotropy_clamp: 1,
        ..Default::default()
    })
}

fn upload_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    desc: &TextureDesc,
    label: &str,
) -> wgpu::TextureView {
    // Normal, occlusion and metallic-roughness maps hold data, not colour: no sRGB decoding, and
    // mipmaps averaged as stored.
    let srgb = matches!(
        desc.role,
        ermes::TextureRole::Color | ermes::TextureRole::Emissive
    );
    let chain = mip_chain_encoded(&desc.rgba8, desc.width, desc.height, srgb);
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: desc.width,
            height: desc.height,
            depth_or_array_layers: 1,
        },
        mip_level_count: chain.len() as u32,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: if srgb {
            wgpu::TextureFormat::Rgba8UnormSrgb
        } else {
            wgpu::TextureFormat::Rgba8Unorm
        },
        usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
        view_formats: &[],
    });
    for (level, (bytes, w, h)) in chain.iter().enumerate() {
        queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                texture: &texture,
                mip_level: level as u32,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            bytes,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(w * 4),
                rows_per_image: Some(*h),
            },
            wgpu::Extent3d {
                width: *w,
                height: *h,
                depth_or_array_layers: 1,
            },
        );
    }
    texture.create_view(&Default::default())
}
