//! The imported model of `ultraport bench sh`: the Khronos FlightHelmet (vendored in
//! `tests/assets/gltf`, or `ULTRAPORT_GLTF_ASSETS`) through the path users run — `ultraport
//! import` into a fresh store, its view tabula started by the Nucleus, its scene-graph messages
//! applied to a Specus scene graph — and then its drawables as the precompute sees them: world
//! triangles for the transfer-error measurement and bake meshes (positions, normals, albedo) for
//! the bake timing, as `render/sh_lighting.rs` derives them.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use glam::{DMat3, DVec3, Vec3};
use specus::sh::BakeMesh;

/// The model file (see the module doc).
pub fn model() -> PathBuf {
    std::env::var_os("ULTRAPORT_GLTF_ASSETS")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/assets/gltf"))
        .join("FlightHelmet/FlightHelmet.gltf")
}

/// The imported model's world triangles and bake meshes (`None`: no model file).
pub struct ImportedModel {
    pub triangles: Vec<[Vec3; 3]>,
    pub meshes: Vec<BakeMesh>,
    /// Seconds from loading the view from the store to its bake meshes: the Nucleus' start, the
    /// start-up messages applied, the drawables extracted.
    pub startup_s: f64,
}

/// Imports the model into a store in `dir` and plays its view's start-up (see the module doc).
pub fn flight_helmet(dir: &Path) -> Result<Option<ImportedModel>> {
    let model = model();
    if !model.is_file() {
        return Ok(None);
    }
    let db = dir.join("sh-model.redb");
    std::fs::remove_file(&db).ok();
    crate::import_cmd::import_into(&model, None, &db)?;
    let serial = tabularium::legion::serial_for("FlightHelmet", "View");
    let started = std::time::Instant::now();
    let (store, _) = tabularium::Store::open_read_only_repairing(&db)?;
    let tabularium = store
        .tabularium_for(serial)
        .context("loading FlightHelmet/View")?;
    drop(store);
    let budget = nucleus::generation::MachineProbe::host().budget();
    let (mut session, startup) = ultraport::session::Session::start_tabula(
        tabularium,
        serial,
        "FlightHelmet/View",
        2.0,
        budget,
        psaltria::Tier::Interpreter,
    )?;
    session.apply(None, &startup)?;
    let mut out = ImportedModel {
        triangles: Vec::new(),
        meshes: Vec::new(),
        startup_s: 0.0,
    };
    for d in session.scene.extract_drawables() {
        let Some(ermes::SgNodeDesc::Primitives(p)) =
            session.scene.node(d.primitives).and_then(|n| n.desc())
        else {
            continue;
        };
        let normal = DMat3::from_mat4(d.world).inverse().transpose();
        let positions: Vec<DVec3> = p
            .positions
            .iter()
            .map(|v| d.world.transform_point3(DVec3::from(v.map(f64::from))))
            .collect();
        for t in p.indices.chunks_exact(3) {
            let v = [t[0], t[1], t[2]].map(|i| positions.get(i as usize).copied());
            if let [Some(a), Some(b), Some(c)] = v {
                out.triangles.push([a.as_vec3(), b.as_vec3(), c.as_vec3()]);
            }
        }
        let [r, g, b, _] = d.material_desc.diffuse.map(f64::from);
        out.meshes.push(BakeMesh {
            normals: p
                .normals
                .iter()
                .map(|n| (normal * DVec3::from(n.map(f64::from))).normalize_or_zero())
                .collect(),
            positions,
            indices: p.indices.clone(),
            albedo: [r, g, b].map(|c| c.clamp(0.0, 1.0)),
        });
    }
    out.startup_s = started.elapsed().as_secs_f64();
    Ok(Some(out))
}
