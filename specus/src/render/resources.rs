//! GPU resources mirrored from scene nodes, keyed by [`NodeId`] and refreshed by generation.
//!
//! `prepare_*` uploads what is new or changed (node generation differs from the cached one) and
//! [`Resources::sweep`] frees what belongs to deleted or changed-and-undrawn nodes.

use std::collections::HashMap;

use ermes::{MaterialDesc, NodeId, SgNodeDesc, TextureDesc};
use wgpu::util::DeviceExt;

use super::RenderError;
use super::mipmap::mip_chain;
use super::pipeline::MeshPipeline;
use super::uniforms::MaterialUniforms;
use super::vertex::build_vertices;
use crate::scene::{Drawable, SceneGraph};

/// Counters of the renderer's GPU work, cumulative since it was created (uploads) or current
/// (resident).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct RenderStats {
    pub primitives_uploads: u64,
    pub texture_uploads: u64,
    pub material_uploads: u64,
    pub resident_primitives: usize,
    pub resident_textures: usize,
    pub resident_materials: usize,
    /// Draw calls in the last frame.
    pub draws: usize,
}

#[derive(Debug)]
pub(crate) struct GpuPrimitives {
    generation: u64,
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
    pub has_colors: bool,
}

#[derive(Debug)]
struct GpuTexture {
    generation: u64,
    view: wgpu::TextureView,
}

/// What a material bind group was built from; any difference rebuilds it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct MaterialKey {
    material_generation: u64,
    texture: Option<(NodeId, u64)>,
}

#[derive(Debug)]
pub(crate) struct GpuMaterial {
    key: MaterialKey,
    pub bind_group: wgpu::BindGroup,
}

/// All node-derived GPU resources of a renderer.
#[derive(Debug)]
pub(crate) struct Resources {
    primitives: HashMap<NodeId, GpuPrimitives>,
    textures: HashMap<NodeId, GpuTexture>,
    /// Keyed by material node; `None` is the default material of meshes without one.
    materials: HashMap<Option<NodeId>, GpuMaterial>,
    white: wgpu::TextureView,
    sampler: wgpu::Sampler,
    pub stats: RenderStats,
}

fn generation(scene: &SceneGraph, id: NodeId) -> u64 {
    scene.node(id).map_or(0, |n| n.generation())
}

impl Resources {
    pub fn new(device: &wgpu::Device, queue: &wgpu::Queue) -> Resources {
        let white_desc = TextureDesc {
            width: 1,
            height: 1,
            rgba8: vec![255; 4],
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
        Resources {
            primitives: HashMap::new(),
            textures: HashMap::new(),
            materials: HashMap::new(),
            white,
            sampler,
            stats: RenderStats::default(),
        }
    }

    pub fn primitives(&self, id: NodeId) -> Option<&GpuPrimitives> {
        self.primitives.get(&id)
    }

    pub fn material(&self, id: Option<NodeId>) -> Option<&GpuMaterial> {
        self.materials.get(&id)
    }

    /// Uploads vertex and index buffers of new or changed primitives nodes.
    pub fn prepare_primitives(&mut self, device: &wgpu::Device, scene: &SceneGraph, d: &Drawable) {
        let g = generation(scene, d.primitives);
        if self
            .primitives
            .get(&d.primitives)
            .is_some_and(|p| p.generation == g)
        {
            return;
        }
        let Some(SgNodeDesc::Primitives(desc)) = scene.node(d.primitives).and_then(|n| n.desc())
        else {
            return;
        };
        if desc.indices.is_empty() {
            self.primitives.remove(&d.primitives);
            return;
        }
        let (vertices, has_colors) = build_vertices(desc);
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("specus vertices"),
            contents: bytemuck::cast_slice(&vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let indices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("specus indices"),
            contents: bytemuck::cast_slice(&desc.indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        let index_count = desc.indices.len() as u32;
        let gp = GpuPrimitives {
            generation: g,
            vertices,
            indices,
            index_count,
            has_colors,
        };
        self.primitives.insert(d.primitives, gp);
        self.stats.primitives_uploads += 1;
    }

    /// Uploads (with a full mip chain) the texture of the drawable's material if new or changed.
    pub fn prepare_texture(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &SceneGraph,
        d: &Drawable,
    ) -> Result<(), RenderError> {
        let Some(id) = d.texture else { return Ok(()) };
        let g = generation(scene, id);
        if self.textures.get(&id).is_some_and(|t| t.generation == g) {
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
        self.textures.insert(
            id,
            GpuTexture {
                generation: g,
                view,
            },
        );
        self.stats.texture_uploads += 1;
        Ok(())
    }

    /// Builds the material's uniform buffer and bind group if the material or its texture changed.
    pub fn prepare_material(
        &mut self,
        device: &wgpu::Device,
        p: &MeshPipeline,
        s: &SceneGraph,
        d: &Drawable,
    ) {
        let texture = d.texture.filter(|t| self.textures.contains_key(t));
        let key = MaterialKey {
            material_generation: d.material.map_or(0, |m| generation(s, m)),
            texture: texture.map(|t| (t, generation(s, t))),
        };
        if self
            .materials
            .get(&d.material)
            .is_some_and(|m| m.key == key)
        {
            return;
        }
        let desc: MaterialDesc = d.material_desc;
        let uniforms = MaterialUniforms::new(&desc, texture.is_some());
        let buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("specus material"),
            contents: bytemuck::bytes_of(&uniforms),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let view = texture
            .and_then(|t| self.textures.get(&t))
            .map_or(&self.white, |t| &t.view);
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("specus material"),
            layout: &p.material_layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: buffer.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::TextureView(view),
                },
                wgpu::BindGroupEntry {
                    binding: 2,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        });
        self.materials
            .insert(d.material, GpuMaterial { key, bind_group });
        self.stats.material_uploads += 1;
    }

    /// Frees the resources of nodes that were deleted, or changed since upload (re-uploaded on use).
    pub fn sweep(&mut self, scene: &SceneGraph) {
        let live = |id: NodeId, g: u64| scene.node(id).is_some_and(|n| n.generation() == g);
        self.primitives.retain(|&id, p| live(id, p.generation));
        self.textures.retain(|&id, t| live(id, t.generation));
        self.materials.retain(|&id, m| match id {
            None => true,
            Some(id) => {
                live(id, m.key.material_generation) && m.key.texture.is_none_or(|(t, g)| live(t, g))
            }
        });
        self.stats.resident_primitives = self.primitives.len();
        self.stats.resident_textures = self.textures.len();
        self.stats.resident_materials = self.materials.len();
    }
}

/// Creates an Rgba8UnormSrgb texture with its full mip chain (generated on the CPU in linear light).
fn upload_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    desc: &TextureDesc,
    label: &str,
) -> wgpu::TextureView {
    let chain = mip_chain(&desc.rgba8, desc.width, desc.height);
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
        format: wgpu::TextureFormat::Rgba8UnormSrgb,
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
