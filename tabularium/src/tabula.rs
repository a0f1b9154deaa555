//! The tabula record: interface, procedural and data portions (seed T2).

use std::collections::BTreeMap;

use crate::serial::Serial;

/// One named item of a tabula's Data portion, e.g. `image.png`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DataItem {
    pub name: String,
    pub bytes: Vec<u8>,
}

/// A tabula as loaded from a legion.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Tabula {
    pub serial: Serial,
    pub legion: String,
    pub name: String,
    /// The Procedural portion: Carmina C source, with the path it was read from (for diagnostics).
    pub procedural: Option<(String, String)>,
    /// The Data portion, by item name.
    pub data: BTreeMap<String, DataItem>,
}

impl Tabula {
    /// `legion/name`, the tabula's human-readable identity.
    pub fn qualified_name(&self) -> String {
        format!("{}/{}", self.legion, self.name)
    }

    /// The constant Carmina code uses for this tabula's serial, `UM_TAB_<legion>_<name>`.
    pub fn constant_name(&self) -> String {
        format!("UM_TAB_{}_{}", self.legion, self.name)
    }
}
