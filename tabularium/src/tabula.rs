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
#[derive(Debug, Clone, PartialEq)]
pub struct Tabula {
    pub serial: Serial,
    pub legion: String,
    pub name: String,
    /// The Procedural portion: Carmina C source, with the path it was read from (for diagnostics).
    pub procedural: Option<(String, String)>,
    /// The Data portion, by item name.
    pub data: BTreeMap<String, DataItem>,
    /// The Interface portion: the parameters an instancing tabula may set, with defaults and ranges
    /// (parameter `k` is read and set as id [`PARAM_ID_BASE`]` + k`, the header's `UM_PARAM_*`).
    pub interface: Vec<crate::record::Param>,
    /// The version of the stored record it was loaded from (`None`: read from a legion folder).
    pub version: Option<u64>,
}

/// The id of a tabula's first Interface parameter (ids below it are the seed's shared ones, such as
/// `UM_VB_MESS_X_DIMENSION`, which no Interface declares).
pub const PARAM_ID_BASE: u32 = 1000;

impl Tabula {
    /// `legion/name`, the tabula's human-readable identity.
    pub fn qualified_name(&self) -> String {
        format!("{}/{}", self.legion, self.name)
    }

    /// The constant Carmina code uses for this tabula's serial, `UM_TAB_<legion>_<name>`.
    /// `UM_PARAM_<legion>_<name>_<param>`, the constant naming Interface parameter `param`.
    pub fn param_constant(&self, param: &str) -> String {
        format!("UM_PARAM_{}_{}_{param}", self.legion, self.name)
    }

    pub fn constant_name(&self) -> String {
        format!("UM_TAB_{}_{}", self.legion, self.name)
    }
}
