//! What channel playback writes and tells besides the frames' PNGs: an H.264 video through the
//! system's `ffmpeg` (`play --video FILE.mp4`), the progress of the run (a bar with an ETA on a
//! terminal, a plain line every few seconds otherwise), and a summary at the end: frames, their
//! mean and worst times, and how much of the generation budget the frames used.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, Command, Stdio};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use specus::FrameImage;
use ultraport::session::BudgetUse;

/// An `ffmpeg` process encoding the frames it is given (raw RGBA on its standard input) into an
/// H.264 video (yuv420p, so that every player reads it; odd sizes are padded by a pixel).
pub struct VideoWriter {
    child: Child,
    stdin: Option<ChildStdin>,
    path: PathBuf,
    size: (u32, u32),
    frames: u64,
}

impl VideoWriter {
    /// Starts `ffmpeg` writing `path` at `fps` frames per second of `width` x `height` frames. A
    /// missing `ffmpeg` is an error saying so (and how to install it), before anything is played.
    pub fn start(path: &Path, width: u32, height: u32, fps: f64) -> Result<VideoWriter> {
        if !(fps.is_finite() && fps > 0.0) {
            bail!("--video needs a frame rate above 0, got {fps}");
        }
        if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
        }
        let spawned = Command::new("ffmpeg")
            .args(["-hide_banner", "-loglevel", "error", "-nostdin", "-y"])
            .args(["-f", "rawvideo", "-pix_fmt", "rgba"])
            .args(["-s", &format!("{width}x{height}")])
            .args(["-r", &format!("{fps}")])
            .args(["-i", "pipe:0"])
            .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"])
            .args(["-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18"])
            .args(["-movflags", "+faststart"])
            .arg(path)
            .stdin(Stdio::piped())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn();
        let mut child = match spawned {
            Ok(c) => c,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => bail!(
                "--video {} needs ffmpeg, which is not on PATH (Debian: apt-get install ffmpeg)",
                path.display()
            ),
            Err(e) => return Err(e).context("starting ffmpeg"),
        };
        let stdin = child.stdin.take();
        Ok(VideoWriter {
            child,
            stdin,
            path: path.to_path_buf(),
            size: (width, height),
            frames: 0,
        })
    }

    /// Appends a frame (of the size the video was started with).
    pub fn write(&mut self, image: &FrameImage) -> Result<()> {
        if (image.width, image.height) != self.size {
            bail!(
                "frame {} is {}x{}, the video {}x{}",
                self.frames,
                image.width,
                image.height,
                self.size.0,
                self.size.1
            );
        }
        let Some(stdin) = self.stdin.as_mut() else {
            bail!("the video encoder is closed");
        };
        if let Err(e) = stdin.write_all(&image.rgba8) {
            // ffmpeg stopped: its own message says why.
            self.stdin = None;
            let why = self.stderr();
            let _ = self.child.wait();
            bail!(
                "ffmpeg stopped writing {} at frame {} ({e}): {why}",
                self.path.display(),
                self.frames
            );
        }
        self.frames += 1;
        Ok(())
    }

    /// Closes the stream and waits for `ffmpeg` to finish the file; returns the frames written.
    pub fn finish(mut self) -> Result<u64> {
        drop(self.stdin.take());
        let status = self.child.wait().context("waiting for ffmpeg")?;
        if !status.success() {
            let why = self.stderr();
            bail!(
                "ffmpeg failed to write {} ({status}): {why}",
                self.path.display()
            );
        }
        Ok(self.frames)
    }

    fn stderr(&mut self) -> String {
        let mut s = String::new();
        if let Some(mut e) = self.child.stderr.take() {
            let _ = e.read_to_string(&mut s);
        }
        s.trim().to_string()
    }
}

/// The progress of a playback: a bar with an ETA when stderr is a terminal, else a line
/// `play: frame N of M (P%), ETA S s` at most every 5 s.
pub struct Progress {
    bar: Option<ProgressBar>,
    total: u64,
    started: Instant,
    last_line: Option<Instant>,
}

impl Progress {
    pub fn new(total: u64) -> Progress {
        let target = ProgressDrawTarget::stderr();
        let bar = (!target.is_hidden()).then(|| {
            let bar = ProgressBar::with_draw_target(Some(total), target);
            if let Ok(style) = ProgressStyle::with_template(
                "play {bar:40.green/blue} {pos}/{len} frames ETA {eta}",
            ) {
                bar.set_style(style);
            }
            bar
        });
        Progress {
            bar,
            total,
            started: Instant::now(),
            last_line: None,
        }
    }

    /// `done` frames of the total are written.
    pub fn set(&mut self, done: u64) {
        if let Some(bar) = &self.bar {
            bar.set_position(done);
            return;
        }
        let due = self
            .last_line
            .is_none_or(|t| t.elapsed() >= Duration::from_secs(5));
        if due && done < self.total {
            self.last_line = Some(Instant::now());
            let elapsed = self.started.elapsed().as_secs_f64();
            let eta = elapsed / done.max(1) as f64 * (self.total - done) as f64;
            eprintln!(
                "play: frame {done} of {} ({:.0}%), ETA {eta:.0} s",
                self.total,
                100.0 * done as f64 / self.total.max(1) as f64
            );
        }
    }

    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }

    /// Prints a line without tearing the bar.
    pub fn println(&self, line: &str) {
        match &self.bar {
            Some(bar) => bar.println(line),
            None => println!("{line}"),
        }
    }
}

/// Per written frame: its time (rendering it, and waiting for the writer thread when that is
/// behind) and the generation's budget use.
#[derive(Debug, Default)]
pub struct Summary {
    frames: Vec<(u64, f64, BudgetUse)>,
    played: u64,
}

impl Summary {
    pub fn played(&mut self, frames: u64) {
        self.played = frames;
    }

    pub fn record(&mut self, frame: u64, seconds: f64, budget: BudgetUse) {
        self.frames.push((frame, seconds, budget));
    }

    /// `played P frames, wrote W (frames F..L): frame time mean M ms, median D ms, p99 Q ms, worst
    /// X ms (frame K); generation budget use (the most used resource) mean U%, worst V% (R, frame
    /// K)`.
    pub fn line(&self) -> String {
        let mut out = format!("played {} frames, wrote {}", self.played, self.frames.len());
        let (Some(first), Some(last)) = (self.frames.first(), self.frames.last()) else {
            return out;
        };
        out += &format!(" (frames {}..{})", first.0, last.0);
        let n = self.frames.len() as f64;
        let mean = self.frames.iter().map(|f| f.1).sum::<f64>() / n;
        let worst = self
            .frames
            .iter()
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .unwrap_or(first);
        let mut sorted: Vec<f64> = self.frames.iter().map(|f| f.1).collect();
        sorted.sort_by(f64::total_cmp);
        let rank = |q: f64| {
            sorted[((q * (sorted.len() - 1) as f64).round() as usize).min(sorted.len() - 1)]
        };
        out += &format!(
            ": frame time mean {:.1} ms, median {:.1} ms, p99 {:.1} ms, worst {:.1} ms (frame {})",
            mean * 1e3,
            rank(0.5) * 1e3,
            rank(0.99) * 1e3,
            worst.1 * 1e3,
            worst.0
        );
        let uses: Vec<(u64, nucleus::generation::Resource, f64)> = self
            .frames
            .iter()
            .filter_map(|(k, _, b)| b.worst().map(|(r, u)| (*k, r, u)))
            .collect();
        if let Some(w) = uses.iter().max_by(|a, b| a.2.total_cmp(&b.2)) {
            let mean = uses.iter().map(|u| u.2).sum::<f64>() / uses.len() as f64;
            out += &format!(
                "; generation budget use mean {:.0}%, worst {:.0}% ({}, frame {})",
                mean * 100.0,
                w.2 * 100.0,
                w.1.name(),
                w.0
            );
        }
        out
    }
}

/// Frames waiting for the writer thread at most: the renderer runs ahead of the PNG and video
/// encoding by this many frames, then waits for it.
const WRITE_AHEAD: usize = 2;

/// The thread that encodes the rendered frames to PNG files and the video, in order, while the
/// next frames are played and rendered; it answers each frame with the PNG's path.
struct FrameWriter {
    frames: Option<std::sync::mpsc::SyncSender<(u64, FrameImage)>>,
    written: std::sync::mpsc::Receiver<Result<Option<PathBuf>>>,
    thread: std::thread::JoinHandle<Option<VideoWriter>>,
}

impl FrameWriter {
    fn start(dir: Option<PathBuf>, mut video: Option<VideoWriter>) -> Result<FrameWriter> {
        let (frames, queue) = std::sync::mpsc::sync_channel::<(u64, FrameImage)>(WRITE_AHEAD);
        let (report, written) = std::sync::mpsc::channel();
        let thread = std::thread::Builder::new()
            .name("frame writer".into())
            .spawn(move || {
                for (frame, image) in queue {
                    let png = dir
                        .as_ref()
                        .map(|d| ultraport::session::write_frame(d, frame, &image))
                        .transpose();
                    let done = png.and_then(|path| {
                        if let Some(v) = video.as_mut() {
                            v.write(&image)
                                .with_context(|| format!("encoding frame {frame}"))?;
                        }
                        Ok(path)
                    });
                    let failed = done.is_err();
                    if report.send(done).is_err() || failed {
                        break;
                    }
                }
                video
            })
            .context("starting the frame writer thread")?;
        Ok(FrameWriter {
            frames: Some(frames),
            written,
            thread,
        })
    }

    /// Hands `image` to the thread (waiting while it is [`WRITE_AHEAD`] frames behind); returns
    /// the paths of the frames written since the last call, or the first error.
    fn send(&mut self, frame: u64, image: FrameImage) -> Result<Vec<PathBuf>> {
        let sent = self.frames.as_ref().map(|f| f.send((frame, image)));
        let written = self.drain(false)?;
        match sent {
            Some(Ok(())) => Ok(written),
            // The thread stopped without an error (it reports one before stopping otherwise).
            _ => bail!("the frame writer stopped before frame {frame}"),
        }
    }

    /// The paths written so far (waiting for every frame when `all`), or the first error.
    fn drain(&mut self, all: bool) -> Result<Vec<PathBuf>> {
        let mut paths = Vec::new();
        loop {
            let next = if all {
                self.written.recv().ok()
            } else {
                self.written.try_recv().ok()
            };
            match next {
                Some(done) => paths.extend(done?),
                None => return Ok(paths),
            }
        }
    }

    /// Waits for every frame to be written; returns their paths and the video writer back.
    fn finish(mut self) -> Result<(Vec<PathBuf>, Option<VideoWriter>)> {
        self.frames = None;
        let paths = self.drain(true)?;
        let video = self
            .thread
            .join()
            .map_err(|_| anyhow::anyhow!("the frame writer thread panicked"))?;
        Ok((paths, video))
    }
}

/// Where each played frame goes: rendered (when there is an output) from frame `first` on, written
/// as PNG to `dir` and appended to the video by a writer thread (so that encoding overlaps the
/// next frames), with the progress and the summary kept.
pub struct FrameSink {
    pub output: Option<ultraport::session::Output>,
    writer: Option<FrameWriter>,
    /// The first frame written; earlier ones are played (their ticks run) but not rendered.
    pub first: u64,
    progress: Progress,
    summary: Summary,
}

impl FrameSink {
    pub fn new(
        output: Option<ultraport::session::Output>,
        dir: Option<PathBuf>,
        video: Option<VideoWriter>,
        (first, last): (u64, u64),
    ) -> Result<FrameSink> {
        let progress = Progress::new(if output.is_some() {
            last - first + 1
        } else {
            0
        });
        let writer = if dir.is_some() || video.is_some() {
            Some(FrameWriter::start(dir, video)?)
        } else {
            None
        };
        Ok(FrameSink {
            output,
            writer,
            first,
            progress,
            summary: Summary::default(),
        })
    }

    /// Frame `frame` of the scene, whose generation had `budget`: rendered, and handed to the
    /// writer. Its time in the summary is the loop's: rendering, and waiting for the writer when
    /// it is behind.
    pub fn frame(
        &mut self,
        frame: u64,
        scene: &specus::SceneGraph,
        budget: BudgetUse,
    ) -> Result<()> {
        let Some(out) = self.output.as_mut() else {
            return Ok(());
        };
        if frame < self.first {
            return Ok(());
        }
        let t = Instant::now();
        let image = out
            .render(scene)
            .with_context(|| format!("rendering frame {frame}"))?;
        out.report_sh_store_errors();
        if let Some(w) = self.writer.as_mut() {
            for path in w.send(frame, image)? {
                self.progress.println(&path.display().to_string());
            }
        }
        self.summary
            .record(frame, t.elapsed().as_secs_f64(), budget);
        self.progress.set(frame - self.first + 1);
        Ok(())
    }

    /// Finishes the video, and prints the summary (and the SH line) to stderr.
    pub fn finish(self, played: u64) -> Result<()> {
        let mut video = None;
        if let Some(w) = self.writer {
            let (paths, v) = w.finish()?;
            for path in paths {
                self.progress.println(&path.display().to_string());
            }
            video = v;
        }
        self.progress.finish();
        let mut summary = self.summary;
        summary.played(played);
        if let Some(v) = video {
            let path = v.path.clone();
            let n = v.finish()?;
            eprintln!("video: {} ({n} frames)", path.display());
        }
        if self.output.is_some() {
            eprintln!("{}", summary.line());
        }
        if let Some(out) = &self.output {
            let s = out.stats();
            if s.sh_vertices > 0 {
                eprintln!(
                    "SH lighting: {} vertices, {} read from the store",
                    s.sh_vertices, s.sh_stored
                );
            }
        }
        Ok(())
    }
}
