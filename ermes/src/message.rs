//! The message enum and its envelope.

use serde::{Deserialize, Serialize};

use crate::address::Address;
use crate::scene::SgMessage;

/// One tick of the time base (seed R1–R3): the frame index and the simulation time it stands for.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Tick {
    pub frame: u64,
    /// Simulation time in seconds since the channel started.
    pub time_s: f64,
}

/// Everything that crosses a subsystem boundary.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Message {
    /// The scene-graph interface of Specus.
    Sg(SgMessage),
    /// A time-base tick, for the Avatar and every tabula subscribed to time.
    Tick(Tick),
    /// A message between tabulae: an author-defined type and payload.
    User { kind: u32, payload: Vec<u8> },
}

impl Message {
    /// A short name of the message kind, for listings and errors.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Message::Sg(sg) => sg.kind_name(),
            Message::Tick(_) => "Tick",
            Message::User { .. } => "User",
        }
    }
}

/// A message in flight: who sent it, where it goes, and its place in the global order.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Envelope {
    /// Global sequence number, assigned by the bus when the message is posted.
    pub seq: u64,
    pub from: Address,
    pub to: Address,
    pub body: Message,
}
