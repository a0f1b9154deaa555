//! Channels (seed ch. 1, *Ultravisione*): a numbered folder with `channel.toml` and legion folders.
//!
//! ```toml
//! number = 1
//! title = "Boxes"
//! root = "zsmpl_library/Boxes"   # legion/tabula started as the root cellula
//! width = 640                      # default image size for playback
//! height = 480
//! fps = 2.0                        # simulation time advances 1/fps per played frame
//!
//! [budget]                         # optional: fix the generation budget (any subset; the
//! triangles = 200000               # others are the machine's probe), e.g. to play as a
//! texture_bytes = 67108864         # reference machine would on every machine
//! ```
//! Every sub-folder of the channel folder is a legion.

use std::path::{Path, PathBuf};

use serde::Deserialize;
use tabularium::{Legion, Tabularium};

use crate::error::NucleusError;

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChannelConfig {
    pub number: u32,
    pub title: String,
    pub root: String,
    #[serde(default = "default_width")]
    pub width: u32,
    #[serde(default = "default_height")]
    pub height: u32,
    #[serde(default = "default_fps")]
    pub fps: f64,
    #[serde(default)]
    pub budget: BudgetConfig,
}

/// The generation budget per resource a channel fixes (`None`: the machine's probe).
#[derive(Debug, Clone, Copy, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BudgetConfig {
    pub triangles: Option<u64>,
    pub texture_bytes: Option<u64>,
    pub instructions: Option<u64>,
    pub audio_channels: Option<u64>,
}

impl BudgetConfig {
    /// `machine` with the channel's values in place of the probe's.
    pub fn apply(&self, machine: crate::generation::CostVector) -> crate::generation::CostVector {
        let mut b = machine;
        let values = [
            self.triangles,
            self.texture_bytes,
            self.instructions,
            self.audio_channels,
        ];
        for (v, cap) in b.0.iter_mut().zip(values) {
            if let Some(c) = cap {
                *v = c;
            }
        }
        b
    }
}

impl ChannelConfig {
    /// Parses and checks the text of a `channel.toml`; the error says what is wrong.
    pub fn parse(text: &str) -> Result<ChannelConfig, String> {
        let config: ChannelConfig =
            toml::from_str(text).map_err(|e| format!("channel.toml: {e}"))?;
        if !(config.fps.is_finite() && config.fps > 0.0) {
            return Err(format!(
                "channel.toml: fps must be a positive number, not {}",
                config.fps
            ));
        }
        if config.width == 0 || config.height == 0 || config.width > 16384 || config.height > 16384
        {
            return Err(format!(
                "channel.toml: image size {}x{} is out of range",
                config.width, config.height
            ));
        }
        Ok(config)
    }
}

fn default_width() -> u32 {
    640
}
fn default_height() -> u32 {
    480
}
fn default_fps() -> f64 {
    50.0
}

/// A loaded channel: its configuration and its Tabularium.
#[derive(Debug)]
pub struct Channel {
    pub dir: PathBuf,
    pub config: ChannelConfig,
    pub tabularium: Tabularium,
}

impl Channel {
    pub fn load(dir: &Path) -> Result<Channel, NucleusError> {
        let err = |message: String| NucleusError::Channel {
            path: dir.display().to_string(),
            message,
        };
        if !dir.is_dir() {
            return Err(err("no such channel folder".into()));
        }
        let toml_path = dir.join("channel.toml");
        let text = std::fs::read_to_string(&toml_path)
            .map_err(|e| err(format!("cannot read channel.toml: {e}")))?;
        let config = ChannelConfig::parse(&text).map_err(err)?;
        let mut dirs: Vec<PathBuf> = std::fs::read_dir(dir)
            .map_err(|e| err(format!("cannot list: {e}")))?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.is_dir())
            .collect();
        dirs.sort();
        let mut tabularium = Tabularium::new();
        for d in dirs {
            tabularium.add_legion(Legion::load_dir(&d)?)?;
        }
        tabularium.by_name(&config.root)?;
        Ok(Channel {
            dir: dir.to_path_buf(),
            config,
            tabularium,
        })
    }
}
