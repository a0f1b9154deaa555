//! Whole-system tests of the `ultraport` command, through the built binary: one test binary, whose
//! modules are its topics — `carmina run|check`, `import`, channel playback, record and replay,
//! `legion build` and `tabularium`, and the desktop viewer under Xvfb.

mod support;

#[path = "ultraport/architecture.rs"]
mod architecture;
#[path = "ultraport/bus.rs"]
mod bus;
#[path = "ultraport/carmina.rs"]
mod carmina;
#[path = "ultraport/city.rs"]
mod city;
#[path = "ultraport/distributed.rs"]
mod distributed;
#[path = "ultraport/import.rs"]
mod import;
#[path = "ultraport/play_output.rs"]
mod play_output;
#[path = "ultraport/playback.rs"]
mod playback;
#[path = "ultraport/replay.rs"]
mod replay;
#[path = "ultraport/tabularium.rs"]
mod tabularium_cli;
#[path = "ultraport/view.rs"]
mod view;
