//! `ultraport export TABULA OUT.glb [--db PATH] [--time S]`: a tabula's subtree written back as
//! glTF 2.0 (binary). The tabula is started from the store as `play --tabula` starts it, its ticks
//! run to simulation time `--time` (default 0), and what the Specus scene graph then draws is
//! written: every drawable a mesh of one primitive with its world transform baked into the vertices
//! (Ultraport's Z-up turned back to glTF's Y-up), its material as metallic-roughness (base colour =
//! diffuse and opacity, metallic 0, roughness from the shininess by the inverse of the importer's
//! mapping, emissive with `KHR_materials_emissive_strength` above 1, alpha mode), its first colour
//! texture and its normal, occlusion and emissive maps as embedded PNGs with their samplers. Lights, cameras, fog and procedural textures that show a
//! camera's view are not written (each noted).
//!
//! The file passes the Khronos glTF Validator (`tests/ultraport/export.rs` runs it), and importing
//! it again gives the same picture.

use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use ermes::{AlphaMode, MaterialDesc, SamplerDesc, SgNodeDesc, TextureFilter, TextureWrap};
use glam::{DMat3, DMat4, DQuat, DVec3};
use serde_json::{Value, json};
use specus::scene::SceneGraph;
use ultraport::session::Session;

#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// The tabula, as legion/name (e.g. an imported model's `<legion>/View`).
    pub tabula: String,
    /// The `.glb` file to write.
    pub out: PathBuf,
    /// The store file (default: $XDG_DATA_HOME/ultraport/tabularium.redb).
    #[arg(long)]
    pub db: Option<PathBuf>,
    /// The simulation time (s) whose scene is written.
    #[arg(long, default_value_t = 0.0)]
    pub time: f64,
}

/// The glTF document being written: JSON arrays and the binary chunk.
#[derive(Default)]
struct Writer {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
    meshes: Vec<Value>,
    materials: Vec<Value>,
    images: Vec<Value>,
    samplers: Vec<Value>,
    textures: Vec<Value>,
    nodes: Vec<Value>,
    /// Material JSON to its index, so equal materials are written once.
    material_index: BTreeMap<String, usize>,
    /// Texture node to its texture index.
    texture_index: BTreeMap<u64, usize>,
    emissive_strength: bool,
    /// Some texture reference carries a `KHR_texture_transform`.
    texture_transform: bool,
}

impl Writer {
    fn view(&mut self, bytes: &[u8], target: Option<u32>) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        let mut v = json!({ "buffer": 0, "byteOffset": self.bin.len(), "byteLength": bytes.len() });
        if let Some(t) = target {
            v["target"] = json!(t);
        }
        self.bin.extend_from_slice(bytes);
        self.views.push(v);
        self.views.len() - 1
    }

    /// A float accessor of `n`-wide elements (with min/max when asked, as POSITION needs).
    fn floats(&mut self, data: &[f32], n: usize, bounds: bool) -> usize {
        let bytes: Vec<u8> = data.iter().flat_map(|x| x.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(34962));
        let ty = ["SCALAR", "VEC2", "VEC3", "VEC4"][n - 1];
        let mut a = json!({ "bufferView": view, "componentType": 5126,
            "count": data.len() / n, "type": ty });
        if bounds {
            let (mut lo, mut hi) = (vec![f32::MAX; n], vec![f32::MIN; n]);
            for e in data.chunks_exact(n) {
                for k in 0..n {
                    lo[k] = lo[k].min(e[k]);
                    hi[k] = hi[k].max(e[k]);
                }
            }
            a["min"] = json!(lo);
            a["max"] = json!(hi);
        }
        self.accessors.push(a);
        self.accessors.len() - 1
    }

    fn indices(&mut self, idx: &[u32]) -> usize {
        let bytes: Vec<u8> = idx.iter().flat_map(|x| x.to_le_bytes()).collect();
        let view = self.view(&bytes, Some(34963));
        self.accessors
            .push(json!({ "bufferView": view, "componentType": 5125,
            "count": idx.len(), "type": "SCALAR" }));
        self.accessors.len() - 1
    }

    fn texture(&mut self, node: u64, desc: &ermes::TextureDesc) -> Result<usize> {
        if let Some(&t) = self.texture_index.get(&node) {
            return Ok(t);
        }
        let mut png = Vec::new();
        image::ImageEncoder::write_image(
            image::codecs::png::PngEncoder::new(&mut png),
            &desc.rgba8,
            desc.width,
            desc.height,
            image::ExtendedColorType::Rgba8,
        )
        .with_context(|| format!("encoding texture node {node} as PNG"))?;
        let view = self.view(&png, None);
        self.images
            .push(json!({ "bufferView": view, "mimeType": "image/png" }));
        self.samplers.push(sampler(&desc.sampler));
        self.textures
            .push(json!({ "source": self.images.len() - 1, "sampler": self.samplers.len() - 1 }));
        let t = self.textures.len() - 1;
        self.texture_index.insert(node, t);
        Ok(t)
    }

    /// A material's reference to texture `index`, with its UV set and transform when they are not
    /// the defaults (glTF's `texCoord` and `KHR_texture_transform`).
    fn texture_info(&mut self, index: usize, uv: ermes::UvMapping) -> Value {
        let mut info = json!({ "index": index });
        if uv.set != 0 {
            info["texCoord"] = json!(uv.set);
        }
        if uv.offset != [0.0; 2] || uv.rotation != 0.0 || uv.scale != [1.0; 2] {
            info["extensions"] = json!({ "KHR_texture_transform": {
                "offset": uv.offset, "rotation": uv.rotation, "scale": uv.scale } });
            self.texture_transform = true;
        }
        info
    }

    fn material(
        &mut self,
        m: &MaterialDesc,
        texture: Option<(usize, ermes::UvMapping)>,
        maps: &[(usize, ermes::TextureRole, ermes::UvMapping)],
    ) -> usize {
        let mut pbr = json!({
            "baseColorFactor": m.diffuse.map(|x| x.clamp(0.0, 1.0)),
            "metallicFactor": 0.0,
            "roughnessFactor": roughness(m.shininess),
        });
        if let Some((t, uv)) = texture {
            pbr["baseColorTexture"] = self.texture_info(t, uv);
        }
        let mut out = json!({ "pbrMetallicRoughness": pbr, "doubleSided": true });
        let e = m.emissive.map(|x| x.max(0.0));
        let peak = e.iter().copied().fold(0.0f32, f32::max);
        if peak > 1.0 {
            out["emissiveFactor"] = json!(e.map(|x| x / peak));
            out["extensions"] =
                json!({ "KHR_materials_emissive_strength": { "emissiveStrength": peak } });
            self.emissive_strength = true;
        } else if peak > 0.0 {
            out["emissiveFactor"] = json!(e);
        }
        for &(index, role, uv) in maps {
            let mut info = self.texture_info(index, uv);
            match role {
                ermes::TextureRole::Normal { scale } => {
                    info["scale"] = json!(scale);
                    out["normalTexture"] = info;
                }
                ermes::TextureRole::Occlusion { strength } => {
                    info["strength"] = json!(strength);
                    out["occlusionTexture"] = info;
                }
                ermes::TextureRole::Emissive => {
                    out["emissiveTexture"] = info;
                }
                ermes::TextureRole::MetallicRoughness {
                    metallic,
                    roughness,
                } => {
                    let pbr = &mut out["pbrMetallicRoughness"];
                    pbr["metallicRoughnessTexture"] = info;
                    pbr["metallicFactor"] = json!(metallic);
                    pbr["roughnessFactor"] = json!(roughness);
                }
                ermes::TextureRole::Color => {}
            }
        }
        match m.alpha {
            AlphaMode::Opaque => {}
            AlphaMode::Mask { cutoff } => {
                out["alphaMode"] = json!("MASK");
                out["alphaCutoff"] = json!(cutoff.max(0.0));
            }
            AlphaMode::Blend => out["alphaMode"] = json!("BLEND"),
        }
        let key = out.to_string();
        if let Some(&i) = self.material_index.get(&key) {
            return i;
        }
        self.materials.push(out);
        let i = self.materials.len() - 1;
        self.material_index.insert(key, i);
        i
    }

    fn document(&self) -> Value {
        let mut j = json!({
            "asset": { "version": "2.0", "generator": concat!("ultraport export ", env!("CARGO_PKG_VERSION")) },
            "scene": 0,
            "scenes": [ { "nodes": (0..self.nodes.len()).collect::<Vec<_>>() } ],
            "nodes": self.nodes,
            "meshes": self.meshes,
            "buffers": [ { "byteLength": self.bin.len() } ],
            "bufferViews": self.views,
            "accessors": self.accessors,
        });
        for (key, list) in [
            ("materials", &self.materials),
            ("images", &self.images),
            ("samplers", &self.samplers),
            ("textures", &self.textures),
        ] {
            if !list.is_empty() {
                j[key] = json!(list);
            }
        }
        let used: Vec<&str> = [
            (self.emissive_strength, "KHR_materials_emissive_strength"),
            (self.texture_transform, "KHR_texture_transform"),
        ]
        .into_iter()
        .filter_map(|(on, name)| on.then_some(name))
        .collect();
        if !used.is_empty() {
            j["extensionsUsed"] = json!(used);
        }
        j
    }
}

/// UV set `set` of `p` (0: `uvs`, 1: `uvs1`).
fn uv_set(p: &ermes::PrimitivesDesc, set: u32) -> &[[f32; 2]] {
    if set == 1 { &p.uvs1 } else { &p.uvs }
}

/// The roughness whose importer mapping (`shininess = 2 / α² − 2`, `α = roughness²`) gives
/// `shininess`.
fn roughness(shininess: f32) -> f32 {
    let alpha = (2.0 / (shininess.max(0.0) + 2.0)).sqrt();
    alpha.sqrt().clamp(0.0, 1.0)
}

fn sampler(s: &SamplerDesc) -> Value {
    let wrap = match s.wrap {
        TextureWrap::Repeat => 10497,
        TextureWrap::Clamp => 33071,
        TextureWrap::Mirror => 33648,
    };
    let (mag, min) = match (s.filter, s.mipmaps) {
        (TextureFilter::Nearest, true) => (9728, 9984),
        (TextureFilter::Nearest, false) => (9728, 9728),
        (TextureFilter::Linear, true) => (9729, 9987),
        (TextureFilter::Linear, false) => (9729, 9729),
    };
    json!({ "magFilter": mag, "minFilter": min, "wrapS": wrap, "wrapT": wrap })
}

/// A `.glb` of `json` and `bin` (glTF 2.0 §4.4).
pub fn glb(json: &Value, bin: &[u8]) -> Vec<u8> {
    let mut j = serde_json::to_vec(json).unwrap_or_default();
    while !j.len().is_multiple_of(4) {
        j.push(b' ');
    }
    let mut b = bin.to_vec();
    while !b.len().is_multiple_of(4) {
        b.push(0);
    }
    let total = 12 + 8 + j.len() + if b.is_empty() { 0 } else { 8 + b.len() };
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(j.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&j);
    if !b.is_empty() {
        out.extend_from_slice(&(b.len() as u32).to_le_bytes());
        out.extend_from_slice(b"BIN\0");
        out.extend_from_slice(&b);
    }
    out
}

/// What [`write_scene`] wrote.
#[derive(Debug, Default)]
pub struct Exported {
    pub meshes: usize,
    pub triangles: usize,
    pub notes: Vec<String>,
}

/// The glTF document (JSON and binary chunk) of what `scene` draws.
pub fn write_scene(scene: &SceneGraph) -> Result<(Value, Vec<u8>, Exported)> {
    let mut w = Writer::default();
    let mut report = Exported::default();
    // Ultraport's Z-up back to glTF's Y-up.
    let to_y_up = DMat4::from_quat(DQuat::from_rotation_x(-std::f64::consts::FRAC_PI_2));
    for d in scene.extract_drawables() {
        let Some(SgNodeDesc::Primitives(original)) =
            scene.node(d.primitives).and_then(|n| n.desc())
        else {
            continue;
        };
        // A normal-mapped material needs tangents: the ones Specus draws it with (MikkTSpace, for
        // the UV set the normal map samples).
        let normal_set = d
            .texture_roles
            .iter()
            .zip(&d.texture_uvs)
            .find(|(r, _)| matches!(r, ermes::TextureRole::Normal { .. }))
            .map(|(_, uv)| uv.set);
        let surface = original.topology == ermes::Topology::Triangles;
        let (tangent_desc, tangents) = match normal_set {
            Some(set) if surface && uv_set(original, set).len() == original.positions.len() => {
                let (desc, t) = specus::render::with_tangents(original, set);
                (Some(desc), t)
            }
            _ => (None, Vec::new()),
        };
        let p = tangent_desc.as_ref().unwrap_or(original);
        if p.positions.is_empty() || p.indices.is_empty() {
            continue;
        }
        let world = to_y_up * d.world;
        let normal_m = DMat3::from_mat4(world).inverse().transpose();
        let positions: Vec<f32> = p
            .positions
            .iter()
            .flat_map(|v| {
                let q = world.transform_point3(DVec3::from(v.map(f64::from)));
                [q.x as f32, q.y as f32, q.z as f32]
            })
            .collect();
        if positions.iter().any(|x| !x.is_finite()) {
            bail!(
                "mesh node {}: a vertex is not finite in world space",
                d.mesh.0
            );
        }
        let mut attributes = json!({ "POSITION": w.floats(&positions, 3, true) });
        // Lines and points may have zero normals (lit facing the viewer), which glTF has no
        // word for: their NORMAL is written only when every one has a direction.
        let directed = surface || p.normals.iter().all(|n| n.iter().any(|&x| x != 0.0));
        if p.normals.len() == p.positions.len() && directed {
            let normals: Vec<f32> = p
                .normals
                .iter()
                .flat_map(|n| {
                    let m = (normal_m * DVec3::from(n.map(f64::from))).normalize_or(DVec3::Y);
                    [m.x as f32, m.y as f32, m.z as f32]
                })
                .collect();
            attributes["NORMAL"] = json!(w.floats(&normals, 3, false));
        }
        if tangents.len() == p.positions.len() && tangents.iter().all(|t| t[3] != 0.0) {
            let linear = DMat3::from_mat4(world);
            let flip = if linear.determinant() < 0.0 {
                -1.0
            } else {
                1.0
            };
            let ts: Vec<f32> = tangents
                .iter()
                .flat_map(|t| {
                    let v = (linear * DVec3::from([t[0], t[1], t[2]].map(f64::from)))
                        .normalize_or(DVec3::X);
                    [v.x as f32, v.y as f32, v.z as f32, t[3].signum() * flip]
                })
                .collect();
            attributes["TANGENT"] = json!(w.floats(&ts, 4, false));
        }
        // The UV sets the textures sample (glTF's TEXCOORD_0 and TEXCOORD_1).
        for set in 0..ermes::UV_SETS {
            let uvs = uv_set(p, set);
            let sampled =
                set == 0 && !d.textures.is_empty() || d.texture_uvs.iter().any(|u| u.set == set);
            if uvs.len() == p.positions.len() && sampled {
                attributes[format!("TEXCOORD_{set}")] = json!(w.floats(&uvs.concat(), 2, false));
            }
        }
        if p.colors.len() == p.positions.len() {
            let colors: Vec<f32> = p
                .colors
                .iter()
                .flat_map(|c| c.map(|x| x.clamp(0.0, 1.0)))
                .collect();
            attributes["COLOR_0"] = json!(w.floats(&colors, 4, false));
        }
        let texture = match d.texture.and_then(|t| Some((t, scene.node(t)?.desc()?))) {
            Some((t, SgNodeDesc::Texture(desc))) if desc.width > 0 && desc.height > 0 => {
                Some((w.texture(u64::from(t.0), desc)?, desc.uv))
            }
            Some((t, _)) => {
                report.notes.push(format!(
                    "mesh node {}: texture node {} is not an image (a live view or canvas); not written",
                    d.mesh.0, t.0
                ));
                None
            }
            None => None,
        };
        let mut maps = Vec::new();
        for (&t, &role) in d.textures.iter().zip(&d.texture_roles) {
            if role == ermes::TextureRole::Color {
                continue;
            }
            if let Some(SgNodeDesc::Texture(desc)) = scene.node(t).and_then(|n| n.desc()) {
                maps.push((w.texture(u64::from(t.0), desc)?, role, desc.uv));
            }
        }
        let material = w.material(&d.material_desc, texture, &maps);
        let indices = w.indices(&p.indices);
        let mut primitive = json!({
            "attributes": attributes, "indices": indices, "material": material });
        // glTF's modes: 0 points, 1 lines, 4 triangles (the default, left out).
        match p.topology {
            ermes::Topology::Triangles => report.triangles += p.indices.len() / 3,
            ermes::Topology::Lines => primitive["mode"] = json!(1),
            ermes::Topology::Points => primitive["mode"] = json!(0),
        }
        w.meshes.push(json!({ "primitives": [primitive] }));
        w.nodes.push(json!({ "mesh": w.meshes.len() - 1 }));
        report.meshes += 1;
    }
    if report.meshes == 0 {
        bail!("the scene draws nothing");
    }
    let doc = w.document();
    Ok((doc, w.bin, report))
}

pub fn export(args: &ExportArgs) -> Result<()> {
    if !args.time.is_finite() || args.time < 0.0 {
        bail!("--time {} must be finite and >= 0", args.time);
    }
    let path = crate::legion_cmd::db_path(args.db.as_ref())?;
    let qualified = &args.tabula;
    let (tabularium, serial) = crate::stored_channel::load_tabula(&path, qualified)?;
    // Ticks at 10 per second up to --time, as a playback would have run them.
    let fps = 10.0;
    let budget = nucleus::generation::MachineProbe::host().budget();
    let (mut session, startup) = Session::start_tabula(
        tabularium,
        serial,
        qualified,
        fps,
        budget,
        psaltria::Tier::Interpreter,
    )?;
    session.apply(None, &startup)?;
    let last = (args.time * fps).round() as u64;
    for frame in 0..=last {
        let mut tick = session.tick_for(frame);
        if frame == last {
            tick.time_s = args.time;
        }
        let produced = session.tick(tick)?;
        session.apply(Some(frame), &produced)?;
    }
    let (doc, bin, report) = write_scene(&session.scene)
        .with_context(|| format!("exporting {qualified} at t = {} s", args.time))?;
    let bytes = glb(&doc, &bin);
    std::fs::write(&args.out, &bytes).with_context(|| format!("writing {}", args.out.display()))?;
    println!(
        "exported {qualified} at t = {} s to {}: {} mesh(es), {} triangle(s), {} material(s), {} texture(s), {} bytes",
        args.time,
        args.out.display(),
        report.meshes,
        report.triangles,
        doc["materials"].as_array().map_or(0, Vec::len),
        doc["textures"].as_array().map_or(0, Vec::len),
        bytes.len()
    );
    for note in &report.notes {
        println!("  note: {note}");
    }
    Ok(())
}
