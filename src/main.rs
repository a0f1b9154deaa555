//! `ultraport`: the command line of the Ultraport runtime.
//!
//! `ultraport play CHANNEL --frames N --out DIR` plays a numbered channel headless and writes one PNG per
//! frame; `ultraport import MODEL.gltf` turns a glTF model into tabulae that `play --tabula` plays, and
//! `ultraport export TABULA OUT.glb` writes what a tabula draws back as glTF.
//! Errors are printed as a chain of causes, with a non-zero exit status, never as a panic.

mod bench;
mod carmina;
mod export_cmd;
mod import_cmd;
mod legion_cmd;
mod nucleus_part;
mod play;
mod play_output;
mod replay;
mod replay_part;
mod stored_channel;
mod tabularium_cmd;
mod view;
mod watch;

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[derive(Debug, Parser)]
#[command(
    name = "ultraport",
    version,
    about = "Ultraport: a runtime for explorable 3D worlds made of tabulae"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Plays a channel headless, rendering each frame off-screen to DIR/frame-NNNN.png.
    Play(Box<play::PlayArgs>),
    /// Opens the desktop ultranaut viewer on a channel.
    View(view::ViewArgs),
    /// Renders a world another process serves (`play CHANNEL --bus URL --serve`) from its NATS server.
    Watch(watch::WatchArgs),
    /// Runs a part of a world's Nucleus in this process (`play --serve --delegate`): hosts the
    /// cellula subtrees the world hands it.
    Nucleus(nucleus_part::NucleusPartArgs),
    /// Re-runs a recorded session: checks it, lists it, or renders it.
    Replay(replay::ReplayArgs),
    /// Runs a benchmark and writes its JSON report.
    Bench(bench::BenchArgs),
    /// Compiles and runs (or only checks) a stand-alone Carmina C program.
    Carmina(carmina::CarminaArgs),
    /// Builds legion folders into the local Tabularium store.
    Legion(legion_cmd::LegionArgs),
    /// Lists, shows, verifies and garbage-collects the local Tabularium store.
    Tabularium(tabularium_cmd::TabulariumArgs),
    /// Imports a glTF 2.0 model (.gltf or .glb) into the local Tabularium store as tabulae.
    Import(import_cmd::ImportArgs),
    /// Writes a tabula's subtree, as the scene graph draws it, as a glTF 2.0 binary (.glb).
    Export(export_cmd::ExportArgs),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Play(args) => play::play(&args).map(|()| ExitCode::SUCCESS),
        Command::View(args) => view::view(args).map(|()| ExitCode::SUCCESS),
        Command::Watch(args) => watch::watch(&args).map(|()| ExitCode::SUCCESS),
        Command::Nucleus(args) => nucleus_part::run(&args).map(|()| ExitCode::SUCCESS),
        Command::Replay(args) => replay::replay(&args).map(|()| ExitCode::SUCCESS),
        Command::Bench(args) => bench::bench(&args).map(|()| ExitCode::SUCCESS),
        // `carmina run` exits with the program's own status.
        Command::Carmina(args) => carmina::carmina(&args),
        Command::Legion(args) => legion_cmd::legion(&args).map(|()| ExitCode::SUCCESS),
        Command::Tabularium(args) => tabularium_cmd::tabularium(&args).map(|()| ExitCode::SUCCESS),
        Command::Import(args) => import_cmd::import(&args).map(|()| ExitCode::SUCCESS),
        Command::Export(args) => export_cmd::export(&args).map(|()| ExitCode::SUCCESS),
    };
    match result {
        Ok(code) => code,
        Err(err) => {
            eprintln!("error: {err}");
            for cause in err.chain().skip(1) {
                eprintln!("  caused by: {cause}");
            }
            ExitCode::FAILURE
        }
    }
}
