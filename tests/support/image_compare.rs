//! Reference-image comparison under NVIDIA's FLIP perceptual metric (as wgpu's own tests do).
//!
//! [`check_image`] compares a rendered image with a committed reference PNG. On failure it writes
//! `<name>-actual.png` (what was rendered) and `<name>-diff.png` (the FLIP error map, magma colours)
//! beside the reference and fails with the measured statistics. `ULTRAPORT_UPDATE_REFERENCES=1`
//! rewrites the reference instead (review the new image before committing it).
//!
//! The criterion is global (the mean and 99th percentile of the FLIP error map) and local (the worst
//! 16x16 window mean of the map, from a summed-area table, and the count of strongly wrong pixels),
//! so that one wrong object fails however small a part of the frame it is: see [`Thresholds`].

use std::path::Path;

/// Side of the square window of the local criterion, in pixels (about one small object of a frame).
pub const WINDOW: u32 = 16;

/// The FLIP error above which a pixel counts as strongly wrong ([`FlipStats::strong_pixels`]):
/// half way to maximally different, far above what anti-aliasing or rounding costs a pixel.
pub const STRONG_ERROR: f32 = 0.5;

/// Pass thresholds on the FLIP error map (0 = identical, 1 = maximally different).
///
/// `mean` and `p99` are global, and one wrong object hides under them: a box of about 20x20 pixels
/// is 0.3 % of a 480x270 frame, below the 1 % that p99 leaves out, and its error averaged over the
/// frame is small. One box of the gallery frame (21x17 pixels at (222, 98) of
/// `tests/reference/002-gallery/frame-0000.png`) with its red and blue channels swapped measures
/// FLIP mean 0.0020 and p99 0.0012, and passed limits of 0.01 and 0.25. `window_mean` and
/// `strong_pixels` are local, and see one wrong object wherever it is, however large the frame.
///
/// What the local statistics measure (worst 16x16 window mean; pixels over 0.5):
///
/// - Fresh lavapipe renders (Mesa 22.3) of channels 001 and 002 against their references, every run
///   and any `LP_NUM_THREADS`: ≤ 0.0007; 0. The Specus reference tests: ≤ 0.0006; 0. The import
///   references CornellBox, PalmTree and terrain: ≤ 0.0008; 0.
/// - The same through wgpu's GL backend (llvmpipe), another driver path: 001 and 002 ≤ 0.0111; 0
///   (FLIP max 0.134). Specus and import as above.
/// - Synthetic: ±2 sRGB steps of random noise on every channel of a reference: ≤ 0.041; 0 (this
///   already fails the mean, 0.018). Every edge of 001 or 002 moved a quarter pixel: 0.21–0.22;
///   ≤ 11 (p99 0.23–0.26, at the p99 limit).
/// - Broken, one gallery box: moved right by 1, 2, 3 pixels: 0.31, 0.48, 0.60; 31, 172, 255. Red and
///   blue swapped: 0.56; 210. Painted flat grey: 0.74; 325.
///
/// The suites' limits (`window_mean` 0.1, `strong_pixels` 64) sit between the two groups: the window
/// limit is 9x the worst real difference between renderers (0.011) and 3x under the smallest broken
/// object (0.31, a box moved by one pixel); the geometric middle of those is 0.06. No real render
/// difference has a pixel over 0.5, and even a quarter-pixel shift of every edge has at most 11; the
/// pixel limit leaves room for several such, and a wrong box has 3x more (a box moved one pixel has
/// fewer, 31, but fails on its window). The pixel count is the net for thin wrong features (a line,
/// a text) whose error a 16x16 window dilutes.
#[derive(Debug, Clone, Copy)]
pub struct Thresholds {
    /// The mean error over the image.
    pub mean: f32,
    /// The 99th-percentile error: bounds local failures the mean would hide.
    pub p99: f32,
    /// The worst mean error of any `WINDOW`x`WINDOW` window of the image.
    pub window_mean: f32,
    /// How many pixels may have an error above [`STRONG_ERROR`].
    pub strong_pixels: u32,
}

/// What FLIP measured.
#[derive(Debug, Clone, Copy)]
pub struct FlipStats {
    pub mean: f32,
    pub p99: f32,
    pub max: f32,
    /// The worst mean error of any `WINDOW`x`WINDOW` window (of the whole image where it is smaller).
    pub window_mean: f32,
    /// The top-left corner of that window.
    pub window_at: (u32, u32),
    /// How many pixels have an error above [`STRONG_ERROR`].
    pub strong_pixels: u32,
}

impl FlipStats {
    /// The statistics of two identical images.
    pub const ZERO: FlipStats = FlipStats {
        mean: 0.0,
        p99: 0.0,
        max: 0.0,
        window_mean: 0.0,
        window_at: (0, 0),
        strong_pixels: 0,
    };

    /// Whether every statistic is within its limit.
    pub fn within(&self, t: &Thresholds) -> bool {
        self.mean <= t.mean
            && self.p99 <= t.p99
            && self.window_mean <= t.window_mean
            && self.strong_pixels <= t.strong_pixels
    }
}

fn rgb(rgba: &image::RgbaImage) -> nv_flip::FlipImageRgb8 {
    let data: Vec<u8> = rgba.pixels().flat_map(|p| [p[0], p[1], p[2]]).collect();
    nv_flip::FlipImageRgb8::with_data(rgba.width(), rgba.height(), &data)
}

/// The worst mean of `values` (a `width` x `height` row-major map) over every `window` x `window`
/// position (clamped to the map's size), and that window's top-left corner. One pass builds a
/// summed-area table, so the cost is O(pixels) whatever the window.
pub fn worst_window_mean(
    values: &[f32],
    width: u32,
    height: u32,
    window: u32,
) -> (f32, (u32, u32)) {
    let (w, h) = (width as usize, height as usize);
    assert_eq!(values.len(), w * h, "map size");
    if w == 0 || h == 0 {
        return (0.0, (0, 0));
    }
    let (ww, wh) = ((window as usize).clamp(1, w), (window as usize).clamp(1, h));
    // sat[y][x] = sum of values[0..y][0..x]; f64 keeps the sums exact enough for any frame size.
    let stride = w + 1;
    let mut sat = vec![0.0f64; stride * (h + 1)];
    for y in 0..h {
        let mut row = 0.0f64;
        for x in 0..w {
            row += f64::from(values[y * w + x]);
            sat[(y + 1) * stride + x + 1] = sat[y * stride + x + 1] + row;
        }
    }
    let mut best = (f64::NEG_INFINITY, (0u32, 0u32));
    for y in 0..=h - wh {
        for x in 0..=w - ww {
            let sum = sat[(y + wh) * stride + x + ww]
                - sat[y * stride + x + ww]
                - sat[(y + wh) * stride + x]
                + sat[y * stride + x];
            if sum > best.0 {
                best = (sum, (x as u32, y as u32));
            }
        }
    }
    ((best.0 / (ww * wh) as f64) as f32, best.1)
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
    let values = map.to_vec();
    let (window_mean, window_at) = worst_window_mean(&values, map.width(), map.height(), WINDOW);
    let stats = FlipStats {
        mean: pool.mean(),
        p99: pool.get_percentile(0.99, false),
        max: pool.max_value(),
        window_mean,
        window_at,
        strong_pixels: values.iter().filter(|&&e| e > STRONG_ERROR).count() as u32,
    };
    (stats, map)
}

/// The statistics and their limits, for messages.
pub fn describe(stats: &FlipStats, t: &Thresholds) -> String {
    format!(
        "FLIP mean {:.4} (limit {:.4}), p99 {:.4} (limit {:.4}), worst {WINDOW}x{WINDOW} window mean {:.4} at {:?} (limit {:.4}), {} pixels over {STRONG_ERROR} (limit {}), max {:.4}",
        stats.mean,
        t.mean,
        stats.p99,
        t.p99,
        stats.window_mean,
        stats.window_at,
        t.window_mean,
        stats.strong_pixels,
        t.strong_pixels,
        stats.max
    )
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
        return Ok(FlipStats::ZERO);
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
    if stats.within(&thresholds) {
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
        "{} differs from its reference: {}; see {} and {}",
        reference_path.display(),
        describe(&stats, &thresholds),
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

    /// Thresholds like the suite's: global limits and a local one.
    const T: Thresholds = Thresholds {
        mean: 0.01,
        p99: 0.1,
        window_mean: 0.1,
        strong_pixels: 16,
    };

    #[test]
    fn a_failing_comparison_writes_actual_and_diff_images() {
        let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("flip-harness");
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("mkdir");
        let reference = dir.join("case.png");
        gradient(0).save(&reference).expect("save");
        assert!(compare_or_update(&gradient(0), &reference, T, false).is_ok());
        let err = compare_or_update(&gradient(200), &reference, T, false).expect_err("must fail");
        for part in ["FLIP mean", "p99", "window mean", "pixels over", "max"] {
            assert!(err.contains(part), "no {part:?} in {err}");
        }
        assert!(dir.join("case-actual.png").is_file() && dir.join("case-diff.png").is_file());
    }

    /// A smooth 256x256 image: every 16x16 window is a small part of it.
    fn large(x: u32, y: u32) -> image::Rgba<u8> {
        image::Rgba([(x / 2 + 40) as u8, (y / 2 + 30) as u8, 120, 255])
    }

    #[test]
    fn a_local_blemish_fails_on_the_window_although_the_mean_stays_low() {
        let clean = image::RgbaImage::from_fn(256, 256, large);
        let mut blemished = clean.clone();
        for y in 100..116 {
            for x in 70..86 {
                blemished.put_pixel(x, y, image::Rgba([255, 0, 255, 255]));
            }
        }
        let (same, _) = flip_stats(&clean, &clean);
        assert_eq!((same.window_mean, same.strong_pixels), (0.0, 0));
        let (s, _) = flip_stats(&clean, &blemished);
        // 256 of 65536 pixels: the global statistics pass ...
        assert!(s.mean < 0.01 && s.p99 < 0.1, "{s:?}");
        // ... the local ones do not, and find the blemish.
        assert!(s.window_mean > 0.5, "{s:?}");
        assert!(s.strong_pixels > 200, "{s:?}");
        let (x, y) = s.window_at;
        assert!(x.abs_diff(70) <= 2 && y.abs_diff(100) <= 2, "{s:?}");
        assert!(!s.within(&T));
        assert!(
            s.within(&Thresholds {
                window_mean: 1.0,
                strong_pixels: u32::MAX,
                ..T
            }),
            "only the local limits fail: {s:?}"
        );
    }

    #[test]
    fn the_window_mean_is_the_worst_of_every_window_position() {
        // A pseudo-random map, against the brute-force maximum over every position.
        let (w, h) = (37u32, 23u32);
        let mut seed = 12345u32;
        let values: Vec<f32> = (0..w * h)
            .map(|_| {
                seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
                (seed >> 8) as f32 / (1u32 << 24) as f32
            })
            .collect();
        for window in [1, 5, 16] {
            let mut best = (f32::NEG_INFINITY, (0, 0));
            for y in 0..=h - window {
                for x in 0..=w - window {
                    let mut sum = 0.0f64;
                    for j in y..y + window {
                        for i in x..x + window {
                            sum += f64::from(values[(j * w + i) as usize]);
                        }
                    }
                    let m = (sum / f64::from(window * window)) as f32;
                    if m > best.0 {
                        best = (m, (x, y));
                    }
                }
            }
            let (m, at) = worst_window_mean(&values, w, h, window);
            assert!(
                (m - best.0).abs() < 1e-5 && at == best.1,
                "{window}: {m} {at:?} vs {best:?}"
            );
        }
        // A window larger than the map is the whole map.
        let whole = values.iter().map(|&v| f64::from(v)).sum::<f64>() / f64::from(w * h);
        let (m, at) = worst_window_mean(&values, w, h, 64);
        assert!((f64::from(m) - whole).abs() < 1e-5 && at == (0, 0));
    }
}
