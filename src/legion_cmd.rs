//! `ultraport legion build DIR [--db PATH] [--header-out PATH]` and `ultraport legion header NAME`.
//!
//! `build` loads the legion folder (`tabularium::Legion::load_dir`), compiles every Procedural portion
//! with Psaltria (a compile error fails the build and writes nothing), tags each with the compiler
//! version and the SHA-256 of the translation unit it compiled (source plus included headers), and
//! stores the records, the legion's membership and its generated header `<legion>.h` in one
//! transaction. Rebuilding an unchanged legion writes nothing; a changed tabula gets a new version.
//!
//! The header lives in the store, not in the source folder (a build never writes into its input):
//! `--header-out PATH` also writes it to a file, and `legion header NAME` prints it from the store.

use std::cell::RefCell;
use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use psaltria::{CompileOptions, IncludeResolver, Limits};
use tabularium::{Compiled, Legion, Store};

#[derive(Debug, clap::Args)]
pub struct LegionArgs {
    #[command(subcommand)]
    command: LegionCommand,
    /// The store file (default: $XDG_DATA_HOME/ultraport/tabularium.redb).
    #[arg(long, global = true)]
    db: Option<PathBuf>,
}

#[derive(Debug, clap::Subcommand)]
enum LegionCommand {
    /// Compiles a legion folder into the store; given a channel folder (with `channel.toml`),
    /// builds each of its legions and stores the channel itself, so `play N` plays it from there.
    Build {
        dir: PathBuf,
        /// Also write the generated `<legion>.h` to this file.
        #[arg(long)]
        header_out: Option<PathBuf>,
    },
    /// Prints the generated header of a built legion.
    Header { name: String },
}

/// The store file: `--db` or the per-user default.
pub fn db_path(db: Option<&PathBuf>) -> Result<PathBuf> {
    match db {
        Some(p) => Ok(p.clone()),
        None => tabularium::store::default_path()
            .context("no home folder for the default store; pass --db PATH"),
    }
}

/// The compiler version tag stored with compiled Procedural portions. Psaltria is versioned with the
/// workspace, so the workspace version names it.
pub fn compiler_tag() -> String {
    format!("psaltria {}", env!("CARGO_PKG_VERSION"))
}

/// Resolves `ali.h`, this legion's header and headers of legions already in the store, recording the
/// text of each include for the content hash.
struct Resolver<'a> {
    ali: &'a str,
    legion: &'a Legion,
    store: &'a Store,
    seen: RefCell<Vec<String>>,
}

impl IncludeResolver for Resolver<'_> {
    fn resolve(&self, name: &str, _system: bool, _from: &str) -> Option<(String, String)> {
        let found = if name == "ali.h" {
            Some(("<nucleus>/ali.h".to_string(), self.ali.to_string()))
        } else if name == format!("{}.h", self.legion.name) {
            Some((format!("<tabularium>/{name}"), self.legion.header()))
        } else {
            let stem = name.strip_suffix(".h")?;
            let text = self.store.legion_header(stem).ok().flatten()?;
            Some((format!("<tabularium>/{name}"), text))
        };
        if let Some((_, text)) = &found {
            self.seen.borrow_mut().push(text.clone());
        }
        found
    }
}

pub fn legion(args: &LegionArgs) -> Result<()> {
    let path = db_path(args.db.as_ref())?;
    match &args.command {
        LegionCommand::Build { dir, header_out } if dir.join("channel.toml").is_file() => {
            if header_out.is_some() {
                bail!(
                    "--header-out names one legion's header; {} is a channel folder",
                    dir.display()
                );
            }
            let mut legions: Vec<PathBuf> = std::fs::read_dir(dir)
                .with_context(|| format!("listing {}", dir.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_dir())
                .collect();
            legions.sort();
            for legion in &legions {
                build_legion(legion, &path, None)?;
            }
            let (record, unchanged) = crate::stored_channel::store_channel(dir, &path)?;
            println!(
                "channel {}: {} legion(s), stored as {} {}{}",
                dir.display(),
                legions.len(),
                record.serial,
                record.qualified_name(),
                if unchanged { ", unchanged" } else { "" }
            );
            Ok(())
        }
        LegionCommand::Build { dir, header_out } => build_legion(dir, &path, header_out.as_ref()),
        LegionCommand::Header { name } => {
            let store = Store::open_read_only(&path)?;
            match store.legion_header(name)? {
                Some(h) => {
                    print!("{h}");
                    Ok(())
                }
                None => bail!("no legion `{name}` in {}", path.display()),
            }
        }
    }
}

/// Compiles legion folder `dir` into the store at `path` (see the module doc).
fn build_legion(
    dir: &std::path::Path,
    path: &std::path::Path,
    header_out: Option<&PathBuf>,
) -> Result<()> {
    let path = path.to_path_buf();
    let legion = Legion::load_dir(dir)?;
    // Compile and check against a read-only open: an unchanged rebuild must leave the file
    // byte for byte as it was, and redb rewrites a file opened read-write when it closes.
    let mut store = if path.exists() {
        Store::open_read_only(&path)?
    } else {
        Store::open(&path)?
    };
    let ali = nucleus::ali::ali_header();
    let mut records = legion.records();
    let mut failures = Vec::new();
    for record in &mut records {
        let Some(procedural) = record.procedural.as_mut() else {
            continue;
        };
        let resolver = Resolver {
            ali: &ali,
            legion: &legion,
            store: &store,
            seen: RefCell::new(Vec::new()),
        };
        let options = CompileOptions {
            limits: Limits::default(),
            resolver: &resolver,
            defines: Vec::new(),
            std: Default::default(),
        };
        match psaltria::compile(&procedural.source_path, &procedural.source, &options) {
            Ok(_program) => {
                let seen = resolver.seen.borrow();
                let parts = std::iter::once(procedural.source.as_bytes())
                    .chain(seen.iter().map(String::as_bytes));
                procedural.compiled = Some(Compiled::of_parts(&compiler_tag(), parts));
            }
            Err(errors) => failures.push(format!("{}:\n{errors}", record.qualified_name())),
        }
    }
    if !failures.is_empty() {
        bail!(
            "legion `{}`: {} tabula(e) do not compile; nothing was stored\n{}",
            legion.name,
            failures.len(),
            failures.join("\n")
        );
    }
    let header = legion.header();
    let outcome = if store.legion_unchanged(&legion.name, &header, &records)? {
        tabularium::store::LegionOutcome {
            unchanged: records.len(),
            ..Default::default()
        }
    } else {
        drop(store);
        store = Store::open(&path)?;
        store.put_legion(&legion.name, &header, &records)?
    };
    println!(
        "legion {}: {} tabulae, {} new version(s), {} unchanged{} ({})",
        legion.name,
        records.len(),
        outcome.created.len(),
        outcome.unchanged,
        if outcome.is_noop() {
            ", nothing written"
        } else {
            ""
        },
        path.display()
    );
    for (serial, version) in &outcome.created {
        let name = records
            .iter()
            .find(|r| r.serial == *serial)
            .map(|r| r.qualified_name())
            .unwrap_or_default();
        println!("  new {serial} v{version} {name}");
    }
    if let Some(out) = header_out {
        std::fs::write(out, &header).with_context(|| format!("writing {}", out.display()))?;
        println!("header written to {}", out.display());
    }
    Ok(())
}
