//! Addresses: every envelope names its sender and its destination.

use serde::{Deserialize, Serialize};

/// A live tabula instance inside one Nucleus. Ids are never reused within a session.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct InstanceId(pub u32);

/// The fixed parts of a running Ultraport.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Subsystem {
    /// The Nucleus itself (time base, generation, statistics).
    Nucleus,
    /// The Specus: the scene graph and the renderer.
    Specus,
    /// Part `K` (from 1) of a Nucleus spread over processes (`ultraport nucleus --part K`): it
    /// hosts cellula subtrees the world delegated to it.
    NucleusPart(u16),
}

/// Where a message goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Address {
    Tabula(InstanceId),
    Subsystem(Subsystem),
    /// A broadcast group: delivered to every member at the time of delivery.
    Group(u32),
}

impl std::fmt::Display for Address {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Address::Tabula(id) => write!(f, "tabula#{}", id.0),
            Address::Subsystem(Subsystem::Nucleus) => f.write_str("nucleus"),
            Address::Subsystem(Subsystem::Specus) => f.write_str("specus"),
            Address::Subsystem(Subsystem::NucleusPart(k)) => write!(f, "nucleus.part#{k}"),
            Address::Group(g) => write!(f, "group#{g}"),
        }
    }
}
