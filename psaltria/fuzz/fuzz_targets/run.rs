//! Fuzz target: arbitrary bytes → compile → run `main` (when defined) under
//! small limits (instruction budget, memory, call depth). Must never panic,
//! hang or exhaust host memory; traps are fine. Every function without
//! parameters is also called, and calls are repeated to check that the
//! instance stays usable after a trap.
#![no_main]

use libfuzzer_sys::fuzz_target;
use psaltria::{CompileOptions, Host, HostError, Instance, Limits, NoIncludes, Value, compile};
use std::sync::Arc;

/// Answers every import with a fixed value (converted by psaltria to the
/// declared return type).
struct FuzzHost;

impl Host for FuzzHost {
    fn call(&mut self, import: usize, _args: &[Value]) -> Result<Value, HostError> {
        if import == 3 {
            Err(HostError("fuzz host error".into()))
        } else {
            Ok(Value::I32(import as i32))
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let src = String::from_utf8_lossy(data);
    let limits = Limits {
        instructions_per_call: 200_000,
        max_call_depth: 64,
        memory_bytes: 64 * 1024,
        max_source_bytes: 64 * 1024,
        max_tokens: 200_000,
        ..Limits::default()
    };
    let opts = CompileOptions {
        limits: limits.clone(),
        resolver: &NoIncludes,
        defines: vec![],
        std: Default::default(),
    };
    let Ok(program) = compile("fuzz.c", &src, &opts) else {
        return;
    };
    let names: Vec<String> = program
        .functions()
        .filter(|n| program.signature(n).is_some_and(|(p, _)| p.is_empty()))
        .map(str::to_string)
        .take(4)
        .collect();
    let Ok(mut inst) = Instance::new(Arc::new(program), limits) else {
        return;
    };
    let mut host = FuzzHost;
    for name in &names {
        let _ = inst.call(&mut host, name, &[]);
        let _ = inst.take_output();
    }
    if names.iter().any(|n| n == "main") {
        let _ = inst.call(&mut host, "main", &[]);
        let _ = inst.take_output();
    }
});
