//! The local store: tabula records in an embedded database ([redb]), one file per user.
//!
//! The default file is `$XDG_DATA_HOME/ultraport/tabularium.redb`, or
//! `~/.local/share/ultraport/tabularium.redb` when `XDG_DATA_HOME` is unset or not absolute
//! ([`default_path`]); the command line overrides it with `--db PATH`.
//!
//! # Tables
//!
//! - `records`: `(serial, version)` → the encoded [`Record`] (format in [`crate::record`]).
//! - `latest`: `serial` → its latest version.
//! - `legion_members`: `(legion, serial)` → `()`: which tabulae the last build of a legion held.
//! - `legion_headers`: `legion` → the generated header `<legion>.h` of its last build.
//!
//! Every write is one transaction committed with [`Durability::Immediate`]: when `put` returns, the
//! record is on disk, and a crash leaves either all of a transaction or none of it.
//!
//! # Versions
//!
//! [`Store::put`] assigns versions: a record whose content (everything but `version`) equals its
//! serial's latest version writes nothing and reports that version; otherwise it is stored as latest + 1
//! (1 for a new serial). A [`Reference`](crate::record::Reference) without a pin resolves to the latest
//! version, so every world referencing a tabula picks up its new version; a pinned reference keeps the
//! exact version it names.
//!
//! # Garbage collection
//!
//! [`Store::gc`] keeps exactly the *live* versions and deletes the rest. Live are: the latest version of
//! every serial; and, transitively, every version pinned by a reference of a live version. (An unpinned
//! reference needs only its target's latest version, which is always live.) Old versions pinned only by
//! other dead versions go too. A store with an undecodable record is not collected — its pins are
//! unknown — so `gc` fails and asks for `verify`.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use redb::{
    Database, Durability, ReadOnlyDatabase, ReadOnlyTable, ReadTransaction, ReadableDatabase,
    ReadableTable, ReadableTableMetadata, TableDefinition, WriteTransaction,
};

use crate::record::{DecodeError, Record};
use crate::serial::Serial;

const RECORDS: TableDefinition<'_, (u64, u64), &[u8]> = TableDefinition::new("records");
const LATEST: TableDefinition<'_, u64, u64> = TableDefinition::new("latest");
const MEMBERS: TableDefinition<'_, (&str, u64), ()> = TableDefinition::new("legion_members");
const HEADERS: TableDefinition<'_, &str, &str> = TableDefinition::new("legion_headers");

/// Which version of a tabula to get.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Version {
    Latest,
    Exact(u64),
}

impl std::fmt::Display for Version {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Version::Latest => write!(f, "latest"),
            Version::Exact(v) => write!(f, "v{v}"),
        }
    }
}

/// A store failure.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    #[error("{path}: cannot open the tabularium store: {source}")]
    Open {
        path: PathBuf,
        source: redb::DatabaseError,
    },
    #[error("{path}: cannot create the store's folder: {source}")]
    Folder {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("tabularium store: {0}")]
    Db(#[from] redb::Error),
    #[error("tabula {serial} v{version}: stored record is unreadable: {source}")]
    Corrupt {
        serial: Serial,
        version: u64,
        source: DecodeError,
    },
    #[error("tabula {serial}: record of {len} bytes is larger than the format allows (4 GiB)")]
    TooLarge { serial: Serial, len: usize },
    #[error("{0}: the store is open read-only")]
    ReadOnly(PathBuf),
    #[error("gc refused: {0} record(s) are unreadable, so their pins are unknown; run verify")]
    GcUnreadable(usize),
    #[error("tabula {serial} v{version}: a different record is already stored under that version")]
    VersionConflict { serial: Serial, version: u64 },
    #[error("tabula {serial}: version 0 is never stored")]
    VersionZero { serial: Serial },
}

macro_rules! db_err {
    ($($t:ty),*) => {$(
        impl From<$t> for StoreError {
            fn from(e: $t) -> Self {
                StoreError::Db(e.into())
            }
        }
    )*};
}
db_err!(
    redb::TransactionError,
    redb::TableError,
    redb::StorageError,
    redb::CommitError,
    redb::SetDurabilityError
);

/// What a `put` did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PutOutcome {
    pub serial: Serial,
    pub version: u64,
    /// False when the content equalled the latest version and nothing was written.
    pub created: bool,
}

/// One serial in [`Store::list`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Listing {
    pub serial: Serial,
    pub latest: u64,
    /// How many versions are stored.
    pub versions: usize,
    /// `legion/name` of the latest version, or `None` when it is unreadable.
    pub name: Option<String>,
}

/// One problem found by [`Store::verify`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum Problem {
    #[error("tabula {serial} v{version}: unreadable: {error}")]
    Corrupt {
        serial: Serial,
        version: u64,
        error: DecodeError,
    },
    #[error(
        "tabula {serial} v{version}: stored under that key but the record says {found_serial} v{found_version}"
    )]
    KeyMismatch {
        serial: Serial,
        version: u64,
        found_serial: Serial,
        found_version: u64,
    },
    #[error("tabula {serial}: has records but no latest version")]
    NoLatest { serial: Serial },
    #[error("tabula {serial}: latest is v{latest} but the newest stored record is {newest:?}")]
    BadLatest {
        serial: Serial,
        latest: u64,
        newest: Option<u64>,
    },
    #[error("tabula {from} v{from_version}: reference to {to} ({pinned}) does not resolve")]
    DanglingReference {
        from: Serial,
        from_version: u64,
        to: Serial,
        pinned: Version,
    },
    #[error("legion `{legion}`: member {serial} is not in the store")]
    DanglingMember { legion: String, serial: Serial },
}

/// The result of [`Store::verify`]: all problems, not just the first.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct VerifyReport {
    pub records: usize,
    pub serials: usize,
    pub problems: Vec<Problem>,
}

/// The result of [`Store::gc`].
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct GcReport {
    pub kept: usize,
    /// The `(serial, version)` pairs removed.
    pub removed: Vec<(Serial, u64)>,
}

/// What [`Store::put_legion`] did.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct LegionOutcome {
    /// New versions written, as `(serial, version)`.
    pub created: Vec<(Serial, u64)>,
    pub unchanged: usize,
    /// Whether the membership or the header changed.
    pub legion_changed: bool,
}

impl LegionOutcome {
    /// True when the build wrote nothing at all.
    pub fn is_noop(&self) -> bool {
        self.created.is_empty() && !self.legion_changed
    }
}

/// The default store file for this user (see the module doc), or `None` without a home folder.
pub fn default_path() -> Option<PathBuf> {
    let data = std::env::var_os("XDG_DATA_HOME")
        .map(PathBuf::from)
        .filter(|p| p.is_absolute())
        .or_else(|| {
            std::env::var_os("HOME")
                .map(PathBuf::from)
                .filter(|p| p.is_absolute())
                .map(|h| h.join(".local").join("share"))
        })?;
    Some(data.join("ultraport").join("tabularium.redb"))
}

enum Db {
    Rw(Database),
    Ro(ReadOnlyDatabase),
}

impl std::fmt::Debug for Db {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Db::Rw(_) => "Db::Rw",
            Db::Ro(_) => "Db::Ro",
        })
    }
}

/// An open store.
#[derive(Debug)]
pub struct Store {
    db: Db,
    path: PathBuf,
}

/// A consistent read-only view of the store, for many reads in one transaction.
#[derive(Debug)]
pub struct Snapshot {
    records: ReadOnlyTable<(u64, u64), &'static [u8]>,
    latest: ReadOnlyTable<u64, u64>,
    _txn: ReadTransaction,
}

impl Snapshot {
    /// The latest version number of `serial`, if stored.
    pub fn latest_version(&self, serial: Serial) -> Result<Option<u64>, StoreError> {
        Ok(self.latest.get(serial.0)?.map(|g| g.value()))
    }

    /// The raw encoded record.
    pub fn get_bytes(
        &self,
        serial: Serial,
        version: Version,
    ) -> Result<Option<Vec<u8>>, StoreError> {
        let v = match version {
            Version::Exact(v) => v,
            Version::Latest => match self.latest_version(serial)? {
                Some(v) => v,
                None => return Ok(None),
            },
        };
        Ok(self.records.get((serial.0, v))?.map(|g| g.value().to_vec()))
    }

    /// The decoded record.
    pub fn get(&self, serial: Serial, version: Version) -> Result<Option<Record>, StoreError> {
        let v = match version {
            Version::Exact(v) => v,
            Version::Latest => match self.latest_version(serial)? {
                Some(v) => v,
                None => return Ok(None),
            },
        };
        match self.records.get((serial.0, v))? {
            None => Ok(None),
            Some(g) => Record::decode(g.value())
                .map(Some)
                .map_err(|source| StoreError::Corrupt {
                    serial,
                    version: v,
                    source,
                }),
        }
    }

    /// Every stored version of `serial`, ascending.
    pub fn versions(&self, serial: Serial) -> Result<Vec<u64>, StoreError> {
        let mut out = Vec::new();
        for e in self.records.range((serial.0, 0)..=(serial.0, u64::MAX))? {
            let (k, _) = e?;
            out.push(k.value().1);
        }
        Ok(out)
    }
}

fn write_txn(db: &Database) -> Result<WriteTransaction, StoreError> {
    let mut txn = db.begin_write()?;
    txn.set_durability(Durability::Immediate)?;
    Ok(txn)
}

impl Store {
    /// Opens the store at `path`, creating the file (and its folder) when missing.
    pub fn open(path: &Path) -> Result<Store, StoreError> {
        if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
            std::fs::create_dir_all(parent).map_err(|source| StoreError::Folder {
                path: parent.to_path_buf(),
                source,
            })?;
        }
        let db = Database::create(path).map_err(|source| StoreError::Open {
            path: path.to_path_buf(),
            source,
        })?;
        let store = Store {
            db: Db::Rw(db),
            path: path.to_path_buf(),
        };
        // Create the tables once; an existing store is not written on open.
        let complete = {
            let txn = store.begin_read()?;
            txn.open_table(RECORDS).is_ok()
                && txn.open_table(LATEST).is_ok()
                && txn.open_table(MEMBERS).is_ok()
                && txn.open_table(HEADERS).is_ok()
        };
        if !complete {
            let txn = store.write_txn()?;
            txn.open_table(RECORDS)?;
            txn.open_table(LATEST)?;
            txn.open_table(MEMBERS)?;
            txn.open_table(HEADERS)?;
            txn.commit()?;
        }
        Ok(store)
    }

    /// Opens an existing store for reading only: nothing is ever written to the file, not even on
    /// close (a read-write open of redb updates the file when it closes). Write methods then fail
    /// with [`StoreError::ReadOnly`].
    pub fn open_read_only(path: &Path) -> Result<Store, StoreError> {
        let db = ReadOnlyDatabase::open(path).map_err(|source| StoreError::Open {
            path: path.to_path_buf(),
            source,
        })?;
        let store = Store {
            db: Db::Ro(db),
            path: path.to_path_buf(),
        };
        // Fail early, with redb's message, on a file that is not a store (or lacks its tables).
        store.snapshot()?;
        Ok(store)
    }

    /// As [`open_read_only`](Self::open_read_only), but a store that a crash left unclean (redb
    /// refuses to read it without a repair) is first opened read-write once, which repairs it back
    /// to its last committed transaction — a killed write leaves none of itself — and then opened
    /// read-only. Returns whether that repair was made.
    pub fn open_read_only_repairing(path: &Path) -> Result<(Store, bool), StoreError> {
        match Store::open_read_only(path) {
            Err(StoreError::Open {
                source: redb::DatabaseError::RepairAborted,
                ..
            }) => {
                drop(Store::open(path)?);
                Ok((Store::open_read_only(path)?, true))
            }
            other => other.map(|store| (store, false)),
        }
    }

    fn begin_read(&self) -> Result<ReadTransaction, redb::TransactionError> {
        match &self.db {
            Db::Rw(db) => db.begin_read(),
            Db::Ro(db) => db.begin_read(),
        }
    }

    fn write_txn(&self) -> Result<WriteTransaction, StoreError> {
        match &self.db {
            Db::Rw(db) => write_txn(db),
            Db::Ro(_) => Err(StoreError::ReadOnly(self.path.clone())),
        }
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    /// A consistent read-only view.
    pub fn snapshot(&self) -> Result<Snapshot, StoreError> {
        let txn = self.begin_read()?;
        Ok(Snapshot {
            records: txn.open_table(RECORDS)?,
            latest: txn.open_table(LATEST)?,
            _txn: txn,
        })
    }

    /// Stores `record` as a new version of its serial, unless it equals the latest (module doc).
    pub fn put(&self, record: &Record) -> Result<PutOutcome, StoreError> {
        Ok(self.put_many(std::slice::from_ref(record))?.remove(0))
    }

    /// Stores several records in one transaction; the outcome of each, in order.
    pub fn put_many(&self, records: &[Record]) -> Result<Vec<PutOutcome>, StoreError> {
        let txn = self.write_txn()?;
        let out = {
            let mut recs = txn.open_table(RECORDS)?;
            let mut latest = txn.open_table(LATEST)?;
            let mut out = Vec::with_capacity(records.len());
            for r in records {
                out.push(put_in(&mut recs, &mut latest, r)?);
            }
            out
        };
        if out.iter().any(|o| o.created) {
            txn.commit()?;
        } else {
            txn.abort()?;
        }
        Ok(out)
    }

    /// A record, or `None` when that serial or version is not stored.
    pub fn get(&self, serial: Serial, version: Version) -> Result<Option<Record>, StoreError> {
        self.snapshot()?.get(serial, version)
    }

    /// Every stored version of `serial`, ascending.
    pub fn versions(&self, serial: Serial) -> Result<Vec<u64>, StoreError> {
        self.snapshot()?.versions(serial)
    }

    /// Every serial with its latest version, ascending by serial.
    pub fn list(&self) -> Result<Vec<Listing>, StoreError> {
        let snap = self.snapshot()?;
        let mut counts: BTreeMap<u64, usize> = BTreeMap::new();
        for e in snap.records.iter()? {
            let (k, _) = e?;
            *counts.entry(k.value().0).or_default() += 1;
        }
        let mut out = Vec::new();
        for e in snap.latest.iter()? {
            let (k, v) = e?;
            let serial = Serial(k.value());
            let name = snap
                .get(serial, Version::Exact(v.value()))
                .ok()
                .flatten()
                .map(|r| r.qualified_name());
            out.push(Listing {
                serial,
                latest: v.value(),
                versions: counts.get(&serial.0).copied().unwrap_or(0),
                name,
            });
        }
        Ok(out)
    }

    /// Checks every record's checksum and decoding, the latest table, every reference and every legion
    /// member; reports all problems.
    pub fn verify(&self) -> Result<VerifyReport, StoreError> {
        let txn = self.begin_read()?;
        let recs = txn.open_table(RECORDS)?;
        let latest = txn.open_table(LATEST)?;
        let members = txn.open_table(MEMBERS)?;
        let mut report = VerifyReport::default();
        let mut present: BTreeMap<u64, BTreeSet<u64>> = BTreeMap::new();
        let mut decoded: Vec<Record> = Vec::new();
        for e in recs.iter()? {
            let (k, v) = e?;
            let (s, ver) = k.value();
            report.records += 1;
            present.entry(s).or_default().insert(ver);
            match Record::decode(v.value()) {
                Err(error) => report.problems.push(Problem::Corrupt {
                    serial: Serial(s),
                    version: ver,
                    error,
                }),
                Ok(r) => {
                    if r.serial.0 != s || r.version != ver {
                        report.problems.push(Problem::KeyMismatch {
                            serial: Serial(s),
                            version: ver,
                            found_serial: r.serial,
                            found_version: r.version,
                        });
                    }
                    decoded.push(r);
                }
            }
        }
        let mut latest_of: BTreeMap<u64, u64> = BTreeMap::new();
        for e in latest.iter()? {
            let (k, v) = e?;
            latest_of.insert(k.value(), v.value());
        }
        report.serials = latest_of.len();
        for (&s, &l) in &latest_of {
            let newest = present.get(&s).and_then(|v| v.last().copied());
            if newest != Some(l) {
                report.problems.push(Problem::BadLatest {
                    serial: Serial(s),
                    latest: l,
                    newest,
                });
            }
        }
        for &s in present.keys() {
            if !latest_of.contains_key(&s) {
                report
                    .problems
                    .push(Problem::NoLatest { serial: Serial(s) });
            }
        }
        let resolves = |to: u64, pin: Option<u64>| match pin {
            None => latest_of
                .get(&to)
                .is_some_and(|l| present.get(&to).is_some_and(|v| v.contains(l))),
            Some(p) => present.get(&to).is_some_and(|v| v.contains(&p)),
        };
        for r in &decoded {
            for reference in &r.references {
                if !resolves(reference.serial.0, reference.pinned) {
                    report.problems.push(Problem::DanglingReference {
                        from: r.serial,
                        from_version: r.version,
                        to: reference.serial,
                        pinned: reference.pinned.map_or(Version::Latest, Version::Exact),
                    });
                }
            }
        }
        for e in members.iter()? {
            let (k, _) = e?;
            let (legion, s) = k.value();
            if !latest_of.contains_key(&s) {
                report.problems.push(Problem::DanglingMember {
                    legion: legion.to_string(),
                    serial: Serial(s),
                });
            }
        }
        Ok(report)
    }

    /// Removes every version that is not live (module doc), in one transaction.
    pub fn gc(&self) -> Result<GcReport, StoreError> {
        let txn = self.write_txn()?;
        let report = {
            let mut recs = txn.open_table(RECORDS)?;
            let latest = txn.open_table(LATEST)?;
            let mut all: BTreeMap<(u64, u64), Option<Record>> = BTreeMap::new();
            for e in recs.iter()? {
                let (k, v) = e?;
                all.insert(k.value(), Record::decode(v.value()).ok());
            }
            let unreadable = all.values().filter(|r| r.is_none()).count();
            if unreadable > 0 {
                return Err(StoreError::GcUnreadable(unreadable));
            }
            let mut live: BTreeSet<(u64, u64)> = BTreeSet::new();
            let mut todo: Vec<(u64, u64)> = Vec::new();
            for e in latest.iter()? {
                let (k, v) = e?;
                todo.push((k.value(), v.value()));
            }
            while let Some(key) = todo.pop() {
                if !live.insert(key) {
                    continue;
                }
                if let Some(Some(r)) = all.get(&key) {
                    for reference in &r.references {
                        if let Some(p) = reference.pinned {
                            todo.push((reference.serial.0, p));
                        }
                    }
                }
            }
            let mut report = GcReport::default();
            for key in all.keys() {
                if live.contains(key) {
                    report.kept += 1;
                } else {
                    recs.remove(*key)?;
                    report.removed.push((Serial(key.0), key.1));
                }
            }
            report
        };
        if report.removed.is_empty() {
            txn.abort()?;
        } else {
            txn.commit()?;
        }
        Ok(report)
    }

    /// Stores a legion build: its records (each through the `put` rule), its membership (replacing the
    /// previous build's) and its header, in one transaction. When nothing differs from what is stored, no
    /// transaction is committed and the store file is not written.
    pub fn put_legion(
        &self,
        legion: &str,
        header: &str,
        records: &[Record],
    ) -> Result<LegionOutcome, StoreError> {
        let members: BTreeSet<u64> = records.iter().map(|r| r.serial.0).collect();
        // Read first: an unchanged rebuild must not even open a write transaction.
        if self.legion_unchanged(legion, header, records)? {
            return Ok(LegionOutcome {
                created: Vec::new(),
                unchanged: records.len(),
                legion_changed: false,
            });
        }
        let txn = self.write_txn()?;
        let mut outcome = LegionOutcome::default();
        {
            let mut recs = txn.open_table(RECORDS)?;
            let mut latest = txn.open_table(LATEST)?;
            for r in records {
                let o = put_in(&mut recs, &mut latest, r)?;
                if o.created {
                    outcome.created.push((o.serial, o.version));
                } else {
                    outcome.unchanged += 1;
                }
            }
            let mut mt = txn.open_table(MEMBERS)?;
            let mut stored: BTreeSet<u64> = BTreeSet::new();
            for e in mt.range((legion, 0u64)..=(legion, u64::MAX))? {
                stored.insert(e?.0.value().1);
            }
            let mut ht = txn.open_table(HEADERS)?;
            let same_header = ht.get(legion)?.is_some_and(|h| h.value() == header);
            outcome.legion_changed = stored != members || !same_header;
            for s in stored.difference(&members) {
                mt.remove((legion, *s))?;
            }
            for s in members.difference(&stored) {
                mt.insert((legion, *s), ())?;
            }
            if !same_header {
                ht.insert(legion, header)?;
            }
        }
        txn.commit()?;
        Ok(outcome)
    }

    /// Whether storing this legion build would change nothing (works on a read-only store).
    pub fn legion_unchanged(
        &self,
        legion: &str,
        header: &str,
        records: &[Record],
    ) -> Result<bool, StoreError> {
        let members: BTreeSet<u64> = records.iter().map(|r| r.serial.0).collect();
        let snap = self.snapshot()?;
        let txn = self.begin_read()?;
        let mt = txn.open_table(MEMBERS)?;
        let ht = txn.open_table(HEADERS)?;
        let mut stored: BTreeSet<u64> = BTreeSet::new();
        for e in mt.range((legion, 0u64)..=(legion, u64::MAX))? {
            stored.insert(e?.0.value().1);
        }
        if stored != members || ht.get(legion)?.is_none_or(|h| h.value() != header) {
            return Ok(false);
        }
        for r in records {
            let same = snap
                .get(r.serial, Version::Latest)
                .ok()
                .flatten()
                .is_some_and(|l| l.same_content(r));
            if !same {
                return Ok(false);
            }
        }
        Ok(true)
    }

    /// The header stored by the last build of `legion`.
    pub fn legion_header(&self, legion: &str) -> Result<Option<String>, StoreError> {
        let txn = self.begin_read()?;
        let ht = txn.open_table(HEADERS)?;
        Ok(ht.get(legion)?.map(|h| h.value().to_string()))
    }

    /// Every legion with the serials of its last build.
    pub fn legions(&self) -> Result<BTreeMap<String, Vec<Serial>>, StoreError> {
        let txn = self.begin_read()?;
        let mt = txn.open_table(MEMBERS)?;
        let mut out: BTreeMap<String, Vec<Serial>> = BTreeMap::new();
        for e in mt.iter()? {
            let (k, _) = e?;
            let (l, s) = k.value();
            out.entry(l.to_string()).or_default().push(Serial(s));
        }
        Ok(out)
    }

    /// How many records (all versions) are stored.
    pub fn record_count(&self) -> Result<u64, StoreError> {
        let txn = self.begin_read()?;
        Ok(txn.open_table(RECORDS)?.len()?)
    }
}

fn put_in(
    recs: &mut redb::Table<'_, (u64, u64), &[u8]>,
    latest: &mut redb::Table<'_, u64, u64>,
    r: &Record,
) -> Result<PutOutcome, StoreError> {
    let serial = r.serial;
    let current = latest.get(serial.0)?.map(|g| g.value());
    if let Some(v) = current {
        let same = match recs.get((serial.0, v))? {
            Some(g) => Record::decode(g.value()).is_ok_and(|old| old.same_content(r)),
            None => false,
        };
        if same {
            return Ok(PutOutcome {
                serial,
                version: v,
                created: false,
            });
        }
    }
    let version = current.map_or(1, |v| v.saturating_add(1));
    let stored = Record {
        version,
        ..r.clone()
    };
    let bytes = stored.encode();
    if bytes.len() - crate::record::HEADER_LEN > u32::MAX as usize {
        return Err(StoreError::TooLarge {
            serial,
            len: bytes.len(),
        });
    }
    recs.insert((serial.0, version), bytes.as_slice())?;
    latest.insert(serial.0, version)?;
    Ok(PutOutcome {
        serial,
        version,
        created: true,
    })
}

mod batch;
mod closure;
mod exact;

pub use closure::LoadError;

#[cfg(test)]
mod tests;
