//! Fuzzes the glTF importer (with its extensions, animations and cameras): any bytes, as a `.glb` or
//! `.gltf`, must give an import or an
//! `ImportError`, never a panic, a hang or an allocation beyond the limits. External URIs are refused
//! (`NoResources`); the limits are small so that a tiny input cannot ask for gigabytes.
#![no_main]

use std::path::Path;

use libfuzzer_sys::fuzz_target;
use tabularium::import::{ImportLimits, ImportOptions, NoResources, import_slice};

fuzz_target!(|data: &[u8]| {
    let options = ImportOptions {
        legion: None,
        limits: ImportLimits {
            max_accessor_elements: 1 << 16,
            max_total_vertices: 1 << 18,
            max_image_pixels: 1 << 16,
            max_instances: 10_000,
        },
        ..ImportOptions::default()
    };
    if let Ok(import) = import_slice(data, Path::new("fuzz.glb"), &NoResources, &options) {
        // Every mesh item it made decodes again.
        for r in &import.records {
            for d in &r.data {
                if d.kind == tabularium::DataKind::Mesh {
                    assert!(tabularium::import::mesh::decode(&d.bytes).is_ok());
                }
                // Animations become motion items the Nucleus can read.
                if d.kind == tabularium::DataKind::Animation {
                    assert!(tabularium::import::motion::decode(&d.bytes).is_ok());
                }
            }
        }
    }
});
