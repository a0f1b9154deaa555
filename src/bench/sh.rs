//! `ultraport bench sh`: shadowed SH transfer (`specus::sh::shadowed`, order 4) at surface points of
//! the Cornell box and the city block of `bench shadows`, error against time for each way of placing
//! samples.
//!
//! Per scene (the Cornell box and the city block of `bench shadows`, and FlightHelmet), receiver points are drawn by a seeded generator (a triangle uniformly, a point
//! uniformly in it, its face normal; 64 points, `--quick` 16). The reference transfer of each point
//! uses 65 536 jittered samples (`--quick` 16 384). Then for each sampling (jittered strata,
//! Hammersley with a random shift, independent uniform points) and sample count (64 to 4096) the
//! transfer of every point is computed again with another seed, timed in thread CPU time:
//! - `<scene>.<sampling>.<n>.rms_rel_error_pct`: `100 · √(Σ|T - T_ref|²) / √(Σ|T_ref|²)` over the
//!   points (the reference's own error, about a quarter of the 4096-sample jittered figure, is not
//!   subtracted); target under 1% at 4096 samples;
//! - `<scene>.<sampling>.<n>.ms_per_point` (the sample set prepared beforehand, as the precompute
//!   prepares a few sets for all its vertices: `specus::sh::HemisphereSet`);
//! - `<scene>.any_hit_mrays_per_s`: the shadow rays of the jittered 4096-sample run per second, one
//!   core (each ray's SH evaluation included: this is the transfer's throughput, not the BVH's
//!   alone); `<scene>.closest_hit_mrays_per_s`: as many rays through `closest_hit`, the sample set's
//!   directions turned into the hemisphere of the normal.
//!
//! The table and a PNG plot of error against seconds per point go beside the JSON. Then the
//! progressive precompute of a 100 000-vertex city, on one and on all cores (`sh_bake.rs`), and the
//! same city started through a fresh renderer in the viewer's progressive mode (`sh_start.rs`).
//! The imported FlightHelmet (`sh_model.rs`: imported, its view started by the Nucleus) is a third
//! scene of both parts: `flight_helmet.<sampling>.<n>.*` and `flight_helmet.bake.*`, with
//! `flight_helmet.world_to_first_shaded_s` (from loading its view to every vertex shaded).

use std::collections::BTreeMap;

use anyhow::{Result, anyhow};
use glam::{DVec3, Vec3};
use plotters::prelude::*;
use specus::raycast::{Bvh, Ray};
use specus::sh::{HemisphereSet, Sampling, samples, shadowed, shadowed_in};

use super::Report;
use super::shadow_scenes::scenes;

const ORDER: usize = 4;

/// The imported model's name in the metrics.
const HELMET: &str = "flight_helmet";

/// A measured scene: its name and world triangles.
struct Scene<'a> {
    name: &'a str,
    triangles: &'a [[Vec3; 3]],
}
const COUNTS: [usize; 4] = [64, 256, 1024, 4096];
const SAMPLINGS: [(Sampling, &str); 3] = [
    (Sampling::Jittered, "jittered"),
    (Sampling::Hammersley, "hammersley"),
    (Sampling::Uniform, "uniform"),
];

/// A seeded generator (xorshift64*).
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `count` receiver points of `tris`: (point, unit face normal).
fn receivers(tris: &[[Vec3; 3]], count: usize, seed: u64) -> Vec<(DVec3, DVec3)> {
    let mut rng = Rng(seed | 1);
    let mut out = Vec::with_capacity(count);
    while out.len() < count && !tris.is_empty() {
        let t = tris[((rng.unit() * tris.len() as f64) as usize).min(tris.len() - 1)];
        let [a, b, c] = t.map(|v| v.as_dvec3());
        let n = (b - a).cross(c - a);
        if n.length() < 1e-12 {
            continue;
        }
        let (mut u, mut v) = (rng.unit(), rng.unit());
        if u + v > 1.0 {
            (u, v) = (1.0 - u, 1.0 - v);
        }
        out.push((a + (b - a) * u + (c - a) * v, n.normalize()));
    }
    out
}

fn squared_norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum()
}

pub fn run(quick: bool) -> Result<Report> {
    let mut report = Report::new("sh", quick);
    let (points, reference_samples) = if quick { (16, 16_384) } else { (64, 65_536) };
    // Lifted off the surface by a millimetre against self-intersection.
    let lift = 1e-3;
    let dir = super::TempDir::new("sh")?;
    let helmet = super::sh_model::flight_helmet(&dir.0)?;
    let mut list: Vec<(&str, Vec<[Vec3; 3]>)> = scenes(1)
        .into_iter()
        .filter(|s| matches!(s.name, "cornell_box" | "city_block"))
        .map(|s| (s.name, s.triangles))
        .collect();
    match &helmet {
        Some(h) => list.push((HELMET, h.triangles.clone())),
        None => report.notes.push(format!(
            "{HELMET} left out: no model at {}",
            super::sh_model::model().display()
        )),
    }
    for (name, triangles) in &list {
        let s = Scene { name, triangles };
        let bvh = Bvh::build(s.triangles).map_err(|e| anyhow!("{}: {e}", s.name))?;
        let pts = receivers(s.triangles, points, 0x5348_0000 + s.triangles.len() as u64);
        let reference: Vec<Vec<f64>> = pts
            .iter()
            .enumerate()
            .map(|(i, &(p, n))| {
                let set = samples(Sampling::Jittered, reference_samples, 1_000_000 + i as u64);
                shadowed(ORDER, p, n, &bvh, &set, lift)
            })
            .collect();
        let ref_norm: f64 = reference
            .iter()
            .map(|t| squared_norm(t))
            .sum::<f64>()
            .sqrt();
        for (sampling, name) in SAMPLINGS {
            for n in COUNTS {
                let sets: Vec<_> = (0..pts.len())
                    .map(|i| samples(sampling, n, i as u64))
                    .collect();
                // Prepared as the precompute prepares them (once per set, not per point).
                let prepared: Vec<HemisphereSet> =
                    sets.iter().map(|s| HemisphereSet::new(ORDER, s)).collect();
                let clock = cpu_time::ThreadTime::now();
                let got: Vec<Vec<f64>> = pts
                    .iter()
                    .zip(&prepared)
                    .map(|(&(p, nrm), set)| shadowed_in(set, p, nrm, &bvh, lift))
                    .collect();
                let secs = clock.elapsed().as_secs_f64();
                let err: f64 = got
                    .iter()
                    .zip(&reference)
                    .map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum::<f64>())
                    .sum::<f64>()
                    .sqrt();
                let pct = 100.0 * err / ref_norm;
                let ms = 1e3 * secs / pts.len() as f64;
                report.metric(&format!("{}.{name}.{n}.rms_rel_error_pct", s.name), pct);
                report.metric(&format!("{}.{name}.{n}.ms_per_point", s.name), ms);
                let mut row = BTreeMap::new();
                row.insert("scene".into(), serde_json::json!(s.name));
                row.insert("sampling".into(), serde_json::json!(name));
                row.insert("samples".into(), serde_json::json!(n));
                row.insert("ms_per_point".into(), serde_json::json!(ms));
                row.insert("rms_rel_error_pct".into(), serde_json::json!(pct));
                report.table.push(row);
                if sampling == Sampling::Jittered && n == 4096 {
                    let rays = (pts.len() * sets[0].len()) as f64;
                    report.metric(
                        &format!("{}.any_hit_mrays_per_s", s.name),
                        rays / secs / 1e6,
                    );
                    // The same directions (about each normal) through closest_hit.
                    let clock = cpu_time::ThreadTime::now();
                    let mut hits = 0usize;
                    for (&(p, nrm), set) in pts.iter().zip(&sets) {
                        let o = (p + nrm * lift).as_vec3();
                        for smp in set {
                            let d = if smp.dir.dot(nrm) < 0.0 {
                                -smp.dir
                            } else {
                                smp.dir
                            };
                            let ray = Ray::new(o, d.as_vec3());
                            hits +=
                                usize::from(bvh.closest_hit(&ray, 0.0, f32::INFINITY).is_some());
                        }
                    }
                    let secs = clock.elapsed().as_secs_f64();
                    report.metric(
                        &format!("{}.closest_hit_mrays_per_s", s.name),
                        rays / secs / 1e6,
                    );
                    report.metric(&format!("{}.closest_hit_hit", s.name), hits as f64 / rays);
                }
            }
        }
        report.notes.push(format!(
            "{}: {} triangles, {} points, reference {} jittered samples each",
            s.name,
            s.triangles.len(),
            pts.len(),
            reference_samples
        ));
    }
    super::sh_bake::run(&mut report, quick)?;
    super::sh_start::run(&mut report, quick)?;
    if let Some(h) = helmet {
        super::sh_bake::run_model(&mut report, HELMET, h.meshes, h.startup_s, quick);
    }
    report.markdown = Some(markdown(&report));
    report.plot = Some(plot(&report)?);
    Ok(report)
}

fn field<'a>(row: &'a BTreeMap<String, serde_json::Value>, k: &str) -> &'a serde_json::Value {
    row.get(k).unwrap_or(&serde_json::Value::Null)
}

fn markdown(r: &Report) -> String {
    let mut md = String::from(
        "| scene | sampling | samples | ms per point | RMS relative error % |\n|---|---|---|---|---|\n",
    );
    for row in &r.table {
        md += &format!(
            "| {} | {} | {} | {:.3} | {:.3} |\n",
            field(row, "scene").as_str().unwrap_or(""),
            field(row, "sampling").as_str().unwrap_or(""),
            field(row, "samples"),
            field(row, "ms_per_point").as_f64().unwrap_or(f64::NAN),
            field(row, "rms_rel_error_pct").as_f64().unwrap_or(f64::NAN),
        );
    }
    md += "\n| precompute (city `bake.*`, imported model `flight_helmet.bake.*`) | value |\n|---|---|\n";
    for (k, v) in r.metrics.iter().filter(|(k, _)| {
        k.starts_with("bake.")
            || k.contains(".bake.")
            || k.ends_with(".world_to_first_shaded_s")
            || k.ends_with(".startup_s")
    }) {
        md += &format!("| {k} | {v:.3} |\n");
    }
    md
}

/// Error against time per point, one panel per scene, one line per sampling.
fn plot(r: &Report) -> Result<Vec<u8>> {
    const SIZE: (u32, u32) = (1800, 600);
    super::shadow_plot::register_font()?;
    let e = |e| anyhow!("plotting: {e:?}");
    let mut buf = vec![255u8; (SIZE.0 * SIZE.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, SIZE).into_drawing_area();
        root.fill(&WHITE).map_err(e)?;
        let names: Vec<&str> = ["cornell_box", "city_block", HELMET]
            .into_iter()
            .filter(|n| {
                r.table
                    .iter()
                    .any(|row| field(row, "scene").as_str() == Some(n))
            })
            .collect();
        let panels = root.split_evenly((1, names.len().max(1)));
        for (panel, scene) in panels.iter().zip(names) {
            let rows: Vec<_> = r
                .table
                .iter()
                .filter(|row| field(row, "scene").as_str() == Some(scene))
                .collect();
            let xs: Vec<f64> = rows
                .iter()
                .filter_map(|row| field(row, "ms_per_point").as_f64())
                .collect();
            let ys: Vec<f64> = rows
                .iter()
                .filter_map(|row| field(row, "rms_rel_error_pct").as_f64())
                .collect();
            let range = |v: &[f64]| {
                let lo = v.iter().copied().fold(f64::INFINITY, f64::min).max(1e-6);
                let hi = v.iter().copied().fold(0.0, f64::max).max(lo * 10.0);
                (lo / 1.5)..(hi * 1.5)
            };
            let mut chart = ChartBuilder::on(panel)
                .caption(scene, ("sans-serif", 22))
                .margin(14)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(range(&xs).log_scale(), range(&ys).log_scale())
                .map_err(e)?;
            chart
                .configure_mesh()
                .x_desc("ms per point (one core)")
                .y_desc("RMS relative transfer error, %")
                .label_style(("sans-serif", 13))
                .draw()
                .map_err(e)?;
            for (k, (_, name)) in SAMPLINGS.iter().enumerate() {
                let line: Vec<(f64, f64)> = rows
                    .iter()
                    .filter(|row| field(row, "sampling").as_str() == Some(name))
                    .filter_map(|row| {
                        Some((
                            field(row, "ms_per_point").as_f64()?,
                            field(row, "rms_rel_error_pct").as_f64()?,
                        ))
                    })
                    .collect();
                let colour = Palette99::pick(k).to_rgba();
                chart
                    .draw_series(LineSeries::new(line.clone(), colour.stroke_width(2)))
                    .map_err(e)?
                    .label(*name)
                    .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], colour));
                chart
                    .draw_series(line.iter().map(|&p| Circle::new(p, 4, colour.filled())))
                    .map_err(e)?;
            }
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .label_font(("sans-serif", 14))
                .draw()
                .map_err(e)?;
        }
        root.present().map_err(e)?;
    }
    super::shadow_plot::encode_png(buf, SIZE)
}
