//! What the run and tiers fuzz targets share: the host, the small limits, the compilation of
//! the input, and the functions to call (included by each with `#[path]`).

use psaltria::{CompileOptions, Host, HostError, Limits, NoIncludes, Program, Value, compile};

/// Answers every import with a fixed value (converted by psaltria to the declared return type);
/// import 3 fails, so host errors are exercised too.
pub struct FuzzHost;

impl Host for FuzzHost {
    fn call(&mut self, import: usize, _args: &[Value]) -> Result<Value, HostError> {
        if import == 3 {
            Err(HostError("fuzz host error".into()))
        } else {
            Ok(Value::I32(import as i32))
        }
    }
}

/// Small limits: instruction budget, memory, call depth, source size.
pub fn limits() -> Limits {
    Limits {
        instructions_per_call: 200_000,
        max_call_depth: 64,
        memory_bytes: 64 * 1024,
        max_source_bytes: 64 * 1024,
        max_tokens: 200_000,
        ..Limits::default()
    }
}

/// The input compiled under `limits`, or `None` when it is not a valid program.
pub fn compile_input(src: &str, limits: &Limits) -> Option<Program> {
    let opts = CompileOptions {
        limits: limits.clone(),
        resolver: &NoIncludes,
        defines: vec![],
        std: Default::default(),
    };
    compile("fuzz.c", src, &opts).ok()
}

/// The parameterless functions to call (at most 4).
pub fn entry_names(program: &Program) -> Vec<String> {
    program
        .functions()
        .filter(|n| program.signature(n).is_some_and(|(p, _)| p.is_empty()))
        .map(str::to_string)
        .take(4)
        .collect()
}
