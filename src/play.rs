//! Scripted channel playback: the Nucleus runs the channel's tabulae tick by tick, their scene-graph
//! messages go through Ermes to the Specus scene graph, and each frame is rendered off-screen to a PNG.
//! `--record` also writes the session to an Ermes log for `ultraport replay`.

use std::path::PathBuf;

use anyhow::{Context, Result};
use ermes::{Message, SessionMark};

use crate::session::{self, NUCLEUS, Output, Recorder, SPECUS, Session};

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
    let (mut session, channel, startup) = Session::start(&args.channel)?;
    let width = args.width.unwrap_or(channel.config.width);
    let height = args.height.unwrap_or(channel.config.height);
    let mut output = match &args.out {
        Some(dir) => {
            std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
            Some(Output::new(width, height)?)
        }
        None => None,
    };
    let mut recorder = args.record.as_deref().map(Recorder::create).transpose()?;
    if let Some(rec) = recorder.as_mut() {
        rec.write(
            NUCLEUS,
            NUCLEUS,
            session::start_mark(&args.channel, &channel, width, height),
        )?;
        for m in session::sg_of(&startup) {
            rec.write(NUCLEUS, SPECUS, Message::Sg(m.clone()))?;
        }
    }
    session.apply(None, &startup)?;

    for frame in 0..args.frames {
        let tick = session.tick_for(frame);
        let produced = session.tick(tick)?;
        if let Some(rec) = recorder.as_mut() {
            rec.write(NUCLEUS, NUCLEUS, Message::Tick(tick))?;
            for m in session::sg_of(&produced) {
                rec.write(NUCLEUS, SPECUS, Message::Sg(m.clone()))?;
            }
        }
        session.apply(Some(frame), &produced)?;
        if let (Some(out), Some(dir)) = (output.as_mut(), &args.out) {
            let image = out
                .render(&session.scene)
                .with_context(|| format!("rendering frame {frame}"))?;
            println!("{}", session::write_frame(dir, frame, &image)?.display());
        }
    }
    if let Some(mut rec) = recorder {
        let end = SessionMark::End {
            frames: args.frames,
            scene_hash: session.scene.scene_hash(),
        };
        rec.write(NUCLEUS, NUCLEUS, Message::Session(end))?;
        rec.finish()?;
    }
    Ok(())
}
