//! The viewer's channel list, numbered as on a television: the channel folders beside the one
//! opened (e.g. everything under `channels/`), the channels stored in the local Tabularium (legions
//! `channel_<N>`, see [`crate::stored_channel`]), and with `--remote` those the Primum Tabularium
//! holds that the local store lacks (fetched when chosen, after which they play offline).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use nucleus::Channel;
use nucleus::channel::ChannelConfig;
use tabularium::Store;

/// Where a listed channel comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum ChannelSource {
    /// A channel folder (holding `channel.toml`).
    Folder(PathBuf),
    /// Channel `number` of the store at `db`, fetched first from `remote` when given.
    Stored {
        db: PathBuf,
        number: u32,
        remote: Option<String>,
    },
}

/// One line of the list.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelEntry {
    pub number: u32,
    pub title: String,
    pub source: ChannelSource,
}

impl ChannelEntry {
    /// Where it comes from, in a word.
    pub fn origin(&self) -> &'static str {
        match &self.source {
            ChannelSource::Folder(_) => "folder",
            ChannelSource::Stored { remote: None, .. } => "local store",
            ChannelSource::Stored {
                remote: Some(_), ..
            } => "Primum Tabularium",
        }
    }

    /// Loads the channel (fetching it first when it is remote).
    pub fn load(&self) -> Result<Channel> {
        match &self.source {
            ChannelSource::Folder(dir) => Ok(Channel::load(dir)?),
            ChannelSource::Stored { db, number, remote } => {
                crate::stored_channel::load(db, *number, remote.as_deref())
            }
        }
    }

    /// The channel's name in a recording (`replay` loads it from there).
    pub fn recording_name(&self) -> String {
        match &self.source {
            ChannelSource::Folder(dir) => dir.display().to_string(),
            ChannelSource::Stored { db, number, .. } => {
                crate::stored_channel::recording_name(db, *number)
            }
        }
    }
}

/// The channels found, by number (folder first, then store, then remote), and a line for each
/// source that could not be read (shown in the list, never fatal).
pub fn catalogue(
    folders: Option<&Path>,
    db: Option<&Path>,
    remote: Option<&str>,
) -> (Vec<ChannelEntry>, Vec<String>) {
    let mut entries = Vec::new();
    let mut problems = Vec::new();
    if let Some(dir) = folders {
        match folder_channels(dir) {
            Ok(found) => entries.extend(found),
            Err(e) => problems.push(format!("{e:#}")),
        }
    }
    let mut stored = Vec::new();
    if let Some(db) = db.filter(|p| p.exists()) {
        match store_channels(db) {
            Ok(found) => stored = found,
            Err(e) => problems.push(format!("{e:#}")),
        }
    }
    if let (Some(url), Some(db)) = (remote, db) {
        match remote_channels(url, db) {
            Ok(numbers) => {
                for number in numbers {
                    if !stored.iter().any(|e: &ChannelEntry| e.number == number) {
                        entries.push(ChannelEntry {
                            number,
                            title: format!("channel {number} (not fetched yet)"),
                            source: ChannelSource::Stored {
                                db: db.to_path_buf(),
                                number,
                                remote: Some(url.to_string()),
                            },
                        });
                    }
                }
            }
            Err(e) => problems.push(format!("{e:#}")),
        }
    }
    entries.extend(stored);
    entries.sort_by_key(|e| (e.number, matches!(e.source, ChannelSource::Stored { .. })));
    (entries, problems)
}

/// The sub-folders of `dir` that hold a `channel.toml`.
fn folder_channels(dir: &Path) -> Result<Vec<ChannelEntry>> {
    let mut out = Vec::new();
    let read = std::fs::read_dir(dir).with_context(|| format!("listing {}", dir.display()))?;
    for entry in read {
        let path = entry
            .with_context(|| format!("listing {}", dir.display()))?
            .path();
        let toml = path.join("channel.toml");
        let Ok(text) = std::fs::read_to_string(&toml) else {
            continue;
        };
        let config =
            ChannelConfig::parse(&text).map_err(|e| anyhow::anyhow!("{}: {e}", toml.display()))?;
        out.push(ChannelEntry {
            number: config.number,
            title: config.title,
            source: ChannelSource::Folder(path),
        });
    }
    Ok(out)
}

/// The channels stored at `db`, with their titles.
fn store_channels(db: &Path) -> Result<Vec<ChannelEntry>> {
    let (store, _) = Store::open_read_only_repairing(db)?;
    let mut out = Vec::new();
    for legion in store.legions()?.keys() {
        let Some(number) = channel_number(legion) else {
            continue;
        };
        let title = crate::stored_channel::load_config(&store, number)
            .map(|c| c.title)
            .unwrap_or_else(|e| format!("(unreadable: {e:#})"));
        out.push(ChannelEntry {
            number,
            title,
            source: ChannelSource::Stored {
                db: db.to_path_buf(),
                number,
                remote: None,
            },
        });
    }
    Ok(out)
}

/// The channel numbers the Primum Tabularium at `url` holds.
fn remote_channels(url: &str, db: &Path) -> Result<Vec<u32>> {
    let store = Store::open(db)?;
    let client = tabularium::remote::Client::new(url, &store)?;
    Ok(client
        .legions()?
        .keys()
        .filter_map(|l| channel_number(l))
        .collect())
}

/// `N` of legion `channel_N`.
fn channel_number(legion: &str) -> Option<u32> {
    legion.strip_prefix("channel_")?.parse().ok()
}
