//! Fuzz target: arbitrary bytes → compile → run `main` (when defined) under
//! small limits (instruction budget, memory, call depth). Must never panic,
//! hang or exhaust host memory; traps are fine. Every function without
//! parameters is also called, and calls are repeated to check that the
//! instance stays usable after a trap.
#![no_main]

#[path = "common.rs"]
mod common;

use common::{FuzzHost, compile_input, entry_names, limits};
use libfuzzer_sys::fuzz_target;
use psaltria::Instance;
use std::sync::Arc;

fuzz_target!(|data: &[u8]| {
    let src = String::from_utf8_lossy(data);
    let limits = limits();
    let Some(program) = compile_input(&src, &limits) else {
        return;
    };
    let names = entry_names(&program);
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
