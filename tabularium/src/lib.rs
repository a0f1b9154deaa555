//! Tabularium: where tabulae live (seed T1–T5).
//!
//! A tabula is the basic brick of a world: a record named by a serial number, with an Interface
//! (parameters), an optional Procedural portion (Carmina C source) and a Data portion (images, meshes...).
//! Tabulae are grouped in legions. This crate holds the record types ([`tabula`]), serial numbers
//! ([`serial`]) and legions loaded from a source folder ([`legion`]), including the generated header of
//! serial constants (`UM_TAB_<legion>_<name>`) that Carmina code includes.

pub mod legion;
pub mod serial;
pub mod tabula;

pub use legion::{Legion, LegionError, Tabularium};
pub use serial::Serial;
pub use tabula::{DataItem, Tabula};
