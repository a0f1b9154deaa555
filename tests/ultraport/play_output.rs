//! `play`'s output options through the built binary: `--from`/`--to` write exactly the frames a
//! whole run writes; `--video` encodes the written frames into an H.264 file whose frame count,
//! size and rate `ffprobe` reads back, and whose first frame is the first PNG; the summary line;
//! and clear errors for a missing `ffmpeg` and for bad ranges, sizes and rates.

use std::path::Path;
use std::process::Command;

use crate::support::{run_ok, scratch, text, ultraport};

/// `ffprobe`'s decoded frame count, width, height and frame rate of the video's first stream.
fn probe(video: &Path) -> (u64, u32, u32, String) {
    let out = Command::new("ffprobe")
        .args(["-v", "error", "-count_frames", "-select_streams", "v:0"])
        .args([
            "-show_entries",
            "stream=nb_read_frames,width,height,r_frame_rate,codec_name",
        ])
        .args(["-of", "csv=p=0"])
        .arg(video)
        .output()
        .expect("ffprobe runs (scripts/setup.sh installs ffmpeg)");
    assert!(out.status.success(), "ffprobe: {}", text(&out.stderr));
    let line = text(&out.stdout);
    let f: Vec<&str> = line.trim().split(',').collect();
    assert_eq!(f.len(), 5, "{line}");
    assert_eq!(f[0], "h264", "{line}");
    let n = |s: &str| s.parse::<u64>().expect("a number");
    (n(f[4]), n(f[1]) as u32, n(f[2]) as u32, f[3].to_string())
}

fn pngs(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .expect("read_dir")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".png"))
        .collect();
    names.sort();
    names
}

#[test]
fn a_range_writes_the_frames_a_whole_run_writes() {
    let all = scratch("play-range-all");
    let part = scratch("play-range-part");
    let base = ["play", "channels/001-boxes", "--size", "160x90"];
    run_ok(
        &[
            &base[..],
            &["--frames", "5", "--out", &all.to_string_lossy()],
        ]
        .concat(),
        &[],
    );
    let out = ultraport(
        &[
            &base[..],
            &["--from", "2", "--to", "4", "--out", &part.to_string_lossy()],
        ]
        .concat(),
        &[],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    let err = text(&out.stderr);
    assert!(
        err.contains("played 5 frames, wrote 3 (frames 2..4): frame time mean"),
        "{err}"
    );
    assert!(
        err.contains(" ms, median ") && err.contains(" ms, p99 "),
        "{err}"
    );
    assert!(err.contains("generation budget use mean"), "{err}");
    assert_eq!(
        pngs(&part),
        ["frame-0002.png", "frame-0003.png", "frame-0004.png"]
    );
    for name in pngs(&part) {
        let a = image::open(all.join(&name)).expect("png").to_rgba8();
        let b = image::open(part.join(&name)).expect("png").to_rgba8();
        assert_eq!(a.dimensions(), (160, 90));
        assert!(a == b, "{name} differs from the whole run's");
    }
}

#[test]
fn the_video_holds_every_written_frame_at_the_asked_rate() {
    let dir = scratch("play-video");
    let video = dir.join("tour.mp4");
    let out = ultraport(
        &[
            "play",
            "channels/001-boxes",
            "--frames",
            "6",
            "--fps",
            "12",
            "--size",
            "161x91",
            "--out",
            &dir.to_string_lossy(),
            "--video",
            &video.to_string_lossy(),
        ],
        &[],
    );
    assert!(out.status.success(), "{}", text(&out.stderr));
    assert!(
        text(&out.stderr).contains("(6 frames)"),
        "{}",
        text(&out.stderr)
    );
    // Odd sizes are padded to even ones (yuv420p), the rate is --fps.
    assert_eq!(probe(&video), (6, 162, 92, "12/1".to_string()));
    // The video's first frame is the first PNG, up to H.264's loss.
    let first = dir.join("first.png");
    let status = Command::new("ffmpeg")
        .args(["-v", "error", "-y", "-i"])
        .arg(&video)
        .args(["-frames:v", "1"])
        .arg(&first)
        .status()
        .expect("ffmpeg runs");
    assert!(status.success());
    let decoded = image::open(&first).expect("png").to_rgb8();
    let png = image::open(dir.join("frame-0000.png"))
        .expect("png")
        .to_rgb8();
    let mut sum = 0u64;
    for y in 0..91 {
        for x in 0..161 {
            let (a, b) = (decoded.get_pixel(x, y).0, png.get_pixel(x, y).0);
            sum += (0..3).map(|k| u64::from(a[k].abs_diff(b[k]))).sum::<u64>();
        }
    }
    let mean = sum as f64 / (161.0 * 91.0 * 3.0);
    assert!(mean < 3.0, "mean difference {mean:.2} levels");
    // A video of another channel's frames would be far off: the first PNG against the last.
    let last = image::open(dir.join("frame-0005.png"))
        .expect("png")
        .to_rgb8();
    assert!(
        png != last,
        "the frames should differ for this check to mean anything"
    );
}

#[test]
fn a_missing_ffmpeg_is_a_clear_error_before_anything_is_played() {
    let dir = scratch("play-no-ffmpeg");
    let empty = scratch("play-no-ffmpeg-path");
    let out = ultraport(
        &[
            "play",
            "channels/001-boxes",
            "--out",
            &dir.to_string_lossy(),
            "--video",
            &dir.join("v.mp4").to_string_lossy(),
        ],
        &[("PATH", &empty.to_string_lossy())],
    );
    assert!(!out.status.success());
    let err = text(&out.stderr);
    assert!(
        err.contains("needs ffmpeg, which is not on PATH (Debian: apt-get install ffmpeg)"),
        "{err}"
    );
    assert!(
        pngs(&dir).is_empty(),
        "frames were written: {:?}",
        pngs(&dir)
    );
}

#[test]
fn bad_ranges_sizes_and_rates_are_refused() {
    let dir = scratch("play-bad-args");
    let d = dir.to_string_lossy().into_owned();
    for (args, want) in [
        (
            vec!["--from", "3", "--to", "1"],
            "--to 1 is before --from 3",
        ),
        (vec!["--size", "12"], "\"12\" is not WIDTHxHEIGHT"),
        (vec!["--size", "0x10"], "\"0\" in \"0x10\" is not a size"),
        (vec!["--fps", "0"], "--fps 0 is not within (0, 1000]"),
        (vec!["--frames", "0"], "--frames 0 writes nothing"),
        (vec!["--frames", "2", "--to", "4"], "cannot be used with"),
        (
            vec!["--size", "64x64", "--width", "32"],
            "cannot be used with",
        ),
    ] {
        let out = ultraport(
            &[&["play", "channels/001-boxes", "--out", &d][..], &args[..]].concat(),
            &[],
        );
        assert!(!out.status.success(), "{args:?} was accepted");
        let err = text(&out.stderr);
        assert!(err.contains(want), "{args:?}: {err}");
    }
    assert!(pngs(&dir).is_empty());
}
