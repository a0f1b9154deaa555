//! Random programs from csmith (vendored in `tests/csmith`) print what gcc printed.

use super::*;

/// Resolves `"csmith.h"` and the other csmith runtime headers from `tests/csmith`.
pub(super) struct CsmithResolver;

impl IncludeResolver for CsmithResolver {
    fn resolve(&self, name: &str, system: bool, _including: &str) -> Option<(String, String)> {
        if system {
            return None;
        }
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/csmith");
        std::fs::read_to_string(dir.join(name))
            .ok()
            .map(|t| (format!("csmith/{name}"), t))
    }
}

#[test]
fn csmith_programs_print_what_gcc_prints() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/csmith");
    let expected = std::fs::read_to_string(dir.join("expected.txt")).expect("expected.txt");
    let limits = Limits {
        instructions_per_call: 50_000_000_000,
        ..Limits::default()
    };
    let opts = CompileOptions {
        limits: limits.clone(),
        resolver: &CsmithResolver,
        defines: Vec::new(),
        std: Default::default(),
    };
    let mut ran = 0;
    for line in expected.lines() {
        let Some((file, want)) = line.split_once(' ') else {
            continue;
        };
        let src = std::fs::read_to_string(dir.join(file)).expect("program");
        let p = compile(file, &src, &opts).unwrap_or_else(|e| panic!("{file}:\n{e}"));
        let mut i = Instance::new(Arc::new(p), limits.clone()).unwrap_or_else(|e| panic!("{e}"));
        // `main(int argc, char *argv[])`, as `carmina run` calls it.
        let argv = i.alloc_argv(&[file]).expect("argv fits");
        i.call(&mut NoHost, "main", &[Value::I32(1), Value::U64(argv)])
            .unwrap_or_else(|t| panic!("{file}: {t}"));
        assert_eq!(i.take_output().trim_end(), want, "{file}");
        ran += 1;
    }
    assert_eq!(ran, 3);
}
