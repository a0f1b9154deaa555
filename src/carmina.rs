//! `ultraport carmina run FILE.c [--budget N]` and `ultraport carmina check FILE.c`: compile and run a
//! stand-alone Carmina C program with Psaltria.
//!
//! Exit status of `run`: `main`'s return value (`& 0xff`; 0 for `void main`); 2 for compile errors
//! (every diagnostic, `file:line:col` with the source line and a caret, on stderr); 3 for a runtime
//! fault or an exhausted instruction budget (the trap, with its position, on stderr). Standard output
//! receives the program's `printf`/`puts`/`putchar` text, also when it traps. `check` only compiles
//! (0 or 2). `#include "x"` is resolved relative to the including file's folder, `<x>` from
//! Psaltria's shipped headers; a tabula in a legion folder also finds `"ali.h"` (the ALI's
//! declarations) and `"<legion>.h"` (the folder's generated header of serials and parameter ids),
//! so `check` checks a tabula as the Nucleus compiles it.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;

use anyhow::{Context, Result};
use clap::Subcommand;
use psaltria::{CompileOptions, IncludeResolver, Instance, Limits, NoHost, Program, Value};

#[derive(Debug, clap::Args)]
pub struct CarminaArgs {
    #[command(subcommand)]
    pub command: CarminaCommand,
}

#[derive(Debug, Subcommand)]
pub enum CarminaCommand {
    /// Compiles FILE and runs its `main`; the exit status is main's return value.
    Run {
        /// The Carmina C source file.
        file: PathBuf,
        /// Instruction budget of the call of `main`.
        #[arg(long, default_value_t = Limits::default().instructions_per_call)]
        budget: u64,
        /// The dialect: c99 (default) or c89, which refuses each C99 feature by name.
        #[arg(long, value_enum, default_value_t = Dialect::C99)]
        std: Dialect,
        /// The tier that runs the code: the interpreter, or native code compiled with
        /// Cranelift (same checks, traps and instruction count).
        #[arg(long, value_enum, default_value_t = TierArg::Interpreter)]
        tier: TierArg,
        /// The program's arguments (after `--`): `main(int argc, char **argv)` gets FILE as
        /// `argv[0]` and these after it.
        #[arg(last = true)]
        args: Vec<String>,
    },
    /// Compiles FILE and prints its register IR (for compiler work; the format is not stable).
    Ir {
        /// The Carmina C source file.
        file: PathBuf,
    },
    /// Compiles FILE only: exit status 0, or 2 with the diagnostics on stderr.
    Check {
        /// The Carmina C source file.
        file: PathBuf,
        /// The dialect: c99 (default) or c89, which refuses each C99 feature by name.
        #[arg(long, value_enum, default_value_t = Dialect::C99)]
        std: Dialect,
    },
}

/// `--std`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Dialect {
    C89,
    C99,
}

impl Dialect {
    fn std(self) -> psaltria::Std {
        match self {
            Dialect::C89 => psaltria::Std::C89,
            Dialect::C99 => psaltria::Std::C99,
        }
    }
}

/// `--tier`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum TierArg {
    Interpreter,
    Compiled,
}

impl TierArg {
    pub fn tier(self) -> psaltria::Tier {
        match self {
            TierArg::Interpreter => psaltria::Tier::Interpreter,
            TierArg::Compiled => psaltria::Tier::Compiled,
        }
    }
}

/// Exit status for compile errors.
const COMPILE_ERROR: u8 = 2;
/// Exit status for a runtime fault or an exhausted budget.
const TRAPPED: u8 = 3;

/// Resolves `#include "x"` relative to the including file's folder; `<x>` falls back to the
/// built-in headers (by returning `None`).
#[derive(Debug)]
struct FileResolver;

impl IncludeResolver for FileResolver {
    fn resolve(&self, name: &str, system: bool, including_file: &str) -> Option<(String, String)> {
        if system {
            return None;
        }
        let dir = Path::new(including_file)
            .parent()
            .unwrap_or_else(|| Path::new(""));
        let path = dir.join(name);
        if let Ok(text) = std::fs::read_to_string(&path) {
            return Some((path.to_string_lossy().into_owned(), text));
        }
        // A tabula of a legion folder: the ALI header, and its legion's generated header.
        if name == "ali.h" {
            return Some(("ali.h".into(), nucleus::ali::ali_header()));
        }
        let legion = dir.file_name()?.to_str()?;
        if name.strip_suffix(".h") == Some(legion) {
            let loaded = tabularium::legion::Legion::load_dir(dir).ok()?;
            return Some((name.to_string(), loaded.header()));
        }
        None
    }
}

fn compile(
    file: &Path,
    limits: &Limits,
    std: Dialect,
) -> Result<std::result::Result<Program, String>> {
    let src =
        std::fs::read_to_string(file).with_context(|| format!("reading {}", file.display()))?;
    let opts = CompileOptions {
        limits: limits.clone(),
        resolver: &FileResolver,
        defines: Vec::new(),
        std: std.std(),
    };
    Ok(psaltria::compile(&file.to_string_lossy(), &src, &opts).map_err(|e| e.to_string()))
}

pub fn carmina(args: &CarminaArgs) -> Result<ExitCode> {
    match &args.command {
        CarminaCommand::Check { file, std } => match compile(file, &Limits::default(), *std)? {
            Ok(_) => Ok(ExitCode::SUCCESS),
            Err(diags) => {
                eprint!("{diags}");
                Ok(ExitCode::from(COMPILE_ERROR))
            }
        },
        CarminaCommand::Ir { file } => match compile(file, &Limits::default(), Dialect::C99)? {
            Ok(p) => {
                print!("{}", p.disassemble());
                Ok(ExitCode::SUCCESS)
            }
            Err(diags) => {
                eprint!("{diags}");
                Ok(ExitCode::from(COMPILE_ERROR))
            }
        },
        CarminaCommand::Run {
            file,
            budget,
            std,
            tier,
            args,
        } => {
            let limits = Limits {
                instructions_per_call: *budget,
                tier: tier.tier(),
                ..Limits::default()
            };
            let program = match compile(file, &limits, *std)? {
                Ok(p) => p,
                Err(diags) => {
                    eprint!("{diags}");
                    return Ok(ExitCode::from(COMPILE_ERROR));
                }
            };
            if !program.has_function("main") {
                eprintln!("{}: error: no function `main`", file.display());
                return Ok(ExitCode::from(COMPILE_ERROR));
            }
            let mut inst = match Instance::new(Arc::new(program), limits) {
                Ok(i) => i,
                Err(trap) => {
                    eprintln!("{trap}");
                    return Ok(ExitCode::from(TRAPPED));
                }
            };
            let params = inst
                .program()
                .signature("main")
                .map_or(0, |(params, _)| params.len());
            let call_args = match params {
                0 => Vec::new(),
                2 => {
                    let name = file.display().to_string();
                    let argv: Vec<&str> = std::iter::once(name.as_str())
                        .chain(args.iter().map(String::as_str))
                        .collect();
                    let Some(table) = inst.alloc_argv(&argv) else {
                        eprintln!(
                            "{}: the arguments do not fit in the instance's memory",
                            file.display()
                        );
                        return Ok(ExitCode::from(TRAPPED));
                    };
                    vec![Value::I32(argv.len() as i32), Value::U64(table)]
                }
                n => {
                    eprintln!(
                        "{}: error: `main` takes {n} parameters; C allows none or \
                         (int argc, char **argv)",
                        file.display()
                    );
                    return Ok(ExitCode::from(COMPILE_ERROR));
                }
            };
            if params == 0 && !args.is_empty() {
                eprintln!(
                    "{}: note: `main` takes no parameters; the arguments are ignored",
                    file.display()
                );
            }
            let result = inst.call(&mut NoHost, "main", &call_args);
            let mut stdout = std::io::stdout().lock();
            stdout.write_all(inst.take_output().as_bytes())?;
            stdout.flush()?;
            std::io::stderr().write_all(inst.take_error_output().as_bytes())?;
            match result {
                Ok(v) => Ok(ExitCode::from(status_of(&v))),
                // exit(status) ends the program with that status; it is not an error.
                Err(psaltria::Trap {
                    kind: psaltria::TrapKind::Exit { status },
                    ..
                }) => Ok(ExitCode::from((status & 0xff) as u8)),
                Err(trap) => {
                    eprintln!("{trap}");
                    Ok(ExitCode::from(TRAPPED))
                }
            }
        }
    }
}

/// The exit status for `main`'s return value: its low 8 bits.
fn status_of(v: &Value) -> u8 {
    match *v {
        Value::Void => 0,
        Value::I32(x) => (x & 0xff) as u8,
        Value::U32(x) => (x & 0xff) as u8,
        Value::I64(x) => (x & 0xff) as u8,
        Value::U64(x) => (x & 0xff) as u8,
        Value::F32(x) => (x as i64 & 0xff) as u8,
        Value::F64(x) => (x as i64 & 0xff) as u8,
    }
}
