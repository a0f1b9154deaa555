//! [`Store::put_exact`]: records stored under the versions they carry, as a Primum Tabularium client
//! stores what it fetched (the server's versions are kept, so pins keep meaning the same record).

use redb::ReadableTable;

use super::{LATEST, PutOutcome, RECORDS, Store, StoreError};
use crate::record::Record;

impl Store {
    /// Stores records under the versions they carry (records fetched from a Primum Tabularium keep
    /// the server's versions), in one transaction: all of them or none. A version already stored with
    /// the same content writes nothing; with different content it is a [`StoreError::VersionConflict`].
    /// A serial's latest becomes the highest version stored.
    pub fn put_exact(&self, records: &[Record]) -> Result<Vec<PutOutcome>, StoreError> {
        let txn = self.write_txn()?;
        let out = {
            let mut recs = txn.open_table(RECORDS)?;
            let mut latest = txn.open_table(LATEST)?;
            let mut out = Vec::with_capacity(records.len());
            for r in records {
                out.push(put_exact_in(&mut recs, &mut latest, r)?);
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
}

fn put_exact_in(
    recs: &mut redb::Table<'_, (u64, u64), &[u8]>,
    latest: &mut redb::Table<'_, u64, u64>,
    r: &Record,
) -> Result<PutOutcome, StoreError> {
    let (serial, version) = (r.serial, r.version);
    if version == 0 {
        return Err(StoreError::VersionZero { serial });
    }
    let existing = recs
        .get((serial.0, version))?
        .map(|g| Record::decode(g.value()).is_ok_and(|old| old == *r));
    match existing {
        Some(true) => {
            return Ok(PutOutcome {
                serial,
                version,
                created: false,
            });
        }
        Some(false) => return Err(StoreError::VersionConflict { serial, version }),
        None => {}
    }
    let bytes = r.encode();
    if bytes.len() - crate::record::HEADER_LEN > u32::MAX as usize {
        return Err(StoreError::TooLarge {
            serial,
            len: bytes.len(),
        });
    }
    recs.insert((serial.0, version), bytes.as_slice())?;
    let current = latest.get(serial.0)?.map(|g| g.value());
    if current.is_none_or(|c| c < version) {
        latest.insert(serial.0, version)?;
    }
    Ok(PutOutcome {
        serial,
        version,
        created: true,
    })
}

#[cfg(test)]
mod tests {
    use crate::record::Record;
    use crate::serial::Serial;
    use crate::store::{Store, StoreError, Version};

    fn rec(serial: u64, version: u64, name: &str) -> Record {
        Record {
            version,
            ..Record::new(Serial(serial), "t", name)
        }
    }

    #[test]
    fn keeps_versions_latest_is_highest_and_a_conflict_stores_nothing() {
        let dir = tempfile::tempdir().expect("tempdir");
        let store = Store::open(&dir.path().join("s.redb")).expect("open");
        let out = store
            .put_exact(&[rec(7, 3, "a"), rec(7, 1, "b"), rec(8, 2, "c")])
            .expect("put");
        assert!(out.iter().all(|o| o.created));
        assert_eq!(store.versions(Serial(7)).expect("versions"), [1, 3]);
        let latest = store.get(Serial(7), Version::Latest).expect("get");
        assert_eq!(latest.map(|r| r.version), Some(3));
        // The same again writes nothing.
        let again = store.put_exact(&[rec(7, 1, "b")]).expect("again");
        assert!(!again[0].created);
        // A new record plus a conflicting one: neither is stored.
        let err = store
            .put_exact(&[rec(9, 1, "d"), rec(7, 3, "changed")])
            .expect_err("conflict");
        assert!(matches!(
            err,
            StoreError::VersionConflict {
                serial: Serial(7),
                version: 3
            }
        ));
        assert_eq!(store.get(Serial(9), Version::Latest).expect("get"), None);
        assert!(matches!(
            store.put_exact(&[rec(9, 0, "zero")]),
            Err(StoreError::VersionZero { serial: Serial(9) })
        ));
        assert_eq!(store.record_count().expect("count"), 3);
    }
}
