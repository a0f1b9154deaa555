//! Draws the four test textures of the seed's test Spatium (spec section 8) with tiny-skia and writes
//! them into the Data portions of channel 1's legion:
//! an alpha cut-out, a reference image with UV marks, a colour grid and a soft bright spot.
//!
//! `cargo run --example make_test_textures [-- OUT_DIR]` (default `channels/001-boxes/zsmpl_library`).

use std::path::PathBuf;

use tiny_skia::{
    Color, FillRule, GradientStop, Paint, PathBuilder, Pixmap, Point, RadialGradient, Rect,
    SpreadMode, Transform,
};

const SIZE: u32 = 128;

fn paint(r: u8, g: u8, b: u8, a: u8) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(r, g, b, a);
    p.anti_alias = true;
    p
}

fn rect(pm: &mut Pixmap, x: f32, y: f32, w: f32, h: f32, p: &Paint<'_>) {
    if let Some(r) = Rect::from_xywh(x, y, w, h) {
        pm.fill_rect(r, p, Transform::identity(), None);
    }
}

/// A leaf-like cut-out: opaque green shape on a fully transparent background.
fn alpha_cutout() -> Pixmap {
    let mut pm = Pixmap::new(SIZE, SIZE).expect("size");
    let s = SIZE as f32;
    let mut pb = PathBuilder::new();
    pb.move_to(s * 0.5, s * 0.06);
    pb.cubic_to(s * 0.95, s * 0.3, s * 0.9, s * 0.75, s * 0.5, s * 0.94);
    pb.cubic_to(s * 0.1, s * 0.75, s * 0.05, s * 0.3, s * 0.5, s * 0.06);
    pb.close();
    if let Some(path) = pb.finish() {
        pm.fill_path(
            &path,
            &paint(40, 150, 60, 255),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
    }
    rect(
        &mut pm,
        s * 0.48,
        s * 0.2,
        s * 0.04,
        s * 0.7,
        &paint(20, 90, 30, 255),
    );
    pm
}

/// Four quadrants in distinct colours with a white mark in the (u, v) = (0, 0) corner and a border,
/// so orientation and UV mapping can be read off a render.
fn reference_image() -> Pixmap {
    let mut pm = Pixmap::new(SIZE, SIZE).expect("size");
    let h = SIZE as f32 / 2.0;
    rect(&mut pm, 0.0, 0.0, h, h, &paint(220, 60, 50, 255));
    rect(&mut pm, h, 0.0, h, h, &paint(60, 170, 70, 255));
    rect(&mut pm, 0.0, h, h, h, &paint(60, 90, 210, 255));
    rect(&mut pm, h, h, h, h, &paint(235, 200, 60, 255));
    rect(&mut pm, 6.0, 6.0, 22.0, 22.0, &paint(255, 255, 255, 255));
    let border = paint(20, 20, 20, 255);
    rect(&mut pm, 0.0, 0.0, SIZE as f32, 3.0, &border);
    rect(&mut pm, 0.0, SIZE as f32 - 3.0, SIZE as f32, 3.0, &border);
    rect(&mut pm, 0.0, 0.0, 3.0, SIZE as f32, &border);
    rect(&mut pm, SIZE as f32 - 3.0, 0.0, 3.0, SIZE as f32, &border);
    pm
}

/// An 8 x 8 grid of hues (columns) and values (rows) separated by dark lines.
fn colour_grid() -> Pixmap {
    let mut pm = Pixmap::new(SIZE, SIZE).expect("size");
    pm.fill(Color::from_rgba8(25, 25, 25, 255));
    let cell = SIZE as f32 / 8.0;
    for row in 0..8 {
        for col in 0..8 {
            let hue = col as f32 / 8.0 * 6.0;
            let value = 1.0 - row as f32 * 0.09;
            let x = 1.0 - ((hue % 2.0) - 1.0).abs();
            let (r, g, b) = match hue as u32 {
                0 => (1.0, x, 0.0),
                1 => (x, 1.0, 0.0),
                2 => (0.0, 1.0, x),
                3 => (0.0, x, 1.0),
                4 => (x, 0.0, 1.0),
                _ => (1.0, 0.0, x),
            };
            let c = |v: f32| (v * value * 255.0).round() as u8;
            rect(
                &mut pm,
                col as f32 * cell + 1.0,
                row as f32 * cell + 1.0,
                cell - 2.0,
                cell - 2.0,
                &paint(c(r), c(g), c(b), 255),
            );
        }
    }
    pm
}

/// A soft bright yellow spot fading to a dark, half-transparent border.
fn yellow_spot() -> Pixmap {
    let mut pm = Pixmap::new(SIZE, SIZE).expect("size");
    let c = SIZE as f32 / 2.0;
    let stops = vec![
        GradientStop::new(0.0, Color::from_rgba8(255, 250, 200, 255)),
        GradientStop::new(0.35, Color::from_rgba8(255, 220, 40, 255)),
        GradientStop::new(1.0, Color::from_rgba8(60, 40, 0, 128)),
    ];
    let shader = RadialGradient::new(
        Point::from_xy(c, c),
        0.0,
        Point::from_xy(c, c),
        c,
        stops,
        SpreadMode::Pad,
        Transform::identity(),
    )
    .expect("gradient");
    let p = Paint {
        shader,
        ..Paint::default()
    };
    rect(&mut pm, 0.0, 0.0, SIZE as f32, SIZE as f32, &p);
    pm
}

fn main() -> anyhow::Result<()> {
    let out = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("channels/001-boxes/zsmpl_library"));
    std::fs::create_dir_all(&out)?;
    for (name, pm) in [
        ("TextureAlpha", alpha_cutout()),
        ("TextureRefImage", reference_image()),
        ("TextureRefGrid", colour_grid()),
        ("TextureYellowSpot", yellow_spot()),
    ] {
        // tiny-skia stores premultiplied alpha; PNG wants straight alpha, which `encode_png` writes.
        let path = out.join(format!("{name}.png"));
        pm.save_png(&path)?;
        println!("wrote {}", path.display());
    }
    Ok(())
}
