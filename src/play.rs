//! Scripted channel playback: the Nucleus runs the channel's tabulae tick by tick, their scene-graph
//! messages go through Ermes to the Specus scene graph, and each frame is rendered off-screen to a PNG.

use std::path::PathBuf;

use anyhow::{Context, Result};
use ermes::{Message, Tick};
use nucleus::{Channel, Nucleus, NucleusLimits};
use specus::{Gpu, RenderSettings, Renderer, SceneGraph};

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
    pub out: PathBuf,
    /// Image width (default: the channel's).
    #[arg(long)]
    pub width: Option<u32>,
    /// Image height (default: the channel's).
    #[arg(long)]
    pub height: Option<u32>,
}

pub fn play(args: &PlayArgs) -> Result<()> {
    let channel = Channel::load(&args.channel)?;
    let config = channel.config.clone();
    let root = channel.tabularium.by_name(&config.root)?.serial;
    let mut nucleus = Nucleus::new(channel.tabularium, NucleusLimits::default());
    nucleus.start(root).with_context(|| format!("starting channel {} ({})", config.number, config.title))?;

    let gpu = Gpu::headless()?;
    let settings = RenderSettings::new(args.width.unwrap_or(config.width), args.height.unwrap_or(config.height));
    let mut renderer = Renderer::with_settings(&gpu, settings)?;
    let mut scene = SceneGraph::new();
    std::fs::create_dir_all(&args.out).with_context(|| format!("creating {}", args.out.display()))?;

    for frame in 0..args.frames {
        let time_s = frame as f64 / config.fps;
        nucleus.tick(Tick { frame, time_s }).with_context(|| format!("frame {frame}"))?;
        for envelope in nucleus.drain_specus() {
            if let Message::Sg(msg) = &envelope.body {
                scene
                    .apply(msg)
                    .with_context(|| format!("frame {frame}: Ermes message #{} ({})", envelope.seq, msg.kind_name()))?;
            }
        }
        let image = renderer.render(&gpu, &scene).with_context(|| format!("rendering frame {frame}"))?;
        let path = args.out.join(format!("frame-{frame:04}.png"));
        image::save_buffer(&path, &image.rgba8, image.width, image.height, image::ExtendedColorType::Rgba8)
            .with_context(|| format!("writing {}", path.display()))?;
        println!("{}", path.display());
    }
    Ok(())
}
