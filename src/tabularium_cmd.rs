//! `ultraport tabularium ls | show SERIAL | verify | gc | serve | fetch [--db PATH]`: the local store of
//! tabula records, and the Primum Tabularium.
//!
//! SERIAL is a number (`123` or `#123`) or a qualified name `legion/name`. `verify` exits non-zero when
//! it finds any problem, after listing them all. `gc` removes versions that are no longer live (the
//! rule is in `tabularium::store`). `serve` serves the store over HTTP; `fetch SERIAL[@VERSION] --remote
//! URL` and `show SERIAL --remote URL` fetch a tabula and what it references when they are missing
//! (`remote.rs`).

pub(crate) mod remote;

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use tabularium::{ParamValue, Serial, Store, Version};

use crate::legion_cmd::db_path;

#[derive(Debug, clap::Args)]
pub struct TabulariumArgs {
    #[command(subcommand)]
    command: TabulariumCommand,
    /// The store file (default: $XDG_DATA_HOME/ultraport/tabularium.redb).
    #[arg(long, global = true)]
    db: Option<PathBuf>,
}

#[derive(Debug, clap::Subcommand)]
enum TabulariumCommand {
    /// Lists every tabula: serial, latest version, stored versions, name.
    Ls,
    /// Shows one tabula record.
    Show {
        /// A serial (`123`, `#123`) or `legion/name`.
        serial: String,
        /// A version (default: the latest).
        #[arg(long)]
        version: Option<u64>,
        /// A Primum Tabularium to fetch the tabula (and what it references) from when missing.
        #[arg(long, value_name = "URL")]
        remote: Option<String>,
    },
    /// Checks every record's checksum and that every reference resolves.
    Verify,
    /// Removes versions that are neither latest nor pinned by a live version.
    Gc,
    /// Serves the store over HTTP as a Primum Tabularium, until stopped.
    Serve(remote::ServeArgs),
    /// Fetches a tabula and everything it references from a Primum Tabularium into the store.
    Fetch(remote::FetchArgs),
}

fn parse_serial(store: &Store, s: &str) -> Result<Serial> {
    if let Ok(n) = s.trim_start_matches('#').parse::<u64>() {
        return Ok(Serial(n));
    }
    store
        .list()?
        .into_iter()
        .find(|l| l.name.as_deref() == Some(s))
        .map(|l| l.serial)
        .with_context(|| format!("no tabula `{s}` in the store"))
}

fn value(v: &ParamValue) -> String {
    match v {
        ParamValue::Bool(b) => b.to_string(),
        ParamValue::Int(i) => i.to_string(),
        ParamValue::Float(f) => f.to_string(),
        ParamValue::Text(t) => format!("{t:?}"),
        ParamValue::Vec3([x, y, z]) => format!("({x}, {y}, {z})"),
        ParamValue::Tabula(s) => s.to_string(),
    }
}

pub fn tabularium(args: &TabulariumArgs) -> Result<()> {
    let path = db_path(args.db.as_ref())?;
    // Fetching creates the store; every other command needs one.
    let fetches = matches!(
        args.command,
        TabulariumCommand::Fetch(_)
            | TabulariumCommand::Show {
                remote: Some(_),
                ..
            }
    );
    if !path.exists() && !fetches {
        bail!(
            "no tabularium store at {} (build a legion first, or pass --db)",
            path.display()
        );
    }
    // Only gc and fetching write; every other command opens the file read-only and never changes it
    // (except to repair a store a crash left unclean, which only rolls back what was never committed).
    let store = if fetches || matches!(args.command, TabulariumCommand::Gc) {
        Store::open(&path)?
    } else {
        // A store a crash left unclean is repaired to its last commit first (said on stderr).
        let (store, repaired) = Store::open_read_only_repairing(&path)?;
        if repaired {
            eprintln!(
                "note: {} was not closed cleanly; repaired to its last committed transaction",
                path.display()
            );
        }
        store
    };
    match &args.command {
        TabulariumCommand::Ls => {
            let list = store.list()?;
            println!("{:>12} {:>7} {:>8}  name", "serial", "latest", "versions");
            for l in &list {
                println!(
                    "{:>12} {:>7} {:>8}  {}",
                    l.serial.0,
                    l.latest,
                    l.versions,
                    l.name.as_deref().unwrap_or("<unreadable>")
                );
            }
            println!("{} tabulae in {}", list.len(), path.display());
        }
        TabulariumCommand::Show {
            serial,
            version,
            remote,
        } => {
            let serial = parse_serial(&store, serial)?;
            let want = version.map_or(Version::Latest, Version::Exact);
            if let Some(url) = remote {
                remote::ensure(&store, url, serial, want, Default::default())?;
            }
            let Some(r) = store.get(serial, want)? else {
                bail!("tabula {serial} ({want}) is not in {}", path.display());
            };
            let versions = store.versions(serial)?;
            println!("tabula {} v{} {}", r.serial, r.version, r.qualified_name());
            println!("  versions stored: {versions:?}");
            println!("  interface: {} parameter(s)", r.interface.len());
            for p in &r.interface {
                let range = p
                    .range
                    .map(|(lo, hi)| format!(" in [{lo}, {hi}]"))
                    .unwrap_or_default();
                println!(
                    "    {}: {} = {}{range}  {}",
                    p.name,
                    p.default.type_name(),
                    value(&p.default),
                    p.description
                );
            }
            match &r.procedural {
                None => println!("  procedural: none"),
                Some(p) => {
                    println!(
                        "  procedural: {} ({} bytes, {} lines)",
                        p.source_path,
                        p.source.len(),
                        p.source.lines().count()
                    );
                    match &p.compiled {
                        Some(c) => {
                            println!("    compiled by {} sha256 {}", c.compiler, c.hash_hex())
                        }
                        None => println!("    not compiled"),
                    }
                }
            }
            println!("  data: {} item(s)", r.data.len());
            for d in &r.data {
                println!(
                    "    {} ({}, {} bytes)",
                    d.name,
                    d.kind.name(),
                    d.bytes.len()
                );
            }
            println!("  references: {}", r.references.len());
            for reference in &r.references {
                let v = reference.pinned.map_or(Version::Latest, Version::Exact);
                let target = match store.get(reference.serial, v) {
                    Ok(Some(t)) => format!("{} v{}", t.qualified_name(), t.version),
                    Ok(None) => "<dangling>".to_string(),
                    Err(e) => format!("<{e}>"),
                };
                println!("    {} ({v}) -> {target}", reference.serial);
            }
        }
        TabulariumCommand::Verify => {
            let report = store.verify()?;
            for p in &report.problems {
                println!("problem: {p}");
            }
            println!(
                "verified {} record(s) of {} tabulae: {} problem(s)",
                report.records,
                report.serials,
                report.problems.len()
            );
            if !report.problems.is_empty() {
                bail!("{} problem(s) in {}", report.problems.len(), path.display());
            }
        }
        TabulariumCommand::Serve(serve) => remote::serve(store, &path, serve)?,
        TabulariumCommand::Fetch(fetch) => remote::fetch(&store, fetch)?,
        TabulariumCommand::Gc => {
            let report = store.gc()?;
            for (s, v) in &report.removed {
                println!("removed {s} v{v}");
            }
            println!(
                "gc: kept {} record(s), removed {}",
                report.kept,
                report.removed.len()
            );
        }
    }
    Ok(())
}
