//! [`Store::tabularium_for`]: what the Nucleus needs to play a tabula from the store — the tabula and,
//! transitively, every tabula it references — read from one consistent snapshot into the in-memory
//! [`Tabularium`] the Nucleus runs (legions rebuilt from the records, so their generated headers hold
//! the serial constants of the loaded tabulae).

use std::collections::{BTreeMap, VecDeque};

use super::{Store, StoreError, Version};
use crate::legion::{Legion, LegionError, Tabularium};
use crate::record::Record;
use crate::serial::Serial;
use crate::tabula::{DataItem, Tabula};

/// Why a tabula's closure could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum LoadError {
    #[error(transparent)]
    Store(#[from] StoreError),
    #[error("tabula {serial} is not in the store")]
    MissingRoot { serial: Serial },
    #[error("tabula {from} references {serial} ({version}), which is not in the store")]
    Missing {
        from: String,
        serial: Serial,
        version: Version,
    },
    #[error(transparent)]
    Legion(#[from] LegionError),
}

/// The in-memory form of a stored record (the references stay in the store).
pub fn to_tabula(r: &Record) -> Tabula {
    Tabula {
        interface: r.interface.clone(),
        version: Some(r.version),
        serial: r.serial,
        legion: r.legion.clone(),
        name: r.name.clone(),
        procedural: r
            .procedural
            .as_ref()
            .map(|p| (p.source_path.clone(), p.source.clone())),
        data: r
            .data
            .iter()
            .map(|d| {
                (
                    d.name.clone(),
                    DataItem {
                        name: d.name.clone(),
                        bytes: d.bytes.clone(),
                    },
                )
            })
            .collect(),
    }
}

impl Store {
    /// `root` (latest version) and everything it references, breadth first: an unpinned reference
    /// loads its target's latest version, a pinned one that version (the first version reached of a
    /// serial is the one kept).
    pub fn tabularium_for(&self, root: Serial) -> Result<Tabularium, LoadError> {
        let snap = self.snapshot()?;
        let first = snap
            .get(root, Version::Latest)?
            .ok_or(LoadError::MissingRoot { serial: root })?;
        let mut loaded: BTreeMap<Serial, Record> = BTreeMap::new();
        let mut queue = VecDeque::from([first]);
        while let Some(r) = queue.pop_front() {
            if loaded.contains_key(&r.serial) {
                continue;
            }
            for reference in &r.references {
                if loaded.contains_key(&reference.serial) {
                    continue;
                }
                let version = reference.pinned.map_or(Version::Latest, Version::Exact);
                let target =
                    snap.get(reference.serial, version)?
                        .ok_or_else(|| LoadError::Missing {
                            from: r.qualified_name(),
                            serial: reference.serial,
                            version,
                        })?;
                queue.push_back(target);
            }
            loaded.insert(r.serial, r);
        }
        let mut legions: BTreeMap<String, Vec<Tabula>> = BTreeMap::new();
        for r in loaded.values() {
            legions
                .entry(r.legion.clone())
                .or_default()
                .push(to_tabula(r));
        }
        let mut tabularium = Tabularium::new();
        for (name, mut tabulae) in legions {
            tabulae.sort_by(|a, b| a.name.cmp(&b.name));
            tabularium.add_legion(Legion { name, tabulae })?;
        }
        Ok(tabularium)
    }
}

#[cfg(test)]
mod tests {
    use crate::record::{Procedural, Reference};
    use crate::{Record, Serial, Store};

    #[test]
    fn loads_the_closure_of_references_and_nothing_else() {
        let dir = tempfile::tempdir().expect("tempdir");
        let store = Store::open(&dir.path().join("s.redb")).expect("open");
        let mut a = Record::new(Serial(1), "lib", "A");
        a.procedural = Some(Procedural {
            source_path: "lib/A.c".into(),
            source: "void _new_() {}".into(),
            compiled: None,
        });
        a.references = vec![Reference {
            serial: Serial(2),
            pinned: None,
        }];
        let mut b = Record::new(Serial(2), "img", "B");
        b.references = vec![Reference {
            serial: Serial(1),
            pinned: None,
        }];
        let c = Record::new(Serial(3), "lib", "C");
        store.put_many(&[a, b, c]).expect("put");
        let t = store.tabularium_for(Serial(1)).expect("closure");
        assert!(t.get(Serial(1)).is_some_and(|t| t.procedural.is_some()));
        assert!(t.get(Serial(2)).is_some());
        assert!(t.get(Serial(3)).is_none(), "not referenced");
        assert!(
            t.header("lib.h")
                .is_some_and(|h| h.contains("UM_TAB_lib_A 1u"))
        );
        let mut d = Record::new(Serial(4), "lib", "D");
        d.references = vec![Reference {
            serial: Serial(9),
            pinned: None,
        }];
        store.put(&d).expect("put");
        let err = store.tabularium_for(Serial(4)).expect_err("dangling");
        assert!(err.to_string().contains("references #9"), "{err}");
        assert!(store.tabularium_for(Serial(77)).is_err());
    }
}
