//! Procedural textures: 2D canvases tabulae draw on through ALI (`ALI_Canvas*`, in
//! `ali_canvas.rs`), rasterised by tiny-skia, and turned into texture descriptions
//! (`ALI_SgTextureFromCanvas`) — so a texture can be a small program instead of an image file.
//!
//! A canvas belongs to the instance that created it; colours are straight-alpha RGBA in `[0, 1]`,
//! coordinates are pixels from the top-left corner, shapes are anti-aliased and composited
//! source-over. The path and gradient-stop state are per canvas. The total pixel count over all
//! canvases is bounded ([`MAX_PIXELS`]), so a tabula cannot exhaust memory.

use std::collections::BTreeMap;

use ermes::TextureDesc;
use tiny_skia::{
    Color, FillRule, GradientStop, Paint, PathBuilder, Pixmap, Point, RadialGradient, Rect,
    SpreadMode, Stroke, Transform,
};

/// Largest side of a canvas, in pixels.
pub const MAX_SIDE: u32 = 4096;
/// Total pixels of all live canvases.
pub const MAX_PIXELS: u64 = 64 << 20;

/// One canvas.
#[derive(Debug)]
pub struct Canvas {
    pub owner: usize,
    pixmap: Pixmap,
    path: PathBuilder,
    stops: Vec<GradientStop>,
}

/// Every live canvas, by handle.
#[derive(Debug, Default)]
pub struct Canvases {
    canvases: BTreeMap<u32, Canvas>,
    next: u32,
    pixels: u64,
}

/// A checked colour from four `[0, 1]` components.
pub fn color(c: [f64; 4]) -> Result<Color, String> {
    if c.iter().any(|v| !(0.0..=1.0).contains(v)) {
        return Err(format!("colour components must be within 0..1, got {c:?}"));
    }
    Color::from_rgba(c[0] as f32, c[1] as f32, c[2] as f32, c[3] as f32)
        .ok_or_else(|| format!("colour {c:?} is not valid"))
}

fn solid(c: Color) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color(c);
    p.anti_alias = true;
    p
}

fn finite(v: &[f64], what: &str) -> Result<(), String> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(format!("{what} must be finite, got {v:?}"))
    }
}

impl Canvases {
    /// A new transparent canvas of `width` x `height` owned by instance `owner`.
    pub fn create(&mut self, owner: usize, width: u32, height: u32) -> Result<u32, String> {
        if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
            return Err(format!(
                "canvas size {width}x{height} is not within 1..{MAX_SIDE} on each side"
            ));
        }
        let px = u64::from(width) * u64::from(height);
        if self.pixels + px > MAX_PIXELS {
            return Err(format!(
                "canvases would hold {} pixels, more than the limit of {MAX_PIXELS}",
                self.pixels + px
            ));
        }
        let pixmap = Pixmap::new(width, height).ok_or("the canvas cannot be allocated")?;
        let handle = self.next;
        self.next = self.next.checked_add(1).ok_or("too many canvases")?;
        self.pixels += px;
        self.canvases.insert(
            handle,
            Canvas {
                owner,
                pixmap,
                path: PathBuilder::new(),
                stops: Vec::new(),
            },
        );
        Ok(handle)
    }

    /// The canvas `handle`, which `owner` must own.
    pub fn get(&mut self, owner: usize, handle: u32) -> Result<&mut Canvas, String> {
        match self.canvases.get_mut(&handle) {
            Some(c) if c.owner == owner => Ok(c),
            Some(_) => Err(format!("canvas {handle} belongs to another tabula")),
            None => Err(format!("canvas {handle} does not exist")),
        }
    }

    /// Frees canvas `handle`.
    pub fn delete(&mut self, owner: usize, handle: u32) -> Result<(), String> {
        let c = self.get(owner, handle)?;
        let px = u64::from(c.pixmap.width()) * u64::from(c.pixmap.height());
        self.canvases.remove(&handle);
        self.pixels -= px;
        Ok(())
    }
}

impl Canvas {
    /// Replaces every pixel with `c`.
    pub fn fill(&mut self, c: Color) {
        self.pixmap.fill(c);
    }

    /// Fills the rectangle `(x, y, w, h)` with `c`.
    pub fn rect(&mut self, r: [f64; 4], c: Color) -> Result<(), String> {
        finite(&r, "the rectangle")?;
        let rect = Rect::from_xywh(r[0] as f32, r[1] as f32, r[2] as f32, r[3] as f32)
            .ok_or_else(|| format!("rectangle {r:?} is empty or invalid"))?;
        self.pixmap
            .fill_rect(rect, &solid(c), Transform::identity(), None);
        Ok(())
    }

    pub fn move_to(&mut self, p: [f64; 2]) -> Result<(), String> {
        finite(&p, "the point")?;
        self.path.move_to(p[0] as f32, p[1] as f32);
        Ok(())
    }

    pub fn line_to(&mut self, p: [f64; 2]) -> Result<(), String> {
        finite(&p, "the point")?;
        self.path.line_to(p[0] as f32, p[1] as f32);
        Ok(())
    }

    pub fn cubic_to(&mut self, p: [f64; 6]) -> Result<(), String> {
        finite(&p, "the control points")?;
        let p = p.map(|v| v as f32);
        self.path.cubic_to(p[0], p[1], p[2], p[3], p[4], p[5]);
        Ok(())
    }

    pub fn close(&mut self) {
        self.path.close();
    }

    /// Fills the current path (non-zero winding) with `c` and starts a new path.
    pub fn fill_path(&mut self, c: Color) -> Result<(), String> {
        let path = std::mem::take(&mut self.path)
            .finish()
            .ok_or("the path is empty: start it with ALI_CanvasMoveTo")?;
        self.pixmap.fill_path(
            &path,
            &solid(c),
            FillRule::Winding,
            Transform::identity(),
            None,
        );
        Ok(())
    }

    /// Strokes the current path `width` pixels wide with `c` and starts a new path.
    pub fn stroke_path(&mut self, width: f64, c: Color) -> Result<(), String> {
        if !(width.is_finite() && width > 0.0) {
            return Err(format!("stroke width must be > 0, got {width}"));
        }
        let path = std::mem::take(&mut self.path)
            .finish()
            .ok_or("the path is empty: start it with ALI_CanvasMoveTo")?;
        let stroke = Stroke {
            width: width as f32,
            ..Stroke::default()
        };
        self.pixmap
            .stroke_path(&path, &solid(c), &stroke, Transform::identity(), None);
        Ok(())
    }

    /// Adds a gradient stop at `t` in `[0, 1]` (stops in increasing `t`).
    pub fn stop(&mut self, t: f64, c: Color) -> Result<(), String> {
        if !(0.0..=1.0).contains(&t) {
            return Err(format!(
                "gradient stop position must be within 0..1, got {t}"
            ));
        }
        if self.stops.len() >= 16 {
            return Err("at most 16 gradient stops".into());
        }
        self.stops.push(GradientStop::new(t as f32, c));
        Ok(())
    }

    /// Fills the rectangle `r` with a radial gradient of the stops so far, centred at `(cx, cy)`
    /// out to `radius`, padded beyond; the stops are then cleared.
    pub fn radial(&mut self, centre: [f64; 2], radius: f64, r: [f64; 4]) -> Result<(), String> {
        finite(&[centre[0], centre[1], radius], "the gradient")?;
        finite(&r, "the rectangle")?;
        let stops = std::mem::take(&mut self.stops);
        if stops.len() < 2 {
            return Err("a gradient needs at least two stops (ALI_CanvasGradientStop)".into());
        }
        let c = Point::from_xy(centre[0] as f32, centre[1] as f32);
        let shader = RadialGradient::new(
            c,
            0.0,
            c,
            radius as f32,
            stops,
            SpreadMode::Pad,
            Transform::identity(),
        )
        .ok_or_else(|| format!("radial gradient of radius {radius} is invalid"))?;
        let rect = Rect::from_xywh(r[0] as f32, r[1] as f32, r[2] as f32, r[3] as f32)
            .ok_or_else(|| format!("rectangle {r:?} is empty or invalid"))?;
        let paint = Paint {
            shader,
            ..Paint::default()
        };
        self.pixmap
            .fill_rect(rect, &paint, Transform::identity(), None);
        Ok(())
    }

    /// The canvas as a texture: straight-alpha sRGB bytes, row-major.
    pub fn texture(&self) -> TextureDesc {
        let mut rgba8 = Vec::with_capacity(self.pixmap.data().len());
        for p in self.pixmap.pixels() {
            let c = p.demultiply();
            rgba8.extend_from_slice(&[c.red(), c.green(), c.blue(), c.alpha()]);
        }
        TextureDesc {
            width: self.pixmap.width(),
            height: self.pixmap.height(),
            rgba8,
            sampler: Default::default(),
            role: ermes::TextureRole::Color,
            uv: Default::default(),
        }
    }
}
