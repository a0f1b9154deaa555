//! [`Limits`]: every budget psaltria enforces, at compile time and at run time.
//!
//! A script must never make the host panic, hang or run out of memory; every
//! resource a script can consume is bounded by one of these numbers.

/// Which tier runs a program's code.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Tier {
    /// The interpreter (`vm::exec`): no compilation, the first call runs at once.
    #[default]
    Interpreter,
    /// Native code compiled with Cranelift on the first call (kept with the program), with
    /// the interpreter's checks, traps and instruction counts.
    Compiled,
}

/// All budgets, compile-time and run-time, in one place.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Limits {
    /// IR instructions one `Instance::call` may execute (fuel). `u64::MAX` runs the unmetered
    /// dispatch loop instead (no fuel charged, `last_call_instructions` is 0), e.g. to measure
    /// the cost of metering.
    pub instructions_per_call: u64,
    /// Maximum nesting of script function calls.
    pub max_call_depth: u32,
    /// Size of an instance's linear memory (globals, memory stack, heap).
    pub memory_bytes: u32,
    /// Maximum size of one source file, and of all sources of a compilation together (×4).
    pub max_source_bytes: usize,
    /// Maximum `#include` nesting.
    pub max_include_depth: u32,
    /// Maximum number of tokens after preprocessing (bounds macro bombs).
    pub max_tokens: usize,
    /// Maximum nesting of expressions / statements / declarators in the parser.
    pub max_nesting: u32,
    /// Maximum registers a single function may use.
    pub max_function_registers: u32,
    /// Maximum number of diagnostics collected before giving up.
    pub max_errors: usize,
    /// The tier that runs the code.
    pub tier: Tier,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            instructions_per_call: 50_000_000,
            max_call_depth: 256,
            memory_bytes: 1 << 20,
            max_source_bytes: 4 << 20,
            max_include_depth: 32,
            max_tokens: 4_000_000,
            max_nesting: 200,
            max_function_registers: 8192,
            max_errors: 100,
            tier: Tier::Interpreter,
        }
    }
}
