//! Fuzz target: arbitrary bytes → compile → run every parameterless function (at most 4) and
//! `main` on both tiers, the interpreter and the compiled one, each in a fresh instance under
//! the same small limits. The two must agree exactly: each call's value or trap (kind and
//! position), its output and its metered instruction count. (A program that reads an
//! uninitialised local may differ: the one thing the compiled tier does not reproduce.)
#![no_main]

#[path = "common.rs"]
mod common;

use common::{FuzzHost, compile_input, entry_names, limits};
use libfuzzer_sys::fuzz_target;
use psaltria::{Instance, Limits, Tier, Trap, Value};
use std::sync::Arc;

/// Each call's (result, output, instructions), in order.
type Runs = Vec<(Result<Value, Trap>, String, u64)>;

fn run(
    program: &Arc<psaltria::Program>,
    limits: &Limits,
    tier: Tier,
    names: &[String],
) -> Option<Runs> {
    let limits = Limits {
        tier,
        ..limits.clone()
    };
    let mut inst = Instance::new(Arc::clone(program), limits).ok()?;
    let mut host = FuzzHost;
    let mut runs = Vec::new();
    for name in names {
        let r = inst.call(&mut host, name, &[]);
        runs.push((r, inst.take_output(), inst.last_call_instructions()));
    }
    Some(runs)
}

fuzz_target!(|data: &[u8]| {
    let src = String::from_utf8_lossy(data);
    let limits = limits();
    let Some(program) = compile_input(&src, &limits) else {
        return;
    };
    let mut names = entry_names(&program);
    if names.iter().any(|n| n == "main") {
        names.push("main".to_string());
    }
    let program = Arc::new(program);
    let a = run(&program, &limits, Tier::Interpreter, &names);
    let b = run(&program, &limits, Tier::Compiled, &names);
    assert_eq!(a, b, "the tiers differ on:\n{src}");
});
