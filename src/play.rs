//! Scripted channel playback: the Nucleus runs the channel's tabulae tick by tick, their scene-graph
//! messages go through Ermes to the Specus scene graph, and each frame is rendered off-screen to a PNG.
//! `--record` also writes the session to an Ermes log for `ultraport replay`.

use std::path::PathBuf;

use anyhow::{Context, Result};
use nucleus::Channel;

use crate::session::{self, Output, Recorder};

#[derive(Debug, clap::Args)]
pub struct PlayArgs {
    /// The channel folder (holding channel.toml), e.g. channels/001-boxes.
    #[arg(value_parser = crate::existing_dir)]
    pub channel: PathBuf,
    /// How many frames to play.
    #[arg(long, default_value_t = 3)]
    pub frames: u64,
    /// Where to write frame-NNNN.png.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Image width (default: the channel's).
    #[arg(long)]
    pub width: Option<u32>,
    /// Image height (default: the channel's).
    #[arg(long)]
    pub height: Option<u32>,
    /// Record the session (inputs and scene-graph messages) to this Ermes log.
    #[arg(long)]
    pub record: Option<PathBuf>,
}

pub fn play(args: &PlayArgs) -> Result<()> {
    if args.out.is_none() && args.record.is_none() {
        anyhow::bail!(
            "nothing to do: give --out DIR to write frames, --record FILE to record, or both"
        );
    }
    // Load first, so a bad channel fails before any GPU or file work.
    let channel = Channel::load(&args.channel)?;
    let config = channel.config.clone();
    let (width, height) = (
        args.width.unwrap_or(config.width),
        args.height.unwrap_or(config.height),
    );
    let mut output = match &args.out {
        Some(dir) => {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
            Some(Output::new(width, height)?)
        }
        None => None,
    };
    let mut recorder = args.record.as_deref().map(Recorder::create).transpose()?;
    let mut record = |e| match recorder.as_mut() {
        Some(r) => r.write(&e),
        None => Ok(()),
    };
    let mut on_frame = |frame, scene: &specus::SceneGraph| -> Result<()> {
        if let (Some(out), Some(dir)) = (output.as_mut(), &args.out) {
            let image = out
                .render(scene)
                .with_context(|| format!("rendering frame {frame}"))?;
            println!("{}", session::write_frame(dir, frame, &image)?.display());
        }
        Ok(())
    };
    session::play_session(
        &args.channel,
        channel,
        args.frames,
        (args.width, args.height),
        &mut record,
        &mut on_frame,
    )?;
    if let Some(r) = recorder {
        r.finish()?;
    }
    Ok(())
}
