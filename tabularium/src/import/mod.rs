//! glTF 2.0 import: a model becomes tabulae (seed ch. 7, the Extractor and its LSG files, with glTF
//! in the role of VRML/3DS).
//!
//! A `.gltf` (with external or `data:` buffers and images) or `.glb` file is read ([`source`]),
//! validated (gltf-json's checks plus every accessor bound, [`accessor`]) and turned into records:
//!
//! - one **node tabula** per glTF node the scene reaches, `<legion>/N<i>_<name>`: its Carmina C
//!   instances its mesh tabula and its child node tabulae, each in a child cellula with the child's
//!   full transform (`ALI_InstanceCellula`: translation, rotation quaternion, scale — a glTF matrix is
//!   decomposed into these, in f64). The node hierarchy is the cellula hierarchy; a mesh used by
//!   several nodes is one tabula instanced several times (seed T3);
//! - one **mesh tabula** per glTF mesh, `<legion>/M<i>_<name>`: one Data item per drawable primitive
//!   (`p000.umesh`, ... in the mesh format of [`mesh`]) and Carmina C that makes, per primitive, a
//!   mesh node with its material node (built by generated ALI calls, [`material`]) and a primitives
//!   node filled from the Data item (`ALI_SgPrimitivesFromData`);
//! - one **image tabula** per distinct image a material uses, in the catalogue legion `images`,
//!   named by content hash and referenced by serial from every material using it ([`images`]);
//! - the **root tabula** `<legion>/Scene`, the model as a whole: it instances the scene's root nodes,
//!   turned from glTF's Y-up to Ultraport's Z-up ([`scene`]); it creates the model's
//!   `KHR_lights_punctual` lights in its cellula, so that they light the whole model, and a shadower
//!   for the first directional light, the sun ([`lights`]); its Interface records the source file,
//!   the Z-up bounding box and, with lights, their count and the sun's direction;
//! - a **view tabula** `<legion>/View` that plays the model: an ambient light, a sun (unless the
//!   model has its own) and a camera framing the bounding box (orbiting slowly with time), and the
//!   root tabula instanced at the origin; with [`ImportOptions::sh`], a lighter on its cellula
//!   lights the model by spherical harmonics (shadowed sky and sun) instead of the ambient light.
//!
//! Every record references the tabulae its code names, so loading the view (or the root) from the
//! store with everything it references gives all the Nucleus needs. [`Import::store`] writes all
//! records, the legion's membership and its header `<legion>.h` in **one** redb transaction: a failed
//! or interrupted import leaves the store as it was. Nothing is written before the whole model has
//! been read and checked; every failure is an [`ImportError`] naming the file and the JSON path.
//!
//! Extensions ([`source::SUPPORTED_EXTENSIONS`]): `KHR_lights_punctual`, `KHR_materials_unlit`,
//! `KHR_materials_emissive_strength`, `KHR_mesh_quantization` (integer and normalized positions,
//! normals and UVs, [`accessor`]), `KHR_texture_transform` (applied to the UVs, [`material`]),
//! `EXT_texture_webp` (decoded and stored as PNG, [`images`]). A model that *requires* any other is
//! refused with [`ImportError::UnsupportedExtension`] naming it; one it merely uses is ignored with
//! a note. With several scenes, [`ImportOptions::scene`] picks one (`ultraport import --scene N`).
//!
//! Node animations become cellula motion ([`animation`]): the node tabula of every node that one
//! animation (the first, or [`ImportOptions::animation`]) moves carries the keys as a Data item in
//! the [`motion`] format and calls `ALI_CellulaAnimate`, so `play` shows it moving.
//!
//! The model's perspective cameras become views of their own, `<legion>/Camera<k>` ([`cameras`]).
//!
//! Points, lines, line strips and loops are imported as point and line-segment lists ([`mesh`]'s
//! topology), drawn one pixel wide by Specus.
//!
//! Not imported (noted in [`ImportStats::notes`]): skins and morph targets; orthographic cameras;
//! material features the scene graph lacks (see [`material`]).

pub mod accessor;
pub mod animation;
pub mod cameras;
pub mod carmina;
pub mod error;
pub mod images;
pub mod keyframes;
pub mod lights;
pub mod material;
pub mod mesh;
pub mod motion;
pub mod primitives;
pub mod scene;
pub mod source;
mod tabulae;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_extensions;
#[cfg(test)]
mod tests_hostile;

use std::path::Path;

pub use error::ImportError;
pub use images::IMAGE_LEGION;
pub use source::{Folder, NoResources, Resources};

use crate::record::Record;
use crate::serial::Serial;

/// Bounds on what one import may build (a model is untrusted input).
#[derive(Debug, Clone)]
pub struct ImportLimits {
    /// Elements of one accessor.
    pub max_accessor_elements: u64,
    /// Vertices of all primitives together.
    pub max_total_vertices: u64,
    /// Pixels of one image.
    pub max_image_pixels: u64,
    /// Cellulae playing the model instances (the Nucleus' default instance limit).
    pub max_instances: u64,
}

impl Default for ImportLimits {
    fn default() -> Self {
        ImportLimits {
            max_accessor_elements: 1 << 26,
            max_total_vertices: 1 << 27,
            max_image_pixels: 8192 * 8192,
            max_instances: 100_000,
        }
    }
}

/// How to import.
#[derive(Debug, Clone, Default)]
pub struct ImportOptions {
    /// The legion of the model's tabulae (default: the file's stem as a C identifier).
    pub legion: Option<String>,
    pub limits: ImportLimits,
    /// Light the view's model by spherical harmonics (a lighter on the view's cellula) instead
    /// of the ambient sky.
    pub sh: Option<ShImport>,
    /// The scene to import (`scenes[N]`); `None`: the model's `scene`, else the first, else every
    /// node without a parent.
    pub scene: Option<usize>,
    /// The animation the view plays (`animations[N]`); `None`: the first, if any.
    pub animation: Option<usize>,
}

/// The lighter of an SH-lit view (`ultraport import --sh`): order 4, shadowed, jittered samples,
/// under a sky graded from a blue zenith to a pale horizon over a dark ground.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ShImport {
    /// Samples per vertex (16..=65536).
    pub samples: u32,
    /// Interreflection bounces (0..=4).
    pub bounces: u32,
    /// The longest edge the lighter lets a triangle keep, as a fraction of the model's bounds:
    /// their diagonal over `divisions` (0: triangles as given; `ALI_SgLighterSubdivide`, seed H9).
    pub divisions: u32,
}

/// What an import found.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ImportStats {
    pub nodes: usize,
    pub meshes: usize,
    /// Drawable primitives (Data items).
    pub primitives: usize,
    pub triangles: u64,
    pub vertices: u64,
    /// Distinct images stored.
    pub images: usize,
    /// Image references that found an image already in the catalogue of this import.
    pub images_shared: usize,
    /// Cellulae playing the view instances.
    pub instances: u64,
    /// KHR_lights_punctual lights the root tabula creates (one per node path to a light node).
    pub lights: usize,
    /// Whether one of them is a directional light, the sun, which casts the model's shadows.
    pub sun: bool,
    /// The view tabulae of the model's own cameras (`<legion>/Camera<k>`), in scene order.
    pub camera_views: Vec<String>,
    /// What was skipped or approximated, one line each.
    pub notes: Vec<String>,
}

/// A model turned into records, not yet stored.
#[derive(Debug, Clone)]
pub struct Import {
    pub legion: String,
    /// The root tabula (`<legion>/Scene`).
    pub root: Serial,
    /// The view tabula (`<legion>/View`).
    pub view: Serial,
    /// Every record: the model legion's, then the catalogue images.
    pub records: Vec<Record>,
    /// `<legion>.h`: the serial constants of the model's tabulae.
    pub header: String,
    /// `images.h` for this import's images (the catalogue legion holds more in a store).
    pub images_header: String,
    /// The model's Z-up bounding box in metres (`None` when nothing is drawn).
    pub bounds: Option<([f64; 3], [f64; 3])>,
    pub stats: ImportStats,
}

/// What [`Import::store`] wrote.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct StoreOutcome {
    /// New versions, as `(serial, version)`.
    pub created: Vec<(Serial, u64)>,
    pub unchanged: usize,
}

/// Imports the model file at `path`; external URIs are read from its folder.
pub fn import_file(path: &Path, options: &ImportOptions) -> Result<Import, ImportError> {
    let bytes = std::fs::read(path).map_err(|source| ImportError::Read {
        file: path.to_path_buf(),
        source,
    })?;
    import_slice(&bytes, path, &Folder(source::model_folder(path)), options)
}

/// Imports a model from its bytes; `file` names it (errors, default legion), `resources` resolves
/// its external URIs.
pub fn import_slice(
    bytes: &[u8],
    file: &Path,
    resources: &dyn Resources,
    options: &ImportOptions,
) -> Result<Import, ImportError> {
    tabulae::build(bytes, file, resources, options)
}

impl Import {
    /// The header of `name` (`<legion>.h` or `images.h`) as this import generates it.
    pub fn header_for(&self, name: &str) -> Option<&str> {
        if name == format!("{}.h", self.legion) {
            Some(&self.header)
        } else if name == format!("{IMAGE_LEGION}.h") {
            Some(&self.images_header)
        } else {
            None
        }
    }

    /// Whether `store` already holds exactly this import (every record as latest, the legion's
    /// membership and header), so that storing it would write nothing. Works on a read-only store.
    pub fn is_stored_in(&self, store: &crate::Store) -> Result<bool, ImportError> {
        let (own, others): (Vec<Record>, Vec<Record>) = self
            .records
            .iter()
            .cloned()
            .partition(|r| r.legion == self.legion);
        if !store.legion_unchanged(&self.legion, &self.header, &own)? {
            return Ok(false);
        }
        let legions = store.legions()?;
        let snap = store.snapshot()?;
        for r in &others {
            let member = legions
                .get(&r.legion)
                .is_some_and(|m| m.contains(&r.serial));
            let same = snap
                .get(r.serial, crate::Version::Latest)?
                .is_some_and(|l| l.same_content(r));
            if !(member && same) {
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// Writes the import in one transaction (module doc). A serial already used by a tabula of another
    /// name is refused before anything is written.
    pub fn store(&self, store: &crate::Store) -> Result<StoreOutcome, ImportError> {
        let snap = store.snapshot()?;
        for r in &self.records {
            if let Some(old) = snap.get(r.serial, crate::Version::Latest)?
                && (old.legion != r.legion || old.name != r.name)
            {
                return Err(ImportError::SerialCollision {
                    new: r.qualified_name(),
                    existing: old.qualified_name(),
                    serial: r.serial,
                });
            }
        }
        drop(snap);
        let outcome = store.put_import(&self.legion, &self.header, &self.records)?;
        Ok(StoreOutcome {
            created: outcome.created,
            unchanged: outcome.unchanged,
        })
    }
}
