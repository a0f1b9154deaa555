//! The compiling tier against the interpreter: every program of the suite, the csmith
//! programs and the trap programs run through both and must agree on the value, the output,
//! the trap (kind and position) and the metered instruction count.

use super::*;
use psaltria::Tier;

/// What one run of `function` gave: its value or trap, its output, its instruction count.
#[derive(Debug, PartialEq)]
struct Outcome {
    result: Result<Value, psaltria::Trap>,
    output: String,
    errors: String,
    instructions: u64,
}

fn run_on(
    tier: Tier,
    program: &Arc<Program>,
    limits: &Limits,
    function: &str,
    args: &[Value],
) -> Result<Outcome, String> {
    let limits = Limits {
        tier,
        ..limits.clone()
    };
    let mut inst = Instance::new(Arc::clone(program), limits).map_err(|t| format!("{t}"))?;
    let args: Vec<Value> =
        if args.is_empty() && program.signature(function).is_some_and(|s| s.0.len() == 2) {
            let argv = inst.alloc_argv(&["prog"]).ok_or("argv")?;
            vec![Value::I32(1), Value::U64(argv)]
        } else {
            args.to_vec()
        };
    let result = inst.call(&mut NoHost, function, &args);
    Ok(Outcome {
        result,
        output: inst.take_output(),
        errors: inst.take_error_output(),
        instructions: inst.last_call_instructions(),
    })
}

/// Runs `function` of `program` on both tiers; the difference, if any.
fn compare(
    name: &str,
    program: Program,
    limits: &Limits,
    function: &str,
    args: &[Value],
) -> Option<String> {
    let program = Arc::new(program);
    let a = run_on(Tier::Interpreter, &program, limits, function, args);
    let b = run_on(Tier::Compiled, &program, limits, function, args);
    (a != b).then(|| format!("{name}: interpreter {a:?}\n   compiled {b:?}"))
}

#[test]
fn every_conformance_program_runs_the_same_compiled() {
    let mut diffs = Vec::new();
    let all = files("tests/conformance");
    for path in &all {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let src = std::fs::read_to_string(path).unwrap_or_default();
        let Ok(program) = build(&name, &src) else {
            continue;
        };
        if let Some(d) = compare(&name, program, &Limits::default(), "main", &[]) {
            diffs.push(d);
        }
    }
    assert!(
        diffs.is_empty(),
        "{} of {} differ:\n{}",
        diffs.len(),
        all.len(),
        diffs.join("\n")
    );
}

#[test]
fn traps_are_the_same_compiled() {
    let cases: &[(&str, &str)] = &[
        ("int f() { int z = 0; return 7 / z; }", "f"),
        (
            "int f() { int m = -2147483647 - 1, n = -1; return m / n; }",
            "f",
        ),
        ("int f() { int m = -2147483647 - 1; return m % -1; }", "f"),
        ("long f() { long z = 0; return 7L % z; }", "f"),
        ("int a[4]; int f() { int i = 4; return a[i]; }", "f"),
        ("int f() { int a[4]; int i = -1; a[i] = 3; return 0; }", "f"),
        ("int f() { int *p = 0; return *p; }", "f"),
        (
            "int f() { char c[8]; int *p = (int *)(c + 1); return *p; }",
            "f",
        ),
        (
            "int g(int n) { return n ? g(n - 1) + 1 : 0; } int f() { return g(100000); }",
            "f",
        ),
        (
            "int g(int n) { int big[2000]; big[n % 2000] = n; return n ? g(n - 1) + big[n % 2000] : 0; } int f() { return g(1000); }",
            "f",
        ),
        (
            "#include <stdlib.h>\nint f() { int *p = malloc(8); free(p); return *p; }",
            "f",
        ),
        (
            "#include <stdlib.h>\nint f() { int *p = malloc(8); return p[2]; }",
            "f",
        ),
        (
            "#include <stdlib.h>\nint f() { int *p = malloc(8); free(p); free(p); return 0; }",
            "f",
        ),
        (
            "int *g() { int x = 3; return &x; } int f() { int *p = g(); return *p; }",
            "f",
        ),
        (
            "int f() { int (*fp)(void) = (int (*)(void))12345; return fp(); }",
            "f",
        ),
        ("int f() { int n = 0; while (1) n++; return n; }", "f"),
        ("#include <stdlib.h>\nint f() { exit(3); return 0; }", "f"),
        ("#include <stdlib.h>\nint f() { abort(); return 0; }", "f"),
    ];
    let limits = Limits {
        instructions_per_call: 1_000_000,
        ..Limits::default()
    };
    let mut diffs = Vec::new();
    for (src, f) in cases {
        let full = format!("int ok() {{ return 1; }}\n{src}");
        let p = build("trap.c", &full).unwrap_or_else(|e| panic!("{src}: {e}"));
        let program = Arc::new(p);
        let a = run_on(Tier::Interpreter, &program, &limits, f, &[]);
        assert!(
            a.as_ref().is_ok_and(|o| o.result.is_err()),
            "{src}: expected a trap, got {a:?}"
        );
        let b = run_on(Tier::Compiled, &program, &limits, f, &[]);
        if a != b {
            diffs.push(format!("{src}:\n  interpreter {a:?}\n  compiled {b:?}"));
        }
    }
    assert!(diffs.is_empty(), "{}", diffs.join("\n"));
}

#[test]
fn the_budget_runs_out_at_the_same_instruction_compiled() {
    // Every budget from 1 to well past the end: the same trap place or the same value.
    let src = "int g(int x) { return x * 3 + 1; }\nint f(int n) {\n  int s = 0, i;\n  for (i = 0; i < n; i++) {\n    if (i % 3 == 0) s += g(i); else s -= i;\n  }\n  return s;\n}";
    let p = Arc::new(build("budget.c", src).unwrap_or_else(|e| panic!("{e}")));
    let full = run_on(
        Tier::Interpreter,
        &p,
        &Limits::default(),
        "f",
        &[Value::I32(20)],
    )
    .expect("runs");
    assert!(full.result.is_ok());
    for budget in 1..full.instructions + 5 {
        let limits = Limits {
            instructions_per_call: budget,
            ..Limits::default()
        };
        let a = run_on(Tier::Interpreter, &p, &limits, "f", &[Value::I32(20)]);
        let b = run_on(Tier::Compiled, &p, &limits, "f", &[Value::I32(20)]);
        assert_eq!(a, b, "budget {budget}");
    }
}

#[test]
fn csmith_programs_run_the_same_compiled() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/csmith");
    let limits = Limits {
        instructions_per_call: 50_000_000_000,
        ..Limits::default()
    };
    let opts = CompileOptions {
        limits: limits.clone(),
        resolver: &csmith::CsmithResolver,
        defines: Vec::new(),
        std: Default::default(),
    };
    for seed in ["seed1.c", "seed5.c", "seed18.c"] {
        let src = std::fs::read_to_string(dir.join(seed)).expect("program");
        let p = compile(seed, &src, &opts).unwrap_or_else(|e| panic!("{seed}:\n{e}"));
        if let Some(d) = compare(seed, p, &limits, "main", &[]) {
            panic!("{d}");
        }
    }
}

#[test]
fn unmetered_compiled_code_counts_nothing_and_agrees() {
    let src = "int f(int n) { int s = 0, i; for (i = 0; i < n; i++) s += i * i; return s; }";
    let p = Arc::new(build("free.c", src).unwrap_or_else(|e| panic!("{e}")));
    let limits = Limits {
        instructions_per_call: u64::MAX,
        ..Limits::default()
    };
    let a = run_on(Tier::Interpreter, &p, &limits, "f", &[Value::I32(1000)]).expect("runs");
    let b = run_on(Tier::Compiled, &p, &limits, "f", &[Value::I32(1000)]).expect("runs");
    assert_eq!(a, b);
    assert_eq!(b.instructions, 0);
    assert_eq!(b.result, Ok(Value::I32(332_833_500)));
}

#[test]
fn setjmp_and_longjmp_land_the_same_compiled() {
    let prelude = "#include <setjmp.h>\n#include <stdio.h>\n#include <string.h>\n";
    let cases = [
        // From a callee two calls deep, then again from the same activation.
        "static jmp_buf b;\nstatic int depth;\nstatic void down(int n) { depth = n; if (n == 0) longjmp(b, 7); down(n - 1); }\nint main() {\n  volatile int tries = 0;\n  int v = setjmp(b);\n  tries++;\n  if (v == 0) down(3);\n  else if (tries < 3) longjmp(b, 0);\n  printf(\"%d %d %d\\n\", v, tries, depth);\n  return v + tries;\n}",
        // Nested points: the inner one is dropped with its function; the outer still lands.
        "static jmp_buf outer, inner;\nstatic int g(void) { if (setjmp(inner) == 0) longjmp(outer, 2); return 5; }\nint main() {\n  int r = setjmp(outer);\n  if (r == 0) { g(); return 99; }\n  printf(\"r=%d\\n\", r);\n  return r;\n}",
        // Many points in one activation, chosen by a loop.
        "int main() {\n  jmp_buf a, b;\n  int s = 0, k;\n  for (k = 0; k < 4; k++) {\n    if (setjmp(a) == 0) { if (setjmp(b) == 0) longjmp(k % 2 ? a : b, k + 1); else s += 10; }\n    else s += 1;\n  }\n  printf(\"%d\\n\", s);\n  return s;\n}",
        // A stale buffer: the trap.
        "static jmp_buf b;\nstatic void arm(void) { setjmp(b); }\nint main() {\n  arm();\n  longjmp(b, 1);\n  return 0;\n}",
    ];
    let mut diffs = Vec::new();
    for body in cases {
        let src = format!("{prelude}{body}");
        let p = build("jump.c", &src).unwrap_or_else(|e| panic!("{body}: {e}"));
        if let Some(d) = compare("jump.c", p, &Limits::default(), "main", &[]) {
            diffs.push(format!("{body}\n{d}"));
        }
    }
    assert!(diffs.is_empty(), "{}", diffs.join("\n\n"));
}

#[test]
fn a_deep_recursion_of_a_large_function_traps_instead_of_overflowing_the_native_stack() {
    // 1 500 locals live across the recursive call: each compiled frame spills them all, so 250
    // calls need several MiB of native stack. The interpreter keeps them in its register file
    // and finishes; compiled code traps at a call, with its position, instead of crashing.
    let n = 1500;
    // Each loaded from its own place before the call (so kept, not recomputed after it).
    let mut src = format!("int t[{n}];\nint f(int d) {{\n");
    for k in 0..n {
        src.push_str(&format!("  int a{k} = t[{k}] ^ d;\n"));
    }
    src.push_str("  int s = d > 0 ? f(d - 1) : 0;\n");
    for k in 0..n {
        src.push_str(&format!("  s += a{k};\n"));
    }
    src.push_str("  return s;\n}\nint g() { return f(250); }\n");
    let limits = Limits {
        max_call_depth: 300,
        ..Limits::default()
    };
    let p = Arc::new(build("deep.c", &src).unwrap_or_else(|e| panic!("{e}")));
    let a = run_on(Tier::Interpreter, &p, &limits, "g", &[]).expect("runs");
    assert!(a.result.is_ok(), "{:?}", a.result);
    let b = run_on(Tier::Compiled, &p, &limits, "g", &[]).expect("runs");
    let t = b.result.expect_err("the compiled tier traps");
    assert_eq!(t.kind, TrapKind::NativeStack, "{t}");
    assert_eq!((t.function.as_str(), t.line), ("f", n + 3), "{t}");
}
