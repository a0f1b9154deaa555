//! Fuzz target: arbitrary bytes → `psaltria::compile`. Must never panic; any
//! result (program or diagnostics) is fine. Diagnostics are also rendered,
//! which exercises the caret excerpts.
#![no_main]

use libfuzzer_sys::fuzz_target;
use psaltria::{CompileOptions, IncludeResolver, Limits, compile};

/// Resolves `"a.h"` to a tiny header and everything else to "not found", so
/// that the include machinery (and its error paths) is reached.
struct Resolver;

impl IncludeResolver for Resolver {
    fn resolve(&self, name: &str, _system: bool, _including: &str) -> Option<(String, String)> {
        (name == "a.h").then(|| {
            (
                "a.h".to_string(),
                "#define A_H 1\nint a_h(int x) { return x + A_H; }\n".to_string(),
            )
        })
    }
}

fuzz_target!(|data: &[u8]| {
    let src = String::from_utf8_lossy(data);
    let opts = CompileOptions {
        limits: Limits {
            max_source_bytes: 64 * 1024,
            max_tokens: 200_000,
            ..Limits::default()
        },
        resolver: &Resolver,
        defines: vec![("FUZZ".into(), "1".into())],
        std: Default::default(),
    };
    if let Err(e) = compile("fuzz.c", &src, &opts) {
        let _ = e.to_string();
    }
});
