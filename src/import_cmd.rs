//! `ultraport import MODEL.gltf|.glb [--legion NAME] [--db PATH]`: a glTF 2.0 model into the local
//! Tabularium store (the importer is `tabularium::import`, its layout in that module's doc).
//!
//! The model is read and checked whole, then every generated Carmina C source is compiled with
//! Psaltria against `ali.h` and the import's headers (a failure stores nothing; each record is tagged
//! with what it was compiled with, as `legion build` does), then all records are written in one
//! transaction. Re-importing an unchanged model writes nothing. The command prints what it stored and
//! how to play it: `ultraport play --db PATH --tabula <legion>/View`.

use std::cell::RefCell;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use psaltria::{CompileOptions, IncludeResolver, Limits};
use tabularium::import::{Import, ImportOptions, ShImport, StoreOutcome};
use tabularium::{Compiled, Store};

use crate::legion_cmd::{compiler_tag, db_path};

#[derive(Debug, clap::Args)]
pub struct ImportArgs {
    /// The glTF model (`.gltf` with its files beside it, or `.glb`).
    pub model: PathBuf,
    /// The legion of its tabulae (default: the file name as a C identifier).
    #[arg(long)]
    pub legion: Option<String>,
    /// The store file (default: $XDG_DATA_HOME/ultraport/tabularium.redb).
    #[arg(long)]
    pub db: Option<PathBuf>,
    /// Light the view (`<legion>/View`) by spherical harmonics: a lighter (order 4, shadowed,
    /// a graded sky) instead of the ambient light.
    #[arg(long)]
    pub sh: bool,
    /// With --sh: samples per vertex.
    #[arg(long, default_value_t = 256, value_parser = clap::value_parser!(u32).range(16..=65536))]
    pub sh_samples: u32,
    /// With --sh: bounces of interreflection.
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u32).range(0..=4))]
    pub sh_bounces: u32,
    /// With --sh: triangles longer than the model's bounds diagonal over this are subdivided for
    /// the precompute and drawing (0: as given), so large flat faces get their shadows.
    #[arg(long, default_value_t = 64, value_parser = clap::value_parser!(u32).range(0..=4096))]
    pub sh_subdivide: u32,
    /// Which of the model's scenes to import (`scenes[N]`; default: the model's `scene`, else the
    /// first).
    #[arg(long)]
    pub scene: Option<usize>,
    /// Which of the model's animations the view plays (`animations[N]`; default: the first).
    #[arg(long)]
    pub animation: Option<usize>,
}

impl ImportArgs {
    /// The SH lighting of the view, if asked for.
    fn sh(&self) -> Option<ShImport> {
        self.sh.then_some(ShImport {
            samples: self.sh_samples,
            bounces: self.sh_bounces,
            divisions: self.sh_subdivide,
        })
    }
}

/// Resolves `ali.h` and the import's own headers, recording what was included for the content hash.
struct Resolver<'a> {
    ali: &'a str,
    import: &'a Import,
    seen: RefCell<Vec<String>>,
}

impl IncludeResolver for Resolver<'_> {
    fn resolve(&self, name: &str, _system: bool, _from: &str) -> Option<(String, String)> {
        let found = if name == "ali.h" {
            Some(("<nucleus>/ali.h".to_string(), self.ali.to_string()))
        } else {
            self.import
                .header_for(name)
                .map(|h| (format!("<tabularium>/{name}"), h.to_string()))
        };
        if let Some((_, text)) = &found {
            self.seen.borrow_mut().push(text.clone());
        }
        found
    }
}

/// Compiles every generated source of `import` and tags it; all failures in one error.
fn compile_all(import: &mut Import) -> Result<()> {
    let ali = nucleus::ali::ali_header();
    let mut failures = Vec::new();
    let mut tags = Vec::new();
    for record in &import.records {
        let Some(procedural) = &record.procedural else {
            tags.push(None);
            continue;
        };
        let resolver = Resolver {
            ali: &ali,
            import,
            seen: RefCell::new(Vec::new()),
        };
        let options = CompileOptions {
            limits: Limits::default(),
            resolver: &resolver,
            defines: Vec::new(),
            std: Default::default(),
        };
        match psaltria::compile(&procedural.source_path, &procedural.source, &options) {
            Ok(_) => {
                let seen = resolver.seen.borrow();
                let parts = std::iter::once(procedural.source.as_bytes())
                    .chain(seen.iter().map(String::as_bytes));
                tags.push(Some(Compiled::of_parts(&compiler_tag(), parts)));
            }
            Err(errors) => {
                failures.push(format!("{}:\n{errors}", record.qualified_name()));
                tags.push(None);
            }
        }
    }
    if !failures.is_empty() {
        bail!(
            "{} generated tabula(e) do not compile; nothing was stored\n{}",
            failures.len(),
            failures.join("\n")
        );
    }
    for (record, tag) in import.records.iter_mut().zip(tags) {
        if let Some(p) = record.procedural.as_mut() {
            p.compiled = tag;
        }
    }
    Ok(())
}

/// Which of a model's scenes and animations to import (`None`: the default one).
#[derive(Debug, Clone, Copy, Default)]
pub struct Choice {
    pub scene: Option<usize>,
    pub animation: Option<usize>,
}

/// Reads, checks and compiles `model`: the records, not yet stored.
pub fn prepare(
    model: &Path,
    legion: Option<&str>,
    sh: Option<ShImport>,
    choice: Choice,
) -> Result<Import> {
    let options = ImportOptions {
        legion: legion.map(str::to_string),
        sh,
        scene: choice.scene,
        animation: choice.animation,
        ..ImportOptions::default()
    };
    let mut import = tabularium::import::import_file(model, &options)?;
    compile_all(&mut import).with_context(|| format!("importing {}", model.display()))?;
    Ok(import)
}

/// Stores a prepared import in one transaction. An import the store already holds is found through
/// a read-only open and writes nothing, not even the file's header (a read-write open of redb
/// rewrites the file when it closes).
pub fn store(import: &Import, db: &Path) -> Result<StoreOutcome> {
    if db.exists() {
        let (store, _) = Store::open_read_only_repairing(db)?;
        if import.is_stored_in(&store)? {
            return Ok(StoreOutcome {
                created: Vec::new(),
                unchanged: import.records.len(),
            });
        }
    }
    Ok(import.store(&Store::open(db)?)?)
}

/// Imports `model` into the store at `db`: read, check, compile, store (one transaction).
pub fn import_into(
    model: &Path,
    legion: Option<&str>,
    db: &Path,
) -> Result<(Import, StoreOutcome)> {
    let import = prepare(model, legion, None, Choice::default())?;
    let outcome = store(&import, db)?;
    Ok((import, outcome))
}

pub fn import(args: &ImportArgs) -> Result<()> {
    let db = db_path(args.db.as_ref())?;
    let started = std::time::Instant::now();
    let import = prepare(
        &args.model,
        args.legion.as_deref(),
        args.sh(),
        Choice {
            scene: args.scene,
            animation: args.animation,
        },
    )?;
    // Said before the transaction starts (and flushed), so a caller can tell the phases apart.
    let bytes: usize = import
        .records
        .iter()
        .flat_map(|r| r.data.iter().map(|d| d.bytes.len()))
        .sum();
    println!(
        "storing {} records ({:.1} MB of data) in {}, in one transaction",
        import.records.len(),
        bytes as f64 / 1e6,
        db.display()
    );
    std::io::Write::flush(&mut std::io::stdout()).context("writing to stdout")?;
    let outcome = store(&import, &db)?;
    let s = &import.stats;
    println!(
        "imported {} into legion {} ({}): {} tabulae ({} node(s), {} mesh(es), {} image(s){}), {} primitive(s), {} triangle(s), {} vertices in {:.0} ms",
        args.model.display(),
        import.legion,
        db.display(),
        import.records.len(),
        s.nodes,
        s.meshes,
        s.images,
        if s.images_shared > 0 {
            format!(", {} shared use(s)", s.images_shared)
        } else {
            String::new()
        },
        s.primitives,
        s.triangles,
        s.vertices,
        started.elapsed().as_secs_f64() * 1e3
    );
    println!(
        "  {} new version(s), {} unchanged{}",
        outcome.created.len(),
        outcome.unchanged,
        if outcome.created.is_empty() {
            ", nothing written"
        } else {
            ""
        }
    );
    if let Some((lo, hi)) = import.bounds {
        println!(
            "  bounds (Z-up, m): ({:.3}, {:.3}, {:.3}) .. ({:.3}, {:.3}, {:.3})",
            lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]
        );
    }
    for note in &s.notes {
        println!("  note: {note}");
    }
    println!(
        "  root tabula {}/Scene ({}); play it with: ultraport play --db {} --tabula {}/View",
        import.legion,
        import.root,
        db.display(),
        import.legion
    );
    for view in &s.camera_views {
        println!(
            "  the model's camera: ultraport play --db {} --tabula {view}",
            db.display()
        );
    }
    Ok(())
}
