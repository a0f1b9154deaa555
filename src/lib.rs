//! The Ultraport library behind the command line: the playback session (the Nucleus driven over
//! the time base, its messages applied to a Specus scene graph, rendered and recorded), the session
//! log that writes and reads a recording's grammar, and input scripts. The binary (`src/main.rs`)
//! parses commands and prints; `play` and `replay` both run through [`session`].

pub mod bus_link;
pub mod bus_parts;
pub mod bus_visitors;
pub mod input_script;
pub mod parts;
pub mod session;
pub mod session_log;
pub mod sh_store;
pub mod visitors;
