//! Tabularium: where tabulae live (seed T1–T5).
//!
//! A tabula is the basic brick of a world: a record named by a serial number, with an Interface
//! (parameters), an optional Procedural portion (Carmina C source) and a Data portion (images, meshes...).
//! Tabulae are grouped in legions. This crate holds the record types ([`tabula`]), serial numbers
//! ([`serial`]) and legions loaded from a source folder ([`legion`]), including the generated header of
//! serial constants (`UM_TAB_<legion>_<name>`) that Carmina code includes; the stored record and its
//! versioned binary format ([`record`], format spec in its module doc) and the local redb store of
//! records by serial and version ([`store`]); glTF import into tabulae ([`import`], its mesh format
//! in [`import::mesh`]); and, with the default feature `remote`, the Primum
//! Tabularium server and the client that fetches missing tabulae into the local store ([`remote`]).

pub mod import;
pub mod interface;
pub mod legion;
pub mod record;
#[cfg(feature = "remote")]
pub mod remote;
pub mod serial;
pub mod store;
pub mod tabula;

pub use legion::{Legion, LegionError, Tabularium};
pub use record::{
    Compiled, DataEntry, DataKind, DecodeError, DecodeErrorKind, Param, ParamValue, Procedural,
    Record, Reference,
};
pub use serial::Serial;
pub use store::{Store, StoreError, Version};
pub use tabula::{DataItem, Tabula};
