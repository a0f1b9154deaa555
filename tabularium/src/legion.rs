//! Legions: folders of tabula sources (seed T5), and the [`Tabularium`] that holds the loaded legions.
//!
//! A legion folder holds one file per tabula portion, grouped by file stem: `Box.c` is the Procedural
//! portion of tabula `Box`, `Box.png` an item of its Data portion. Stems must be C identifiers, because
//! each tabula gets a serial constant `UM_TAB_<legion>_<stem>` in the legion header.
//!
//! Serials are derived from the qualified name (`legion/name`) with a 32-bit FNV-1a hash, so they stay
//! stable when tabulae are added or removed; a collision is reported as an error, never resolved silently.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::record::{DataEntry, DataKind, Procedural, Record, Reference};
use crate::serial::Serial;
use crate::tabula::{DataItem, Tabula};

#[derive(Debug, thiserror::Error)]
pub enum LegionError {
    #[error("{path}: cannot read: {source}")]
    Io {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: the legion name `{name}` is not a C identifier")]
    BadLegionName { path: PathBuf, name: String },
    #[error("{path}: the tabula name `{name}` is not a C identifier")]
    BadTabulaName { path: PathBuf, name: String },
    #[error("{path}: a tabula has at most one Carmina source; `{name}` already has {first}")]
    TwoSources {
        path: PathBuf,
        name: String,
        first: String,
    },
    #[error("serial collision: {a} and {b} both hash to {serial}; rename one of them")]
    SerialCollision {
        a: String,
        b: String,
        serial: Serial,
    },
    #[error("{path}:{line}: {what}")]
    BadInterface {
        path: PathBuf,
        line: usize,
        what: String,
    },
    #[error("legion `{0}` is loaded twice")]
    DuplicateLegion(String),
    #[error("no tabula `{0}` in the Tabularium")]
    UnknownName(String),
}

/// A loaded legion.
#[derive(Debug, Clone)]
pub struct Legion {
    pub name: String,
    pub tabulae: Vec<Tabula>,
}

fn is_identifier(s: &str) -> bool {
    let mut chars = s.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

fn fnv1a32(bytes: &[u8]) -> u32 {
    let mut h: u32 = 0x811c_9dc5;
    for &b in bytes {
        h ^= u32::from(b);
        h = h.wrapping_mul(0x0100_0193);
    }
    h
}

/// The serial of tabula `name` in `legion`.
pub fn serial_for(legion: &str, name: &str) -> Serial {
    // Keep serials positive as 32-bit signed values too, and never zero (zero means "none" in ALI calls).
    let h = fnv1a32(format!("{legion}/{name}").as_bytes()) & 0x7fff_ffff;
    Serial(u64::from(h.max(1)))
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> LegionError + '_ {
    move |source| LegionError::Io {
        path: path.to_path_buf(),
        source,
    }
}

impl Legion {
    /// Loads the legion in folder `dir`; the legion is named after the folder.
    pub fn load_dir(dir: &Path) -> Result<Legion, LegionError> {
        let name = dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        if !is_identifier(&name) {
            return Err(LegionError::BadLegionName {
                path: dir.to_path_buf(),
                name,
            });
        }
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .map_err(io(dir))?
            .map(|e| e.map(|e| e.path()).map_err(io(dir)))
            .collect::<Result<_, _>>()?;
        entries.sort();
        let mut by_name: BTreeMap<String, Tabula> = BTreeMap::new();
        for path in entries.into_iter().filter(|p| p.is_file()) {
            let file_name = path
                .file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            if file_name.starts_with('.') {
                continue;
            }
            let stem = path
                .file_stem()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default();
            let ext = path
                .extension()
                .map(|e| e.to_string_lossy().to_ascii_lowercase());
            if !is_identifier(&stem) {
                return Err(LegionError::BadTabulaName { path, name: stem });
            }
            let tabula = by_name.entry(stem.clone()).or_insert_with(|| Tabula {
                serial: serial_for(&name, &stem),
                legion: name.clone(),
                name: stem.clone(),
                procedural: None,
                data: BTreeMap::new(),
                interface: Vec::new(),
                version: None,
            });
            let bytes = std::fs::read(&path).map_err(io(&path))?;
            if ext.as_deref() == Some("c") {
                if let Some((first, _)) = &tabula.procedural {
                    return Err(LegionError::TwoSources {
                        path: path.clone(),
                        name: stem,
                        first: first.clone(),
                    });
                }
                let source = String::from_utf8(bytes).map_err(|e| LegionError::Io {
                    path: path.clone(),
                    source: std::io::Error::new(std::io::ErrorKind::InvalidData, e),
                })?;
                tabula.procedural = Some((path.display().to_string(), source));
            } else if ext.as_deref() == Some("interface") {
                tabula.interface = crate::interface::parse(&path, &bytes)?;
            } else {
                tabula.data.insert(
                    file_name.clone(),
                    DataItem {
                        name: file_name,
                        bytes,
                    },
                );
            }
        }
        Ok(Legion {
            name,
            tabulae: by_name.into_values().collect(),
        })
    }

    /// The generated header of serial constants, `<legion>.h`.
    pub fn header(&self) -> String {
        let guard = format!("UM_LEGION_{}_H", self.name.to_ascii_uppercase());
        let mut out = format!(
            "/* Generated by the Tabularium from legion `{}`: serial numbers of its tabulae. */\n#ifndef {guard}\n#define {guard}\n",
            self.name
        );
        for t in &self.tabulae {
            out.push_str(&format!("#define {} {}u\n", t.constant_name(), t.serial.0));
            for (k, p) in t.interface.iter().enumerate() {
                let id = crate::tabula::PARAM_ID_BASE + k as u32;
                out.push_str(&format!("#define {} {id}u\n", t.param_constant(&p.name)));
            }
        }
        out.push_str("#endif\n");
        out
    }
}

impl Legion {
    /// The legion's tabulae as store records (version 1, the Interface from `Name.interface`,
    /// Procedural not yet tagged as compiled). The source path is kept relative,
    /// `<legion>/<file>`, so the record does not depend on where the folder lies. References are the
    /// `UM_TAB_<legion>_<name>` constants of this legion that the source mentions, unpinned.
    pub fn records(&self) -> Vec<Record> {
        let prefix = format!("UM_TAB_{}_", self.name);
        let by_name: BTreeMap<&str, Serial> = self
            .tabulae
            .iter()
            .map(|t| (t.name.as_str(), t.serial))
            .collect();
        self.tabulae
            .iter()
            .map(|t| {
                let mut record = Record::new(t.serial, &t.legion, &t.name);
                record.interface = t.interface.clone();
                if let Some((path, source)) = &t.procedural {
                    let file = Path::new(path)
                        .file_name()
                        .map(|f| f.to_string_lossy().into_owned())
                        .unwrap_or_default();
                    let mut refs: Vec<Reference> = identifiers(source)
                        .filter_map(|id| id.strip_prefix(&prefix))
                        .filter_map(|name| by_name.get(name).copied())
                        .filter(|s| *s != t.serial)
                        .map(|serial| Reference {
                            serial,
                            pinned: None,
                        })
                        .collect();
                    refs.sort();
                    refs.dedup();
                    record.references = refs;
                    record.procedural = Some(Procedural {
                        source_path: format!("{}/{file}", self.name),
                        source: source.clone(),
                        compiled: None,
                    });
                }
                record.data = t
                    .data
                    .values()
                    .map(|d| DataEntry {
                        name: d.name.clone(),
                        kind: DataKind::from_file_name(&d.name),
                        bytes: d.bytes.clone(),
                    })
                    .collect();
                record
            })
            .collect()
    }
}

/// The C identifiers of `source` (comments and strings included: a mention is enough).
fn identifiers(source: &str) -> impl Iterator<Item = &str> {
    source
        .split(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
        .filter(|w| w.starts_with(|c: char| c.is_ascii_alphabetic() || c == '_'))
}

/// The tabulae known to this Ultraport, by serial.
#[derive(Debug, Default, Clone)]
pub struct Tabularium {
    legions: Vec<Legion>,
    by_serial: BTreeMap<Serial, (usize, usize)>,
}

impl Tabularium {
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds a legion; on any error the Tabularium is left unchanged.
    pub fn add_legion(&mut self, legion: Legion) -> Result<(), LegionError> {
        if self.legions.iter().any(|l| l.name == legion.name) {
            return Err(LegionError::DuplicateLegion(legion.name));
        }
        let li = self.legions.len();
        let mut added: BTreeMap<Serial, (usize, usize)> = BTreeMap::new();
        for (ti, t) in legion.tabulae.iter().enumerate() {
            let clash = match (self.by_serial.get(&t.serial), added.get(&t.serial)) {
                (Some(&(l, i)), _) => Some(self.legions[l].tabulae[i].qualified_name()),
                (None, Some(&(_, i))) => Some(legion.tabulae[i].qualified_name()),
                (None, None) => None,
            };
            if let Some(b) = clash {
                return Err(LegionError::SerialCollision {
                    a: t.qualified_name(),
                    b,
                    serial: t.serial,
                });
            }
            added.insert(t.serial, (li, ti));
        }
        self.by_serial.extend(added);
        self.legions.push(legion);
        Ok(())
    }

    pub fn get(&self, serial: Serial) -> Option<&Tabula> {
        let &(l, t) = self.by_serial.get(&serial)?;
        self.legions.get(l)?.tabulae.get(t)
    }

    /// Looks a tabula up by `legion/name`.
    pub fn by_name(&self, qualified: &str) -> Result<&Tabula, LegionError> {
        let (legion, name) = qualified.split_once('/').unwrap_or(("", qualified));
        self.legions
            .iter()
            .filter(|l| legion.is_empty() || l.name == legion)
            .flat_map(|l| l.tabulae.iter())
            .find(|t| t.name == name)
            .ok_or_else(|| LegionError::UnknownName(qualified.to_string()))
    }

    pub fn legions(&self) -> &[Legion] {
        &self.legions
    }

    /// The header of a legion by its file name (`<legion>.h`), for `#include`.
    pub fn header(&self, file_name: &str) -> Option<String> {
        let stem = file_name.strip_suffix(".h")?;
        self.legions
            .iter()
            .find(|l| l.name == stem)
            .map(Legion::header)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn loads_a_legion_folder_and_writes_its_header() {
        let dir = std::env::temp_dir()
            .join(format!("legion-test-{}", std::process::id()))
            .join("demo_lib");
        std::fs::create_dir_all(&dir).expect("mkdir");
        std::fs::write(dir.join("Box.c"), "void _new_() {}").expect("write");
        std::fs::write(dir.join("Box.png"), [1u8, 2, 3]).expect("write");
        std::fs::write(dir.join("Grid.png"), [4u8]).expect("write");
        let legion = Legion::load_dir(&dir).expect("load");
        assert_eq!(legion.tabulae.len(), 2);
        let boxt = &legion.tabulae[0];
        assert_eq!(boxt.name, "Box");
        assert!(boxt.procedural.is_some());
        assert_eq!(boxt.data.len(), 1);
        let header = legion.header();
        assert!(
            header.contains(&format!("#define UM_TAB_demo_lib_Box {}u", boxt.serial.0)),
            "{header}"
        );
        let mut tab = Tabularium::new();
        tab.add_legion(legion.clone()).expect("add");
        assert_eq!(tab.get(boxt.serial).map(|t| t.name.as_str()), Some("Box"));
        assert_eq!(
            tab.by_name("demo_lib/Grid").map(|t| t.name.as_str()).ok(),
            Some("Grid")
        );
        assert!(matches!(
            tab.add_legion(legion),
            Err(LegionError::DuplicateLegion(_))
        ));
        std::fs::write(dir.join("bad-name.png"), [0u8]).expect("write");
        let err = Legion::load_dir(&dir).expect_err("bad name");
        assert!(err.to_string().contains("bad-name"), "{err}");
        std::fs::remove_dir_all(dir.parent().expect("parent")).ok();
    }
}
