//! The glTF import metric of `ultraport bench tabularium`:
//! - `flighthelmet_import_ms`: `ultraport import` of the Khronos FlightHelmet (`.gltf` with an external
//!   3.2 MB `.bin` and five PNG base-colour images used; 94 722 triangles) into a fresh store: read,
//!   validate, convert, decode the images, compile the 14 generated Carmina sources, and store the 19
//!   records in one durable transaction. Median of 3 (`--quick`) or 5 runs, after one warm-up.
//!
//! The model is read from `ULTRAPORT_GLTF_ASSETS` or `tests/assets/gltf` (the vendored test models);
//! without it the metric is left out, with a note.

use std::path::Path;
use std::time::Instant;

use anyhow::{Result, ensure};

use super::Report;

pub fn run(report: &mut Report, dir: &Path, quick: bool) -> Result<()> {
    let model = crate::bench::sh_model::model();
    if !model.is_file() {
        report.notes.push(format!(
            "flighthelmet_import_ms left out: no model at {}",
            model.display()
        ));
        return Ok(());
    }
    let reps = if quick { 3 } else { 5 };
    let mut times = Vec::with_capacity(reps);
    for i in 0..=reps {
        let db = dir.join(format!("import-{i}.redb"));
        let t = Instant::now();
        let (import, outcome) = crate::import_cmd::import_into(&model, None, &db)?;
        let ms = t.elapsed().as_secs_f64() * 1e3;
        ensure!(
            outcome.created.len() == import.records.len(),
            "a fresh store took only {} of {} records",
            outcome.created.len(),
            import.records.len()
        );
        std::fs::remove_file(&db).ok();
        // The first run warms the file cache and is not counted.
        if i > 0 {
            times.push(ms);
        }
    }
    times.sort_by(f64::total_cmp);
    report.metric("flighthelmet_import_ms", times[times.len() / 2]);
    report.notes.push(format!(
        "flighthelmet_import_ms: median of {reps} imports of {} into fresh stores",
        model.display()
    ));
    Ok(())
}
