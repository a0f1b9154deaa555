//! The image catalogue (seed ch. 7: "an image catalogue that stores duplicates once"): every image a
//! model's materials use becomes one image tabula in the legion [`IMAGE_LEGION`], named after the
//! SHA-256 of the image's bytes as the model held them (`img_<first 24 hex digits>`). Identical images
//! — used by several materials, listed twice in one model, or shared by several models — are one
//! tabula, referenced by serial from every material that uses it; importing them again writes nothing.
//!
//! Each image is decoded once at import (with size limits), so a corrupt image fails the import, not
//! playback. PNG images are stored as they are; JPEG and WebP (`EXT_texture_webp`) images are stored re-encoded as PNG (lossless from
//! the decoded pixels), because the Nucleus' `ALI_SgTextureFromTabula` reads PNG. The record's
//! Interface keeps the full hash, the size and the source format.

use std::collections::BTreeMap;

use sha2::Digest;

use super::error::{Ctx, ImportError};
use crate::legion::serial_for;
use crate::record::{DataEntry, DataKind, Param, ParamValue, Record};
use crate::serial::Serial;

/// The legion of catalogue images.
pub const IMAGE_LEGION: &str = "images";
/// The name of the Data item that holds a catalogue image.
pub const IMAGE_ITEM: &str = "image.png";

/// One catalogue image.
#[derive(Debug, Clone)]
pub struct CatalogueImage {
    pub serial: Serial,
    /// `img_<hex>`.
    pub name: String,
    pub sha256: [u8; 32],
    /// `png`, `jpeg` or `webp`: what the model held.
    pub source_format: &'static str,
    pub width: u32,
    pub height: u32,
    /// The PNG stored in the tabula.
    pub png: Vec<u8>,
    /// The mean colour, linear RGB and alpha (for approximating emissive textures).
    pub mean_linear: [f32; 4],
}

impl CatalogueImage {
    /// The constant Carmina code names it by, `UM_TAB_images_<name>`.
    pub fn constant(&self) -> String {
        format!("UM_TAB_{IMAGE_LEGION}_{}", self.name)
    }

    /// The image tabula's record.
    pub fn record(&self) -> Record {
        let hex: String = self.sha256.iter().map(|b| format!("{b:02x}")).collect();
        let mut r = Record::new(self.serial, IMAGE_LEGION, &self.name);
        let text = |name: &str, v: String, d: &str| Param {
            name: name.into(),
            default: ParamValue::Text(v),
            range: None,
            description: d.into(),
        };
        let int = |name: &str, v: u32, d: &str| Param {
            name: name.into(),
            default: ParamValue::Int(i64::from(v)),
            range: None,
            description: d.into(),
        };
        r.interface = vec![
            text("sha256", hex, "SHA-256 of the image as the model held it"),
            text(
                "source_format",
                self.source_format.into(),
                "png, jpeg or webp",
            ),
            int("width", self.width, "pixels"),
            int("height", self.height, "pixels"),
        ];
        r.data.push(DataEntry {
            name: IMAGE_ITEM.into(),
            kind: DataKind::Texture,
            bytes: self.png.clone(),
        });
        r
    }
}

/// The images of one import, deduplicated by content hash.
#[derive(Debug, Default)]
pub(crate) struct Catalogue {
    pub images: Vec<CatalogueImage>,
    by_hash: BTreeMap<[u8; 32], usize>,
    /// Images the model listed more than once (same bytes).
    pub duplicates: usize,
}

fn srgb_to_linear(c: u8) -> f32 {
    let c = f32::from(c) / 255.0;
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

impl Catalogue {
    /// Adds an image by its encoded bytes; returns its index. `path` is the JSON path of the image.
    pub fn add(
        &mut self,
        ctx: &Ctx,
        path: &str,
        bytes: Vec<u8>,
        max_pixels: u64,
    ) -> Result<usize, ImportError> {
        let sha256: [u8; 32] = sha2::Sha256::digest(&bytes).into();
        if let Some(&i) = self.by_hash.get(&sha256) {
            self.duplicates += 1;
            return Ok(i);
        }
        let format = if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
            image::ImageFormat::Png
        } else if bytes.starts_with(&[0xff, 0xd8, 0xff]) {
            image::ImageFormat::Jpeg
        } else if bytes.len() >= 12 && &bytes[..4] == b"RIFF" && &bytes[8..12] == b"WEBP" {
            image::ImageFormat::WebP
        } else if bytes.starts_with(b"\xabKTX 20\xbb") {
            return Err(ctx.image(
                path,
                "is KTX2 (KHR_texture_basisu), which this importer cannot decode",
            ));
        } else {
            return Err(ctx.image(path, "neither PNG, JPEG nor WebP"));
        };
        let mut reader = image::ImageReader::new(std::io::Cursor::new(&bytes));
        reader.set_format(format);
        let side = u32::try_from(max_pixels.min(u64::from(u32::MAX))).unwrap_or(u32::MAX);
        let mut limits = image::Limits::default();
        limits.max_image_width = Some(side.min(16384));
        limits.max_image_height = Some(side.min(16384));
        limits.max_alloc = Some(max_pixels.saturating_mul(8));
        reader.limits(limits);
        let decoded = reader
            .decode()
            .map_err(|e| ctx.image(path, e.to_string()))?;
        let (width, height) = (decoded.width(), decoded.height());
        if u64::from(width) * u64::from(height) > max_pixels {
            return Err(ctx.image(
                path,
                format!("{width}x{height} exceeds the limit of {max_pixels} pixels"),
            ));
        }
        if width == 0 || height == 0 {
            return Err(ctx.image(path, "has no pixels"));
        }
        let rgba = decoded.to_rgba8();
        let mut sum = [0f64; 4];
        for p in rgba.pixels() {
            for k in 0..3 {
                sum[k] += f64::from(srgb_to_linear(p[k]));
            }
            sum[3] += f64::from(p[3]) / 255.0;
        }
        let n = f64::from(width) * f64::from(height);
        let mean_linear = sum.map(|s| (s / n) as f32);
        let (png, source_format) = match format {
            image::ImageFormat::Png => (bytes, "png"),
            _ => {
                let mut out = Vec::new();
                let encoder = image::codecs::png::PngEncoder::new(&mut out);
                image::ImageEncoder::write_image(
                    encoder,
                    rgba.as_raw(),
                    width,
                    height,
                    image::ExtendedColorType::Rgba8,
                )
                .map_err(|e| ctx.image(path, format!("re-encoding as PNG: {e}")))?;
                let source = if format == image::ImageFormat::WebP {
                    "webp"
                } else {
                    "jpeg"
                };
                (out, source)
            }
        };
        let hex: String = sha256[..12].iter().map(|b| format!("{b:02x}")).collect();
        let name = format!("img_{hex}");
        let index = self.images.len();
        self.images.push(CatalogueImage {
            serial: serial_for(IMAGE_LEGION, &name),
            name,
            sha256,
            source_format,
            width,
            height,
            png,
            mean_linear,
        });
        self.by_hash.insert(sha256, index);
        Ok(index)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn png(rgba: [u8; 4], w: u32, h: u32) -> Vec<u8> {
        let img = image::RgbaImage::from_pixel(w, h, image::Rgba(rgba));
        let mut out = std::io::Cursor::new(Vec::new());
        img.write_to(&mut out, image::ImageFormat::Png)
            .expect("encode");
        out.into_inner()
    }

    #[test]
    fn identical_images_are_stored_once_and_jpeg_becomes_png() {
        let ctx = Ctx {
            file: "m.gltf".into(),
        };
        let mut cat = Catalogue::default();
        let red = png([255, 0, 0, 255], 4, 4);
        let a = cat
            .add(&ctx, "images[0]", red.clone(), 1 << 20)
            .expect("add");
        let b = cat.add(&ctx, "images[1]", red, 1 << 20).expect("add");
        assert_eq!((a, b, cat.images.len(), cat.duplicates), (0, 0, 1, 1));
        assert!((cat.images[0].mean_linear[0] - 1.0).abs() < 1e-6);
        assert_eq!(cat.images[0].record().data[0].bytes, cat.images[0].png);

        let rgb = image::RgbImage::from_pixel(8, 8, image::Rgb([0, 0, 255]));
        let mut jpeg = std::io::Cursor::new(Vec::new());
        rgb.write_to(&mut jpeg, image::ImageFormat::Jpeg)
            .expect("jpeg");
        let c = cat
            .add(&ctx, "images[2]", jpeg.into_inner(), 1 << 20)
            .expect("jpeg");
        let img = &cat.images[c];
        assert_eq!((img.source_format, img.width, img.height), ("jpeg", 8, 8));
        assert!(img.png.starts_with(b"\x89PNG"));
        assert!(img.mean_linear[2] > 0.9, "{:?}", img.mean_linear);
    }

    #[test]
    fn bad_and_oversized_images_are_errors() {
        let ctx = Ctx {
            file: "m.gltf".into(),
        };
        let mut cat = Catalogue::default();
        let err = cat
            .add(&ctx, "images[0]", b"GIF89a".to_vec(), 1 << 20)
            .expect_err("gif");
        assert!(
            err.to_string()
                .contains("images[0]: image: neither PNG, JPEG nor WebP"),
            "{err}"
        );
        let mut cut = png([1, 2, 3, 4], 64, 64);
        cut.truncate(cut.len() / 2);
        assert!(cat.add(&ctx, "images[1]", cut, 1 << 20).is_err());
        let big = png([0; 4], 64, 64);
        let err = cat.add(&ctx, "images[2]", big, 1000).expect_err("limit");
        assert!(err.to_string().contains("images[2]"), "{err}");
        assert!(cat.images.is_empty());
    }
}
