//! The plot of `bench shadows`: per scene, each technique's misclassified receiver pixels against
//! its frame cost (frame time over the unshadowed frame's), drawn with plotters into a PNG; and what
//! every benchmark plot shares ([`register_font`], [`encode_png`]). The font is DejaVu Sans
//! (`src/bench/fonts/`, with its licence).

use std::collections::BTreeMap;

use anyhow::{Result, anyhow};
use plotters::prelude::*;

use super::Report;

const FONT: &[u8] = include_bytes!("fonts/DejaVuSans.ttf");
const SIZE: (u32, u32) = (1500, 1000);
/// Misclassification below this is drawn at it (the axis is logarithmic).
const FLOOR: f64 = 1e-3;

fn num(row: &BTreeMap<String, serde_json::Value>, k: &str) -> f64 {
    row.get(k)
        .and_then(serde_json::Value::as_f64)
        .unwrap_or(f64::NAN)
}

fn text<'a>(row: &'a BTreeMap<String, serde_json::Value>, k: &str) -> &'a str {
    row.get(k).and_then(|v| v.as_str()).unwrap_or("")
}

/// Registers the plots' font as plotters' "sans-serif".
pub fn register_font() -> Result<()> {
    plotters::style::register_font("sans-serif", FontStyle::Normal, FONT)
        .map_err(|_| anyhow!("the plot font does not load"))
}

/// A plotters RGB buffer of `size` as PNG bytes.
pub fn encode_png(buf: Vec<u8>, size: (u32, u32)) -> Result<Vec<u8>> {
    let img = image::RgbImage::from_raw(size.0, size.1, buf)
        .ok_or_else(|| anyhow!("the plot buffer does not match its size"))?;
    let mut png = Vec::new();
    image::DynamicImage::ImageRgb8(img)
        .write_to(&mut std::io::Cursor::new(&mut png), image::ImageFormat::Png)
        .map_err(|e| anyhow!("encoding the plot: {e}"))?;
    Ok(png)
}

/// The PNG of the report's table.
pub fn plot(r: &Report) -> Result<Vec<u8>> {
    register_font()?;
    let mut scenes: Vec<&str> = Vec::new();
    for row in &r.table {
        let s = text(row, "scene");
        if !scenes.contains(&s) {
            scenes.push(s);
        }
    }
    let mut buf = vec![255u8; (SIZE.0 * SIZE.1 * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, SIZE).into_drawing_area();
        let e = |e| anyhow!("plotting: {e:?}");
        root.fill(&WHITE).map_err(e)?;
        let panels = root.split_evenly((2, 3));
        for (panel, scene) in panels.iter().zip(&scenes) {
            let rows: Vec<_> = r
                .table
                .iter()
                .filter(|row| text(row, "scene") == *scene && text(row, "technique") != "none")
                .collect();
            let x_max = rows
                .iter()
                .map(|row| num(row, "cost_ratio"))
                .filter(|x| x.is_finite())
                .fold(1.0f64, f64::max)
                * 1.1;
            let y_max = rows
                .iter()
                .map(|row| num(row, "misclassified_pct"))
                .filter(|y| y.is_finite())
                .fold(1.0f64, f64::max)
                * 2.0;
            let mut chart = ChartBuilder::on(panel)
                .caption(*scene, ("sans-serif", 22))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(0.9f64..x_max, (FLOOR..y_max).log_scale())
                .map_err(|e| anyhow!("plotting: {e:?}"))?;
            chart
                .configure_mesh()
                .x_desc("frame time / unshadowed frame")
                .y_desc("misclassified receiver pixels, %")
                .label_style(("sans-serif", 13))
                .draw()
                .map_err(|e| anyhow!("plotting: {e:?}"))?;
            for (i, row) in rows.iter().enumerate() {
                let name = text(row, "technique").to_string();
                let at = (
                    num(row, "cost_ratio"),
                    num(row, "misclassified_pct").max(FLOOR),
                );
                if !(at.0.is_finite() && at.1.is_finite()) {
                    continue;
                }
                let colour = Palette99::pick(i).to_rgba();
                let peer = name.ends_with("_default") && name != "default";
                let style = if name == "default" {
                    RED.filled()
                } else if peer {
                    BLUE.filled()
                } else {
                    colour.filled()
                };
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at(at)
                            + Circle::new((0, 0), 5, style)
                            + Text::new(name, (7, -7), ("sans-serif", 12)),
                    ))
                    .map_err(|e| anyhow!("plotting: {e:?}"))?;
            }
        }
        root.present().map_err(e)?;
    }
    encode_png(buf, SIZE)
}
