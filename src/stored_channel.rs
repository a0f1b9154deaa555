//! Channels in the Tabularium (seed T4). `legion build CHANNEL_FOLDER` builds each legion of the
//! folder and stores the channel itself as tabula `channel_<N>/Channel`: its Data portion is the
//! `channel.toml`, and it references the root tabula, so its closure is everything the channel
//! plays. `play N` plays it from the local store; `play N --remote URL` first fetches whatever of
//! that closure the store lacks from a Primum Tabularium, after which it plays offline. A recording
//! of a stored channel names it `tabularium:<store>#<N>`, and `replay` loads it from there.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use nucleus::Channel;
use nucleus::channel::ChannelConfig;
use tabularium::record::{DataEntry, DataKind, Reference};
use tabularium::{Record, Serial, Store, Version};

/// Tabula `qualified` (`legion/name`) of the store at `db` and everything it references, loaded
/// from a read-only open that never writes the file (what `play --tabula`, `export` and the replay
/// of such a session start); its serial too. A missing store, a malformed name or a tabula the store
/// does not hold is an error saying so.
pub fn load_tabula(db: &Path, qualified: &str) -> Result<(tabularium::Tabularium, Serial)> {
    if !db.exists() {
        bail!(
            "no tabularium store at {} (import a model or build a legion first, or pass --db)",
            db.display()
        );
    }
    let (legion, name) = qualified
        .split_once('/')
        .with_context(|| format!("tabula `{qualified}`: give it as legion/name"))?;
    let serial = tabularium::legion::serial_for(legion, name);
    let (store, _repaired) = Store::open_read_only_repairing(db)?;
    match store.get(serial, Version::Latest)? {
        Some(r) if r.legion == legion && r.name == name => {}
        _ => bail!("no tabula `{qualified}` in {}", db.display()),
    }
    let tabularium = store
        .tabularium_for(serial)
        .with_context(|| format!("loading {qualified} from {}", db.display()))?;
    Ok((tabularium, serial))
}

/// The legion and name of channel `number`'s record.
pub fn channel_tabula(number: u32) -> (String, &'static str) {
    (format!("channel_{number}"), "Channel")
}

/// The serial of channel `number`'s record.
pub fn channel_serial(number: u32) -> Serial {
    let (legion, name) = channel_tabula(number);
    tabularium::legion::serial_for(&legion, name)
}

/// The name a recording gives a stored channel.
pub fn recording_name(db: &Path, number: u32) -> String {
    format!("tabularium:{}#{number}", db.display())
}

/// The store and number of a recording's `tabularium:<store>#<N>` channel name.
pub fn parse_recording_name(name: &str) -> Option<(PathBuf, u32)> {
    let rest = name.strip_prefix("tabularium:")?;
    let (db, number) = rest.rsplit_once('#')?;
    Some((PathBuf::from(db), number.parse().ok()?))
}

/// Stores channel folder `dir` (its legions already built into `store`) as its record; returns
/// the record and whether the store already held it unchanged.
pub fn store_channel(dir: &Path, store_path: &Path) -> Result<(Record, bool)> {
    let toml = dir.join("channel.toml");
    let bytes = std::fs::read(&toml).with_context(|| format!("reading {}", toml.display()))?;
    let text = String::from_utf8(bytes.clone())
        .map_err(|e| anyhow!("{}: not UTF-8: {e}", toml.display()))?;
    let config = ChannelConfig::parse(&text).map_err(|e| anyhow!("{}: {e}", dir.display()))?;
    let (legion, name) = channel_tabula(config.number);
    let (root_legion, root_name) = config.root.split_once('/').with_context(|| {
        format!(
            "{}: root `{}` is not legion/name",
            toml.display(),
            config.root
        )
    })?;
    let root = tabularium::legion::serial_for(root_legion, root_name);
    let mut record = Record::new(channel_serial(config.number), &legion, name);
    record.data = vec![DataEntry {
        name: "channel.toml".into(),
        kind: DataKind::from_file_name("channel.toml"),
        bytes,
    }];
    record.references = vec![Reference {
        serial: root,
        pinned: None,
    }];
    let store = Store::open_read_only(store_path)?;
    if store.get(root, Version::Latest)?.is_none() {
        bail!(
            "{}: the root tabula {} is not in the store",
            toml.display(),
            config.root
        );
    }
    let records = [record];
    if store.legion_unchanged(&legion, "", &records)? {
        let [record] = records;
        return Ok((record, true));
    }
    drop(store);
    Store::open(store_path)?.put_legion(&legion, "", &records)?;
    let [record] = records;
    Ok((record, false))
}

/// The configuration of channel `number` in `store` (its record's `channel.toml`).
pub fn load_config(store: &Store, number: u32) -> Result<ChannelConfig> {
    let Some(record) = store.get(channel_serial(number), Version::Latest)? else {
        bail!(
            "channel {number} is not in the store (build its folder with `ultraport legion build DIR`, or give --remote URL)"
        );
    };
    let toml = record
        .data
        .iter()
        .find(|d| d.name == "channel.toml")
        .with_context(|| format!("channel {number}'s record has no channel.toml"))?;
    let text = std::str::from_utf8(&toml.bytes)
        .map_err(|e| anyhow!("channel {number}: channel.toml is not UTF-8: {e}"))?;
    ChannelConfig::parse(text).map_err(|e| anyhow!("channel {number}: {e}"))
}

/// Channel `number` loaded from the store at `db` (fetching its closure from `remote` first when
/// given): its configuration and the Tabularium of its closure.
pub fn load(db: &Path, number: u32, remote: Option<&str>) -> Result<Channel> {
    let serial = channel_serial(number);
    if let Some(url) = remote {
        let store = Store::open(db)?;
        crate::tabularium_cmd::remote::ensure(
            &store,
            url,
            serial,
            Version::Latest,
            Default::default(),
        )
        .with_context(|| format!("fetching channel {number} from {url}"))?;
    }
    if !db.exists() {
        bail!(
            "channel {number} is not in the store: there is no store at {} (build the channel folder with `ultraport legion build DIR`, or give --remote URL)",
            db.display()
        );
    }
    let (store, _repaired) = Store::open_read_only_repairing(db)?;
    let config = load_config(&store, number).map_err(|e| anyhow!("{e:#} (at {})", db.display()))?;
    let tabularium = store
        .tabularium_for(serial)
        .with_context(|| format!("loading channel {number} from {}", db.display()))?;
    tabularium
        .by_name(&config.root)
        .with_context(|| format!("channel {number}: its root {}", config.root))?;
    Ok(Channel {
        dir: PathBuf::from(recording_name(db, number)),
        config,
        tabularium,
    })
}
