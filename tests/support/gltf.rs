//! Small glTF models made by the tests: a `.glb` with one binary buffer, built from meshes, materials,
//! embedded images, nodes and `KHR_lights_punctual` lights, for import tests that need a known model
//! (or a broken one).

use serde_json::{Value, json};

/// A model being built; [`Model::glb`] writes it.
#[derive(Debug, Default)]
pub struct Model {
    pub bin: Vec<u8>,
    pub views: Vec<Value>,
    pub accessors: Vec<Value>,
    pub meshes: Vec<Value>,
    pub materials: Vec<Value>,
    pub images: Vec<Value>,
    pub textures: Vec<Value>,
    pub nodes: Vec<Value>,
    /// `KHR_lights_punctual` lights (`extensions.KHR_lights_punctual.lights`).
    pub lights: Vec<Value>,
    /// `animations`, each `{ "channels": [...], "samplers": [...] }`.
    pub animations: Vec<Value>,
}

fn f32s(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

impl Model {
    /// Appends `bytes` (4-byte aligned) as a buffer view; its index.
    pub fn view(&mut self, bytes: &[u8]) -> usize {
        while !self.bin.len().is_multiple_of(4) {
            self.bin.push(0);
        }
        self.views.push(json!({
            "buffer": 0, "byteOffset": self.bin.len(), "byteLength": bytes.len()
        }));
        self.bin.extend_from_slice(bytes);
        self.views.len() - 1
    }

    fn accessor(&mut self, a: Value) -> usize {
        self.accessors.push(a);
        self.accessors.len() - 1
    }

    /// A mesh of one indexed triangle-list primitive; `uvs` may be empty. Its index.
    pub fn mesh(
        &mut self,
        positions: &[[f32; 3]],
        uvs: &[[f32; 2]],
        indices: &[u32],
        material: Option<usize>,
    ) -> usize {
        let (mut lo, mut hi) = ([f32::MAX; 3], [f32::MIN; 3]);
        for p in positions {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let pv = self.view(&f32s(&positions.concat()));
        let pa = self.accessor(json!({
            "bufferView": pv, "componentType": 5126, "count": positions.len(), "type": "VEC3",
            "min": lo, "max": hi
        }));
        let iv = self.view(
            &indices
                .iter()
                .flat_map(|i| i.to_le_bytes())
                .collect::<Vec<u8>>(),
        );
        let ia = self.accessor(json!({
            "bufferView": iv, "componentType": 5125, "count": indices.len(), "type": "SCALAR"
        }));
        let mut attributes = json!({ "POSITION": pa });
        if !uvs.is_empty() {
            let uv = self.view(&f32s(&uvs.concat()));
            let ua = self.accessor(json!({
                "bufferView": uv, "componentType": 5126, "count": uvs.len(), "type": "VEC2"
            }));
            attributes["TEXCOORD_0"] = json!(ua);
        }
        let mut prim = json!({ "attributes": attributes, "indices": ia });
        if let Some(m) = material {
            prim["material"] = json!(m);
        }
        self.meshes.push(json!({ "primitives": [prim] }));
        self.meshes.len() - 1
    }

    /// Adds float attribute `name` (`type_` `VEC3`, `VEC4`...) of `values` (flattened) to mesh
    /// `mesh`'s first primitive.
    pub fn attribute(
        &mut self,
        mesh: usize,
        name: &str,
        type_: &str,
        values: &[f32],
        count: usize,
    ) {
        let v = self.view(&f32s(values));
        let a = self.accessor(json!({
            "bufferView": v, "componentType": 5126, "count": count, "type": type_
        }));
        self.meshes[mesh]["primitives"][0]["attributes"][name] = json!(a);
    }

    /// A unit quad in the XY plane at `x`, facing +Z, with UVs (v = 0 at the top).
    pub fn quad(&mut self, x: f32, material: Option<usize>) -> usize {
        self.mesh(
            &[
                [x, 0.0, 0.0],
                [x + 1.0, 0.0, 0.0],
                [x + 1.0, 1.0, 0.0],
                [x, 1.0, 0.0],
            ],
            &[[0.0, 1.0], [1.0, 1.0], [1.0, 0.0], [0.0, 0.0]],
            &[0, 1, 2, 0, 2, 3],
            material,
        )
    }

    /// An `n` x `n` grid of vertices (a rippled sheet) as one mesh; its index.
    pub fn grid(&mut self, n: usize, offset: f32) -> usize {
        let mut positions = Vec::with_capacity(n * n);
        let mut uvs = Vec::with_capacity(n * n);
        for j in 0..n {
            for i in 0..n {
                let (u, v) = (i as f32 / (n - 1) as f32, j as f32 / (n - 1) as f32);
                positions.push([u + offset, (u * 7.0 + v * 5.0).sin() * 0.05, v]);
                uvs.push([u, v]);
            }
        }
        let mut indices = Vec::with_capacity((n - 1) * (n - 1) * 6);
        for j in 0..n as u32 - 1 {
            for i in 0..n as u32 - 1 {
                let a = j * n as u32 + i;
                let b = a + n as u32;
                indices.extend([a, b, a + 1, a + 1, b, b + 1]);
            }
        }
        self.mesh(&positions, &uvs, &indices, None)
    }

    /// An axis-aligned box from `lo` to `hi`, four vertices per face (flat normals), faces
    /// counter-clockwise seen from outside. Its index.
    pub fn cuboid(&mut self, lo: [f32; 3], hi: [f32; 3], material: Option<usize>) -> usize {
        let mut positions = Vec::new();
        let mut indices = Vec::new();
        // Each face: the axis it faces along, the sign, and two in-plane axes with u x v = outward.
        for (axis, sign) in [
            (0, 1.0f32),
            (0, -1.0),
            (1, 1.0),
            (1, -1.0),
            (2, 1.0),
            (2, -1.0),
        ] {
            let (u, v) = match (axis, sign > 0.0) {
                (0, true) => (1, 2),
                (0, false) => (2, 1),
                (1, true) => (2, 0),
                (1, false) => (0, 2),
                (_, true) => (0, 1),
                (_, false) => (1, 0),
            };
            let base = positions.len() as u32;
            for (a, b) in [(0, 0), (1, 0), (1, 1), (0, 1)] {
                let mut p = [0.0f32; 3];
                p[axis] = if sign > 0.0 { hi[axis] } else { lo[axis] };
                p[u] = if a == 0 { lo[u] } else { hi[u] };
                p[v] = if b == 0 { lo[v] } else { hi[v] };
                positions.push(p);
            }
            indices.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
        }
        self.mesh(&positions, &[], &indices, material)
    }

    /// A `KHR_lights_punctual` light; its index (for a node's
    /// `"extensions": { "KHR_lights_punctual": { "light": i } }`).
    pub fn light(&mut self, l: Value) -> usize {
        self.lights.push(l);
        self.lights.len() - 1
    }

    /// An image embedded in a buffer view and a texture using it; the texture's index.
    pub fn texture(&mut self, bytes: &[u8], mime: &str) -> usize {
        let v = self.view(bytes);
        self.images
            .push(json!({ "bufferView": v, "mimeType": mime }));
        self.textures
            .push(json!({ "source": self.images.len() - 1 }));
        self.textures.len() - 1
    }

    pub fn material(&mut self, m: Value) -> usize {
        self.materials.push(m);
        self.materials.len() - 1
    }

    /// Adds to animation `anim` (created when it is the next index) a channel moving `path` of
    /// `node` through `values` (3 or 4 floats per key, three times that for CUBICSPLINE) at `times`.
    pub fn channel(
        &mut self,
        anim: usize,
        node: usize,
        path: &str,
        interpolation: &str,
        times: &[f32],
        values: &[f32],
    ) {
        let tv = self.view(&f32s(times));
        let (lo, hi) = (times[0], times[times.len() - 1]);
        let ta = self.accessor(json!({ "bufferView": tv, "componentType": 5126,
            "count": times.len(), "type": "SCALAR", "min": [lo], "max": [hi] }));
        let width = if path == "rotation" { 4 } else { 3 };
        let vv = self.view(&f32s(values));
        let va = self.accessor(json!({ "bufferView": vv, "componentType": 5126,
            "count": values.len() / width, "type": if width == 4 { "VEC4" } else { "VEC3" } }));
        if anim == self.animations.len() {
            self.animations
                .push(json!({ "channels": [], "samplers": [] }));
        }
        let a = &mut self.animations[anim];
        let samplers = a["samplers"].as_array_mut().expect("samplers");
        samplers.push(json!({ "input": ta, "output": va, "interpolation": interpolation }));
        let s = samplers.len() - 1;
        a["channels"]
            .as_array_mut()
            .expect("channels")
            .push(json!({ "sampler": s, "target": { "node": node, "path": path } }));
    }

    pub fn node(&mut self, n: Value) -> usize {
        self.nodes.push(n);
        self.nodes.len() - 1
    }

    /// The glTF JSON, the scene made of `roots`.
    pub fn json(&self, roots: &[usize]) -> Value {
        let mut j = json!({
            "asset": { "version": "2.0", "generator": "ultraport tests" },
            "scene": 0,
            "scenes": [ { "nodes": roots } ],
            "nodes": self.nodes,
            "meshes": self.meshes,
            "buffers": [ { "byteLength": self.bin.len() } ],
            "bufferViews": self.views,
            "accessors": self.accessors,
        });
        for (key, list) in [
            ("materials", &self.materials),
            ("images", &self.images),
            ("textures", &self.textures),
            ("animations", &self.animations),
        ] {
            if !list.is_empty() {
                j[key] = json!(list);
            }
        }
        if !self.lights.is_empty() {
            j["extensionsUsed"] = json!(["KHR_lights_punctual"]);
            j["extensions"] = json!({ "KHR_lights_punctual": { "lights": self.lights } });
        }
        j
    }

    /// The `.glb` of [`json`](Self::json) with its binary chunk.
    pub fn glb(&self, roots: &[usize]) -> Vec<u8> {
        glb(&self.json(roots), &self.bin)
    }
}

/// A `.glb` of `json` and `bin`.
pub fn glb(json: &Value, bin: &[u8]) -> Vec<u8> {
    let mut j = serde_json::to_vec(json).expect("json");
    while !j.len().is_multiple_of(4) {
        j.push(b' ');
    }
    let mut b = bin.to_vec();
    while !b.len().is_multiple_of(4) {
        b.push(0);
    }
    let mut out = b"glTF".to_vec();
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&((12 + 8 + j.len() + 8 + b.len()) as u32).to_le_bytes());
    out.extend_from_slice(&(j.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&j);
    out.extend_from_slice(&(b.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&b);
    out
}

/// An image encoded as PNG or JPEG.
pub fn encode(img: &image::RgbaImage, format: image::ImageFormat) -> Vec<u8> {
    let mut out = std::io::Cursor::new(Vec::new());
    match format {
        image::ImageFormat::Jpeg => image::DynamicImage::ImageRgba8(img.clone())
            .to_rgb8()
            .write_to(&mut out, format),
        _ => img.write_to(&mut out, format),
    }
    .expect("encode image");
    out.into_inner()
}
