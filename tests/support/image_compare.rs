//! Reference-image comparison under NVIDIA's FLIP perceptual metric (as wgpu's own tests do).
//!
//! [`check_image`] compares a rendered image with a committed reference PNG. On failure it writes
//! `<name>-actual.png` (what was rendered) and `<name>-diff.png` (the FLIP error map, magma colours)
//! beside the reference and fails with the measured statistics. `ULTRAPORT_UPDATE_REFERENCES=1`
//! rewrites the reference instead (review the new image before committing it).

use std::path::Path;

/// Pass thresholds on the FLIP error map (0 = identical, 1 = maximally different).
#[derive(Debug, Clone, Copy)]
pub struct Thresholds {
    /// The mean error over the image.
    pub mean: f32,
    /// The 99th-percentile error: bounds local failures the mean would hide.
    pub p99: f32,
}

/// What FLIP measured.
#[derive(Debug, Clone, Copy)]
pub struct FlipStats {
    pub mean: f32,
    pub p99: f32,
    pub max: f32,
}

fn rgb(rgba: &image::RgbaImage) -> nv_flip::FlipImageRgb8 {
    let data: Vec<u8> = rgba.pixels().flat_map(|p| [p[0], p[1], p[2]]).collect();
    nv_flip::FlipImageRgb8::with_data(rgba.width(), rgba.height(), &data)
}

/// FLIP statistics of `test` against `reference` (same size), and the error map.
pub fn flip_stats(
    reference: &image::RgbaImage,
    test: &image::RgbaImage,
) -> (FlipStats, nv_flip::FlipImageFloat) {
    assert_eq!(
        reference.dimensions(),
        test.dimensions(),
        "image sizes differ"
    );
    let map = nv_flip::flip(
        rgb(reference),
        rgb(test),
        nv_flip::DEFAULT_PIXELS_PER_DEGREE,
    );
    let mut pool = nv_flip::FlipPool::from_image(&map);
    let stats = FlipStats {
        mean: pool.mean(),
        p99: pool.get_percentile(0.99, false),
        max: pool.max_value(),
    };
    (stats, map)
}

/// Compares `actual` with the reference at `reference_path` (see the module doc).
pub fn check_image(
    actual: &image::RgbaImage,
    reference_path: &Path,
    thresholds: Thresholds,
) -> Result<FlipStats, String> {
    let update = std::env::var_os("ULTRAPORT_UPDATE_REFERENCES").is_some();
    compare_or_update(actual, reference_path, thresholds, update)
}

/// [`check_image`] with the update mode given explicitly.
pub fn compare_or_update(
    actual: &image::RgbaImage,
    reference_path: &Path,
    thresholds: Thresholds,
    update: bool,
) -> Result<FlipStats, String> {
    let stem = reference_path.with_extension("");
    let actual_path = stem.with_file_name(format!("{}-actual.png", file_stem(reference_path)));
    let diff_path = stem.with_file_name(format!("{}-diff.png", file_stem(reference_path)));
    if update {
        if let Some(dir) = reference_path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| e.to_string())?;
        }
        actual.save(reference_path).map_err(|e| e.to_string())?;
        return Ok(FlipStats {
            mean: 0.0,
            p99: 0.0,
            max: 0.0,
        });
    }
    let reference = match image::open(reference_path) {
        Ok(img) => img.to_rgba8(),
        Err(e) => {
            let _ = actual.save(&actual_path);
            return Err(format!(
                "no usable reference {} ({e}); the render is in {}; set ULTRAPORT_UPDATE_REFERENCES=1 to adopt it",
                reference_path.display(),
                actual_path.display()
            ));
        }
    };
    if reference.dimensions() != actual.dimensions() {
        let _ = actual.save(&actual_path);
        return Err(format!(
            "{}: size {:?} differs from the reference's {:?}",
            actual_path.display(),
            actual.dimensions(),
            reference.dimensions()
        ));
    }
    let (stats, map) = flip_stats(&reference, actual);
    if stats.mean <= thresholds.mean && stats.p99 <= thresholds.p99 {
        let _ = std::fs::remove_file(&actual_path);
        let _ = std::fs::remove_file(&diff_path);
        return Ok(stats);
    }
    let _ = actual.save(&actual_path);
    let colours = map.apply_color_lut(&nv_flip::magma_lut());
    let _ = image::save_buffer(
        &diff_path,
        &colours.to_vec(),
        colours.width(),
        colours.height(),
        image::ExtendedColorType::Rgb8,
    );
    Err(format!(
        "{} differs from its reference: FLIP mean {:.4} (limit {:.4}), p99 {:.4} (limit {:.4}), max {:.4}; see {} and {}",
        reference_path.display(),
        stats.mean,
        thresholds.mean,
        stats.p99,
        thresholds.p99,
        stats.max,
        actual_path.display(),
        diff_path.display()
    ))
}

fn file_stem(p: &Path) -> String {
    p.file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gradient(shift: u8) -> image::RgbaImage {
        image::RgbaImage::from_fn(64, 48, |x, y| {
            image::Rgba([(x * 4) as u8, (y * 5) as u8, shift, 255])
        })
    }

    #[test]
    fn identical_images_have_zero_error_and_different_ones_do_not() {
        let (same, _) = flip_stats(&gradient(0), &gradient(0));
        assert_eq!(same.mean, 0.0);
        let mut other = gradient(0);
        for x in 10..40 {
            for y in 10..30 {
                other.put_pixel(x, y, image::Rgba([255, 0, 255, 255]));
            }
        }
        let (diff, _) = flip_stats(&gradient(0), &other);
        assert!(diff.mean > 0.05 && diff.max > 0.5, "{diff:?}");
    }

    #[test]
    fn a_failing_comparison_writes_actual_and_diff_images() {
        let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("flip-harness");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("mkdir");
        let reference = dir.join("case.png");
        gradient(0).save(&reference).expect("save");
        let t = Thresholds {
            mean: 0.01,
            p99: 0.1,
        };
        assert!(compare_or_update(&gradient(0), &reference, t, false).is_ok());
        let err = compare_or_update(&gradient(200), &reference, t, false).expect_err("must fail");
        assert!(err.contains("FLIP mean"), "{err}");
        assert!(dir.join("case-actual.png").is_file() && dir.join("case-diff.png").is_file());
    }
}
