//! Conformance suite: every `tests/conformance/*.c` program is compiled and its
//! `main` run; expectations are written in the file (`// expect: N`,
//! `// expect-output: text`). Every `tests/errors/*.c` must fail to compile
//! with exactly the `// expect-error: L:C: message` diagnostics listed.
//! Plus API tests: globals persistence, host imports, traps, determinism.

use psaltria::{
    CompileOptions, Host, HostError, IncludeResolver, Instance, Limits, NoHost, Program, TrapKind,
    ValType, Value, compile,
};
use std::path::{Path, PathBuf};
use std::sync::Arc;

struct TestResolver;

impl IncludeResolver for TestResolver {
    fn resolve(&self, name: &str, system: bool, _including: &str) -> Option<(String, String)> {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/include");
        let p = dir.join(name);
        if system && name != "ali.h" {
            return None;
        }
        std::fs::read_to_string(&p)
            .ok()
            .map(|t| (format!("include/{name}"), t))
    }
}

fn opts() -> CompileOptions<'static> {
    CompileOptions {
        limits: Limits::default(),
        resolver: &TestResolver,
        defines: vec![("TEST_DEFINE".into(), "7".into())],
        std: Default::default(),
    }
}

fn build(name: &str, src: &str) -> Result<Program, psaltria::CompileErrors> {
    compile(name, src, &opts())
}

fn instance(src: &str) -> Instance {
    let p = build("test.c", src).unwrap_or_else(|e| panic!("compile failed:\n{e}"));
    Instance::new(Arc::new(p), Limits::default()).unwrap_or_else(|e| panic!("{e}"))
}

fn files(dir: &str) -> Vec<PathBuf> {
    let d = Path::new(env!("CARGO_MANIFEST_DIR")).join(dir);
    let mut v: Vec<PathBuf> = std::fs::read_dir(&d)
        .unwrap_or_else(|e| panic!("{}: {e}", d.display()))
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "c"))
        .collect();
    v.sort();
    v
}

#[test]
fn conformance_programs() {
    let mut failures = Vec::new();
    let all = files("tests/conformance");
    assert!(
        all.len() >= 160,
        "expected at least 160 conformance programs, found {}",
        all.len()
    );
    for path in &all {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let src = std::fs::read_to_string(path).unwrap_or_default();
        let expect: Option<i64> = src
            .lines()
            .find_map(|l| l.trim().strip_prefix("// expect:"))
            .and_then(|v| v.trim().parse().ok());
        let out_lines: Vec<&str> = src
            .lines()
            .filter_map(|l| {
                l.strip_prefix("// expect-output: ").or_else(|| {
                    if l.trim() == "// expect-output:" {
                        Some("")
                    } else {
                        None
                    }
                })
            })
            .collect();
        let program = match build(&name, &src) {
            Ok(p) => p,
            Err(e) => {
                failures.push(format!("{name}: compile error:\n{e}"));
                continue;
            }
        };
        let mut inst = match Instance::new(Arc::new(program), Limits::default()) {
            Ok(i) => i,
            Err(t) => {
                failures.push(format!("{name}: init trap: {t}"));
                continue;
            }
        };
        match inst.call(&mut NoHost, "main", &[]) {
            Ok(v) => {
                if let Some(e) = expect
                    && v.as_i64() != e
                {
                    failures.push(format!("{name}: main returned {v}, expected {e}"));
                }
            }
            Err(t) => failures.push(format!("{name}: trap: {t}")),
        }
        if !out_lines.is_empty() {
            let want: String = out_lines.iter().map(|l| format!("{l}\n")).collect();
            let got = inst.take_output();
            if got != want {
                failures.push(format!(
                    "{name}: output mismatch\n--- got ---\n{got}--- want ---\n{want}"
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} failed:\n{}",
        failures.len(),
        all.len(),
        failures.join("\n\n")
    );
}

#[test]
fn error_programs() {
    let mut failures = Vec::new();
    let all = files("tests/errors");
    assert!(!all.is_empty());
    for path in &all {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let src = std::fs::read_to_string(path).unwrap_or_default();
        let expected: Vec<(u32, u32, String)> = src
            .lines()
            .filter_map(|l| l.trim().strip_prefix("// expect-error:"))
            .filter_map(|rest| {
                let mut it = rest.trim().splitn(3, ':');
                let line = it.next()?.trim().parse().ok()?;
                let col = it.next()?.trim().parse().ok()?;
                Some((line, col, it.next().unwrap_or("").trim().to_string()))
            })
            .collect();
        match build(&name, &src) {
            Ok(_) => failures.push(format!("{name}: compiled but errors were expected")),
            Err(errs) => {
                let got: Vec<(u32, u32, String)> = errs
                    .diagnostics
                    .iter()
                    .filter(|d| d.file == name)
                    .map(|d| (d.line, d.col, d.message.clone()))
                    .collect();
                // Every diagnostic shows its source line and a caret under the column.
                for d in errs.diagnostics.iter().filter(|d| d.file == name) {
                    let text = src.lines().nth(d.line as usize - 1).unwrap_or("");
                    let want = format!("{} | {}", d.line, text);
                    let mut lines = d.excerpt.lines();
                    let first = lines.next().unwrap_or("");
                    let caret = lines.next().unwrap_or("");
                    let bar = first.find('|').unwrap_or(0);
                    let caret_col = caret.find('^').map(|c| c - bar - 1);
                    if first.trim().trim_end() != want.trim() || caret_col != Some(d.col as usize) {
                        failures.push(format!(
                            "{name}: bad excerpt for {}:{}:\n{}",
                            d.line, d.col, d.excerpt
                        ));
                    }
                }
                for (l, c, m) in &expected {
                    if !got
                        .iter()
                        .any(|(gl, gc, gm)| gl == l && gc == c && gm.contains(m.as_str()))
                    {
                        failures.push(format!(
                            "{name}: missing error {l}:{c}: {m}\n  got:\n{errs}"
                        ));
                    }
                }
                if got.len() != expected.len() {
                    failures.push(format!(
                        "{name}: expected {} errors, got {}:\n{errs}",
                        expected.len(),
                        got.len()
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
    assert!(all.len() >= 15, "expected at least 15 error cases");
}

#[test]
fn globals_persist_between_calls() {
    let mut i = instance(
        "int counter = 10; int bump(int by) { counter += by; return counter; } int get() { return counter; }",
    );
    assert_eq!(
        i.call(&mut NoHost, "bump", &[Value::I32(5)]).ok(),
        Some(Value::I32(15))
    );
    assert_eq!(
        i.call(&mut NoHost, "bump", &[Value::I32(1)]).ok(),
        Some(Value::I32(16))
    );
    assert_eq!(i.call(&mut NoHost, "get", &[]).ok(), Some(Value::I32(16)));
}

#[derive(Default)]
struct Recorder {
    calls: Vec<(usize, Vec<Value>)>,
}

impl Host for Recorder {
    fn call(&mut self, import: usize, args: &[Value]) -> Result<Value, HostError> {
        self.calls.push((import, args.to_vec()));
        match import {
            0 => Ok(Value::F64(2.5)), // deliberately the wrong type: converted to float
            _ => Ok(Value::Void),
        }
    }
}

#[test]
fn host_import_converts_args_and_result() {
    let src = "float ALI_GetTabulaParamFloat(int key);\nvoid ALI_Log(double v, unsigned char c);\n\
               float go() { float f = ALI_GetTabulaParamFloat(3.9); ALI_Log(f, 300); return f * 2; }";
    let p = build("h.c", src).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(p.imports().len(), 2);
    assert_eq!(p.imports()[0].name, "ALI_GetTabulaParamFloat");
    assert_eq!(p.imports()[0].params, vec![ValType::I32]);
    assert_eq!(p.imports()[0].ret, ValType::F32);
    assert_eq!(p.imports()[1].params, vec![ValType::F64, ValType::U32]);
    let mut inst = Instance::new(Arc::new(p), Limits::default()).unwrap_or_else(|e| panic!("{e}"));
    let mut h = Recorder::default();
    let r = inst
        .call(&mut h, "go", &[])
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(r, Value::F32(5.0));
    assert_eq!(h.calls[0], (0, vec![Value::I32(3)]));
    assert_eq!(h.calls[1], (1, vec![Value::F64(2.5), Value::U32(44)]));
}

#[test]
fn host_import_rejects_struct_by_value() {
    for (decl, call) in [
        ("void H_Put(struct P p);", "H_Put(p);"),
        ("struct P H_Get(int k);", "p = H_Get(1);"),
        ("int H_Mix(int a, union U u);", "H_Mix(1, u);"),
    ] {
        let src = format!(
            "struct P {{ int x, y; }};\nunion U {{ int i; float f; }};\n{decl}\n\
             int main() {{ struct P p; union U u; p.x = 1; u.i = 2; {call} return p.x + u.i; }}\n"
        );
        let err = build("hs.c", &src)
            .err()
            .unwrap_or_else(|| panic!("expected errors for `{decl}`"));
        let shown = err.to_string();
        assert!(
            shown.contains("cannot take or return a struct/union by value"),
            "{decl}: {shown}"
        );
        assert_eq!(err.diagnostics.len(), 1, "{shown}");
        assert_eq!(err.diagnostics[0].line, 3, "{shown}");
    }
}

#[test]
fn host_error_becomes_trap() {
    struct Failing;
    impl Host for Failing {
        fn call(&mut self, _: usize, _: &[Value]) -> Result<Value, HostError> {
            Err(HostError("nope".into()))
        }
    }
    let mut i = instance("void H(void);\nvoid f() {\n  H();\n}");
    let t = i
        .call(&mut Failing, "f", &[])
        .err()
        .unwrap_or_else(|| panic!("expected trap"));
    assert_eq!(t.kind, TrapKind::Host("nope".into()));
    assert_eq!((t.line, t.col), (3, 3));
}

#[test]
fn seed_program_runs() {
    let src =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/seed_fig4_6.c"))
            .unwrap_or_default();
    let p = build("seed_fig4_6.c", &src).unwrap_or_else(|e| panic!("{e}"));
    let names: Vec<&str> = p.imports().iter().map(|i| i.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "ALI_SetTabulaParamFloat",
            "ALI_SetTabulaParamInt",
            "ALI_InstanceTranslatedCellula"
        ]
    );
    let mut inst = Instance::new(Arc::new(p), Limits::default()).unwrap_or_else(|e| panic!("{e}"));
    let mut h = Recorder::default();
    inst.call(&mut h, "_new_", &[])
        .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(h.calls.len(), 4 * 5 * 4);
    assert_eq!(h.calls[0], (0, vec![Value::I32(10), Value::F32(2.0)]));
    assert_eq!(h.calls[1], (1, vec![Value::I32(11), Value::I32(101)]));
    assert_eq!(h.calls[2], (1, vec![Value::I32(12), Value::I32(0)]));
    assert_eq!(
        h.calls[3],
        (
            2,
            vec![
                Value::I32(200),
                Value::I32(0),
                Value::F32(0.0),
                Value::F32(0.0),
                Value::F32(0.0)
            ]
        )
    );
    let last = &h.calls[h.calls.len() - 1];
    assert_eq!(
        last,
        &(
            2,
            vec![
                Value::I32(200),
                Value::I32(0),
                Value::F32(9.0),
                Value::F32(16.0),
                Value::F32(0.0)
            ]
        )
    );
    assert_eq!(
        h.calls[h.calls.len() - 2],
        (1, vec![Value::I32(12), Value::I32(4)])
    );
}

fn trap_of(src: &str, f: &str, limits: Limits) -> psaltria::Trap {
    let p = build("trap.c", src).unwrap_or_else(|e| panic!("{e}"));
    let mut i = Instance::new(Arc::new(p), limits).unwrap_or_else(|e| panic!("{e}"));
    let t = i
        .call(&mut NoHost, f, &[])
        .err()
        .unwrap_or_else(|| panic!("expected a trap"));
    // The instance stays usable.
    assert!(
        i.call(&mut NoHost, "ok", &[]).is_ok(),
        "instance unusable after trap"
    );
    t
}

#[test]
fn trap_instruction_budget() {
    let limits = Limits {
        instructions_per_call: 100_000,
        ..Limits::default()
    };
    let t = trap_of(
        "int ok() { return 1; }\nvoid f() {\n  int i = 0;\n  while (1) { i++; }\n}",
        "f",
        limits,
    );
    assert_eq!(t.kind, TrapKind::InstructionBudget { limit: 100_000 });
    assert_eq!(t.function, "f");
    assert_eq!(t.file, "trap.c");
    assert_eq!(t.line, 4);
}

#[test]
fn trap_call_depth() {
    let t = trap_of(
        "int ok() { return 1; }\nint r(int n) {\n  return r(n + 1) + 1;\n}\nint f() { return r(0); }",
        "f",
        Limits::default(),
    );
    assert_eq!(t.kind, TrapKind::CallDepth { limit: 256 });
    assert_eq!((t.function.as_str(), t.line, t.col), ("r", 3, 10));
}

#[test]
fn trap_division_by_zero() {
    let t = trap_of(
        "int ok() { return 1; }\nint zero = 0;\nint f() {\n  int x = 10;\n  return x / zero;\n}",
        "f",
        Limits::default(),
    );
    assert_eq!(t.kind, TrapKind::DivisionByZero);
    assert_eq!((t.line, t.col), (5, 12));
    let t = trap_of(
        "int ok() { return 1; }\nint m1 = -1;\nint f() {\n  int x = -2147483647 - 1;\n  return x % m1;\n}",
        "f",
        Limits::default(),
    );
    assert_eq!(t.kind, TrapKind::IntegerOverflow);
    assert_eq!((t.line, t.col), (5, 12));
}

#[test]
fn trap_out_of_bounds_index() {
    let src = "int ok() { return 1; }\nint a[4];\nint f() {\n  int i = 4;\n  return a[i];\n}";
    let t = trap_of(src, "f", Limits::default());
    assert_eq!(t.kind, TrapKind::IndexOutOfBounds { index: 4, len: 4 });
    assert_eq!((t.line, t.col), (5, 11));
    let t = trap_of(
        "int ok() { return 1; }\nint f() {\n  int m[3][2]; int j = -1;\n  m[1][j] = 5;\n  return 0;\n}",
        "f",
        Limits::default(),
    );
    assert_eq!(t.kind, TrapKind::IndexOutOfBounds { index: -1, len: 2 });
    assert_eq!(t.line, 4);
}

#[test]
fn trap_null_and_wild_pointers() {
    let t = trap_of(
        "int ok() { return 1; }\nint f() {\n  int *p = 0;\n  return *p;\n}",
        "f",
        Limits::default(),
    );
    assert_eq!(t.kind, TrapKind::NullPointer);
    assert_eq!(t.line, 4);
    let t = trap_of(
        "int ok() { return 1; }\nint f() {\n  int *p = (int*)100000000;\n  return *p;\n}",
        "f",
        Limits::default(),
    );
    assert!(
        matches!(t.kind, TrapKind::OutOfBounds { size: 4, .. }),
        "{t}"
    );
}

#[test]
fn trap_memory_exhausted_by_recursion_with_arrays() {
    let src = "int ok() { return 1; }\nint r(int n) { int big[1000]; big[0] = n; return r(n + 1) + big[0]; }\nint f() { return r(0); }";
    let limits = Limits {
        memory_bytes: 64 * 1024,
        ..Limits::default()
    };
    let t = trap_of(src, "f", limits);
    assert_eq!(t.kind, TrapKind::MemoryExhausted);
}

#[test]
fn bad_call_arguments() {
    let mut i = instance("int add(int a, int b) { return a + b; }");
    let t = i
        .call(&mut NoHost, "add", &[Value::I32(1)])
        .err()
        .unwrap_or_else(|| panic!("expected trap"));
    assert!(matches!(t.kind, TrapKind::BadArguments(_)));
    let t = i
        .call(&mut NoHost, "nope", &[])
        .err()
        .unwrap_or_else(|| panic!("expected trap"));
    assert_eq!(t.kind, TrapKind::UnknownFunction("nope".into()));
    assert_eq!(
        i.call(&mut NoHost, "add", &[Value::F64(2.9), Value::U64(3)])
            .ok(),
        Some(Value::I32(5))
    );
}

#[test]
fn instruction_count_is_deterministic() {
    let src = "int fib(int n) { return n < 2 ? n : fib(n - 1) + fib(n - 2); }\nint main() { int s = 0; int i; for (i = 0; i < 100; i++) s += i % 7; return fib(15) + s; }";
    let counts: Vec<(u64, u64)> = (0..2)
        .map(|_| {
            let mut i = instance(src);
            assert!(i.call(&mut NoHost, "main", &[]).is_ok());
            let a = i.last_call_instructions();
            assert!(i.call(&mut NoHost, "main", &[]).is_ok());
            assert_eq!(i.last_call_instructions(), a);
            (a, i.instructions_executed())
        })
        .collect();
    assert_eq!(counts[0], counts[1]);
    assert_eq!(counts[0].1, counts[0].0 * 2);
    assert!(counts[0].0 > 1000);
}

#[test]
fn budget_is_exact_per_call() {
    let src = "int main() { int i, s = 0; for (i = 0; i < 10; i++) s += i; return s; }";
    let p = build("b.c", src).unwrap_or_else(|e| panic!("{e}"));
    let p = Arc::new(p);
    let mut i = Instance::new(p.clone(), Limits::default()).unwrap_or_else(|e| panic!("{e}"));
    assert!(i.call(&mut NoHost, "main", &[]).is_ok());
    let n = i.last_call_instructions();
    let mut j = Instance::new(
        p.clone(),
        Limits {
            instructions_per_call: n,
            ..Limits::default()
        },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(j.call(&mut NoHost, "main", &[]).ok(), Some(Value::I32(45)));
    let mut k = Instance::new(
        p,
        Limits {
            instructions_per_call: n - 1,
            ..Limits::default()
        },
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(matches!(
        k.call(&mut NoHost, "main", &[]).err().map(|t| t.kind),
        Some(TrapKind::InstructionBudget { .. })
    ));
}

#[test]
fn compile_error_in_included_file_names_that_file() {
    let err = build(
        "main.c",
        "#include \"bad.h\"\nint main() { return fine; }\n",
    )
    .err()
    .unwrap_or_else(|| panic!("expected errors"));
    assert_eq!(err.diagnostics.len(), 1, "{err}");
    let d = &err.diagnostics[0];
    assert_eq!((d.file.as_str(), d.line, d.col), ("include/bad.h", 2, 14));
    let shown = err.to_string();
    assert!(shown.starts_with("include/bad.h:2:14: error: "), "{shown}");
    assert!(
        shown.contains(" 2 | int broken = ;\n   |              ^"),
        "{shown}"
    );
}

#[test]
fn macro_positions_point_at_invocation() {
    let err = build(
        "m.c",
        "#define BAD(x) ((x) + undefined_thing)\nint main() {\n  return BAD(1);\n}\n",
    )
    .err()
    .unwrap_or_else(|| panic!("expected errors"));
    let d = &err.diagnostics[0];
    assert_eq!((d.file.as_str(), d.line, d.col), ("m.c", 3, 10));
}

#[test]
fn hostile_inputs_do_not_panic() {
    let cases = [
        "#define A A A\n#define B A B A\nint x = B;".to_string(),
        "#define F(x) F(x) F(x)\nint y = F(F(F(F(1))));".to_string(),
        format!(
            "int main() {{ return {}1{}; }}",
            "(".repeat(5000),
            ")".repeat(5000)
        ),
        format!("int main() {{ return 1{}; }}", "+1".repeat(5000)),
        format!("int main() {{ {} }}", "{".repeat(3000)),
        "int main() { return \"unterminated; }".to_string(),
        "#if 1/0\n#endif\n#include <nope.h>\n#include \"x.h\"\nint main(".to_string(),
        "int a[4294967295]; int b[2000000][2000000];".to_string(),
        "struct S { struct S s; }; int main() { return sizeof(struct S); }".to_string(),
        "\u{0}\u{1}\u{7f}\u{ff} @ $ `".to_string(),
        "#define X(a,b) a##b\nint X(,) = 3; int X(1,+) ;".to_string(),
        "int f(int); int main() { return f(1,2,3) + g(); }".to_string(),
        "int main() { switch (1) { case 1: case 1: ; } goto nowhere; break; }".to_string(),
    ];
    for c in &cases {
        let r = build("h.c", c);
        assert!(r.is_err(), "should not compile: {c:.80}");
    }
    // Macro bomb limited by max_tokens.
    let bomb = "#define a0 x x x x x x x x\n#define a1 a0 a0 a0 a0 a0 a0 a0 a0\n#define a2 a1 a1 a1 a1 a1 a1 a1 a1\n#define a3 a2 a2 a2 a2 a2 a2 a2 a2\n#define a4 a3 a3 a3 a3 a3 a3 a3 a3\n#define a5 a4 a4 a4 a4 a4 a4 a4 a4\n#define a6 a5 a5 a5 a5 a5 a5 a5 a5\n#define a7 a6 a6 a6 a6 a6 a6 a6 a6\n#define a8 a7 a7 a7 a7 a7 a7 a7 a7\na8";
    assert!(build("bomb.c", bomb).is_err());
    // Include recursion is bounded.
    struct SelfInclude;
    impl IncludeResolver for SelfInclude {
        fn resolve(&self, name: &str, _: bool, _: &str) -> Option<(String, String)> {
            Some((name.to_string(), format!("#include \"{name}\"\n")))
        }
    }
    let o = CompileOptions {
        limits: Limits::default(),
        resolver: &SelfInclude,
        defines: vec![],
        std: Default::default(),
    };
    let e = compile("a.c", "#include \"a.c\"\n", &o)
        .err()
        .unwrap_or_else(|| panic!("expected error"));
    assert!(e.to_string().contains("nested too deeply"), "{e}");
}

#[test]
fn printf_output() {
    let mut i = instance(
        "#include <stdio.h>\nint main() { printf(\"%d|%5d|%-4d|%05d|%u|%x|%X|%o|%c|%s|%%\\n\", -7, 42, 3, -42, 4294967295u, 255, 255, 8, 'A', \"str\");\n\
         printf(\"%.2f|%8.3f|%e|%g|%g|%g|%ld|%lu|%p\\n\", 3.14159, -2.5f, 12345.678, 0.0001, 100000.0, 1e20, -5000000000L, 18446744073709551615UL, (void*)4096);\n\
         puts(\"line\"); putchar('!'); putchar('\\n'); return 0; }",
    );
    assert!(i.call(&mut NoHost, "main", &[]).is_ok());
    assert_eq!(
        i.take_output(),
        "-7|   42|3   |-0042|4294967295|ff|FF|10|A|str|%\n3.14|  -2.500|1.234568e+04|0.0001|100000|1e+20|-5000000000|18446744073709551615|0x1000\nline\n!\n"
    );
    assert_eq!(i.take_output(), "");
}

#[test]
fn exported_function_signatures() {
    let p = build(
        "s.c",
        "double f(float a, unsigned char b, long c) { return a + b + c; }\nvoid _new_() {}",
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(p.has_function("_new_") && p.has_function("f") && !p.has_function("g"));
    assert_eq!(
        p.signature("f"),
        Some((vec![ValType::F32, ValType::U32, ValType::I64], ValType::F64))
    );
    let mut i = Instance::new(Arc::new(p), Limits::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        i.call(
            &mut NoHost,
            "f",
            &[Value::F32(0.5), Value::I32(257), Value::I64(-2)]
        )
        .ok(),
        Some(Value::F64(-0.5))
    );
}

#[test]
fn trap_double_and_invalid_free() {
    let t = trap_of(
        "#include <stdlib.h>\nint ok() { return 1; }\nint f() {\n  char *p = malloc(8);\n  free(p);\n  free(p);\n  return 0;\n}",
        "f",
        Limits::default(),
    );
    assert!(matches!(t.kind, TrapKind::DoubleFree { .. }), "{t}");
    assert_eq!((t.function.as_str(), t.line, t.col), ("f", 6, 3));
    // realloc of a freed block is a double free too.
    let t = trap_of(
        "#include <stdlib.h>\nint ok() { return 1; }\nint f() {\n  char *p = malloc(8);\n  free(p);\n  p = realloc(p, 64);\n  return 0;\n}",
        "f",
        Limits::default(),
    );
    assert!(matches!(t.kind, TrapKind::DoubleFree { .. }), "{t}");
    assert_eq!(t.line, 6);
    // Pointers malloc did not return: a global, a local array, an interior pointer.
    for what in ["&g", "buf", "(char *)malloc(16) + 4"] {
        let src = format!(
            "#include <stdlib.h>\nint ok() {{ return 1; }}\nint g;\nint f() {{\n  char buf[16];\n  buf[0] = 0;\n  free({what});\n  return 0;\n}}"
        );
        let t = trap_of(&src, "f", Limits::default());
        assert!(
            matches!(t.kind, TrapKind::InvalidFree { .. }),
            "{what}: {t}"
        );
        assert_eq!((t.line, t.col), (7, 3), "{what}: {t}");
    }
}

#[test]
fn trap_stack_overflow_by_deep_recursion() {
    // Mutual recursion without a base case hits the call-depth limit...
    let t = trap_of(
        "int ok() { return 1; }\nint b(int n);\nint a(int n) { return b(n + 1); }\nint b(int n) {\n  return a(n + 1) + 1;\n}\nint f() { return a(0); }",
        "f",
        Limits {
            max_call_depth: 1000,
            ..Limits::default()
        },
    );
    assert_eq!(t.kind, TrapKind::CallDepth { limit: 1000 });
    assert_eq!((t.function.as_str(), t.line, t.col), ("a", 3, 23));
    // ...and with a generous depth limit, large frames exhaust the memory stack.
    let t = trap_of(
        "int ok() { return 1; }\nint r(int n) { char frame[4096]; frame[n % 4096] = 1; return r(n + 1) + frame[0]; }\nint f() { return r(0); }",
        "f",
        Limits {
            max_call_depth: 100_000,
            ..Limits::default()
        },
    );
    assert_eq!(t.kind, TrapKind::MemoryExhausted);
}

#[test]
fn trap_out_of_bounds_pointer_dereference() {
    let mem = Limits::default().memory_bytes;
    // Straddling the end of memory.
    let t = trap_of(
        &format!(
            "int ok() {{ return 1; }}\nint f() {{\n  int *p = (int *){};\n  return *p;\n}}",
            mem
        ),
        "f",
        Limits::default(),
    );
    assert_eq!(
        t.kind,
        TrapKind::OutOfBounds {
            address: i64::from(mem),
            size: 4
        }
    );
    assert_eq!(t.line, 4);
    // Walking a pointer off the end of an array: it leaves the globals, crosses the live
    // stack and traps in the free memory above it.
    let t = trap_of(
        "int ok() { return 1; }\nint a[4];\nint f() {\n  int *p = a;\n  while (1) { *p = 7; p += 1000; }\n}",
        "f",
        Limits::default(),
    );
    assert!(matches!(t.kind, TrapKind::DeadStack { .. }), "{t}");
    assert_eq!(t.line, 5);
    // Below the null guard after pointer arithmetic from null.
    let t = trap_of(
        "int ok() { return 1; }\nint f() {\n  long *p = 0;\n  p += 100;\n  return (int)*p;\n}",
        "f",
        Limits::default(),
    );
    assert_eq!(t.kind, TrapKind::NullPointer);
    // Library functions check every byte they touch.
    for (call, line) in [
        ("memset(p, 0, 64)", 5),
        ("memcpy(p, \"abc\", 64)", 5),
        ("strcpy(p, \"too long\")", 5),
    ] {
        let src = format!(
            "#include <string.h>\nint ok() {{ return 1; }}\nint f() {{\n  char *p = (char *){};\n  {call};\n  return 0;\n}}",
            mem - 4
        );
        let t = trap_of(&src, "f", Limits::default());
        assert!(
            matches!(t.kind, TrapKind::OutOfBounds { .. }),
            "{call}: {t}"
        );
        assert_eq!(t.line, line, "{call}");
    }
}

#[test]
fn fuzz_regressions() {
    // Inputs that once crashed (or could have crashed) the front end; each must be
    // rejected with diagnostics, never a panic or a stack overflow.
    let cases = [
        // Deeply nested unary operators in `#if` (unbounded recursion before).
        format!("#if {}1\n#endif\nint x;", "-".repeat(100_000)),
        format!("#if {}1\n#endif\nint x;", "!~".repeat(50_000)),
        format!("#if {}1\n#endif\nint x;", "(".repeat(100_000)),
        // Unterminated literals at the end of input, in directives and macro bodies.
        "#define S \"abc\nint main() { return S; }".to_string(),
        "#if 'x\n#endif\nint y = 'a".to_string(),
        "int s = L\"".to_string(),
        // Deeply derived types (a stack overflow when dropping/walking the type before).
        format!("int {}p;", "*".repeat(50_000)),
        format!("int p{};", "[1]".repeat(50_000)),
        format!("int p{};", "()".repeat(50_000)),
        std::iter::once("typedef int *T0;\n".to_string())
            .chain((1..1000).map(|i| format!("typedef T{} *T{i};\n", i - 1)))
            .collect::<String>(),
        // Deeply nested struct definitions (unbounded recursion before).
        format!(
            "struct A {}{{int x;}}{};",
            "{ struct B ".repeat(20_000),
            " y; }".repeat(20_000)
        ),
        // Deeply nested macro calls: argument pre-expansion is charged to max_tokens.
        format!(
            "#define F(x) x\nint a = {}1{};",
            "F(".repeat(100_000),
            ")".repeat(100_000)
        ),
    ];
    for c in &cases {
        assert!(build("fuzz.c", c).is_err(), "should not compile: {c:.60}");
    }
    // Not an error: unevaluated operands of `#if` may divide by zero.
    assert!(
        build(
            "ok.c",
            "#if 0 && (1 / 0)\n#endif\n#if 1 || 1 % 0\nint x;\n#endif\n"
        )
        .is_ok()
    );
}

/// The memory-safety traps (use after free, heap overflow, dead frames, alignment) and the
/// bit-field layout.
#[path = "api/memory.rs"]
mod memory;

#[test]
fn a_failed_assert_traps_naming_the_expression_and_its_place() {
    let src = "#include <assert.h>\nint ok() { return 1; }\nvoid f() {\n  int x = 3;\n  assert(x == 3);\n  assert(x + 1 == 5);\n}";
    let t = trap_of(src, "f", Limits::default());
    assert_eq!(
        t.kind,
        TrapKind::Other("assertion `x + 1 == 5` failed at trap.c:6".into())
    );
    assert_eq!(t.line, 6);
    // With NDEBUG the same assertion is no code at all.
    let quiet = format!("#define NDEBUG\n{src}\nint g() {{ f(); return 7; }}");
    let mut i = instance(&quiet);
    assert_eq!(i.call(&mut NoHost, "g", &[]).ok(), Some(Value::I32(7)));
}

#[path = "api/csmith.rs"]
mod csmith;
#[path = "api/dialect.rs"]
mod dialect;
#[path = "api/exit.rs"]
mod exit;
#[path = "api/setjmp.rs"]
mod setjmp;
#[path = "api/streams.rs"]
mod streams;
#[path = "api/tiers.rs"]
mod tiers;
