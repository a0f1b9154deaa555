//! Nucleus: where the world evolves (seed N-1, E2, R3).
//!
//! The Nucleus holds the live tabula instances, each a Psaltria instance whose globals are the tabula's
//! state, and drives them by messages: a tabula runs only when something happens to it (its constructor
//! `_new_` when it is instanced, `_tick_` on each time-base tick if it defines one). Tabulae reach the
//! world through the ALI host interface ([`ali`]); the scene-graph calls become Ermes messages for Specus
//! ([`scene_out`]). A channel ([`channel`]) names the legions and the root tabula to start.
//!
//! Space is a tree of cellulae ([`cellula`]: frames with equations of motion, time periods and
//! path-relative transforms), and what is generated in it is chosen by the two-pass, resource-budgeted
//! generator ([`generation`]). The time base ([`timebase`]) runs creation and rendering in parallel
//! each period and adapts the resource budget from their timings.

pub mod ali;
pub mod ali_args;
mod ali_calls;
mod ali_canvas;
mod ali_cellula;
mod ali_constants;
mod ali_effects;
mod ali_interface;
mod ali_lights;
pub mod ali_messages;
mod ali_scene;
mod ali_shadows;
mod ali_table;
pub mod canvas;
pub mod cellula;
pub mod cellula_frame;
pub mod channel;
pub mod detail;
pub mod error;
pub mod generation;
pub mod nucleus;
pub mod scene_out;
pub mod timebase;

pub use channel::Channel;
pub use error::NucleusError;
pub use nucleus::{Delegation, Nucleus, NucleusLimits, VisitorAvatar, sg_messages};
