//! `setjmp`/`longjmp` (<setjmp.h>): jumps to a live activation only, whatever the buffer holds;
//! unwinding leaves the call stack and memory as a return would; metering stays exact.

use super::*;

const PRELUDE: &str = "#include <setjmp.h>\n#include <string.h>\nint ok() { return 1; }\n";

#[test]
fn longjmp_needs_a_live_setjmp() {
    let cases = [
        // The function that called setjmp has returned.
        (
            "static jmp_buf b;\nstatic void arm(void) { setjmp(b); }\nint f() {\n  arm();\n  longjmp(b, 1);\n  return 0;\n}",
            8,
        ),
        // Never set.
        (
            "int f() {\n  jmp_buf b;\n  memset(b, 0, sizeof b);\n  longjmp(b, 1);\n  return 0;\n}",
            7,
        ),
        // Forged: a live point's slot with another generation.
        (
            "int f() {\n  jmp_buf b;\n  if (setjmp(b) == 0) { b[0] += 1L << 32; longjmp(b, 1); }\n  return 0;\n}",
            6,
        ),
        // Set in a callee that has been unwound by a longjmp to its caller.
        (
            "static jmp_buf top, mid;\nstatic void g(void) { if (setjmp(mid) == 0) longjmp(top, 1); }\nint f() {\n  if (setjmp(top) == 0) g();\n  longjmp(mid, 1);\n  return 0;\n}",
            8,
        ),
    ];
    for (body, line) in cases {
        let t = trap_of(&format!("{PRELUDE}{body}"), "f", Limits::default());
        assert_eq!(t.kind, TrapKind::LongJmpTarget, "{body}: {t}");
        assert_eq!(t.line, line, "{body}: {t}");
        assert!(t.to_string().contains("longjmp"), "{t}");
    }
    // A buffer kept in a global from an earlier call names no point of a later one, even one
    // made in the same slot.
    let src = format!(
        "{PRELUDE}static jmp_buf kept;\nint arm() {{ return setjmp(kept); }}\nint f() {{\n  jmp_buf fresh;\n  if (setjmp(fresh) == 0)\n    longjmp(kept, 1);\n  return 0;\n}}"
    );
    let p = Arc::new(build("kept.c", &src).unwrap_or_else(|e| panic!("{e}")));
    let mut i = Instance::new(p, Limits::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(i.call(&mut NoHost, "arm", &[]).ok(), Some(Value::I32(0)));
    let t = i.call(&mut NoHost, "f", &[]).expect_err("stale jmp_buf");
    assert_eq!(t.kind, TrapKind::LongJmpTarget, "{t}");
    assert_eq!(t.line, 9, "{t}");
    // A jmp_buf outside memory is an ordinary access trap at the call.
    let t = trap_of(
        &format!("{PRELUDE}int f() {{\n  longjmp((long *)16, 1);\n  return 0;\n}}"),
        "f",
        Limits::default(),
    );
    assert_eq!(t.line, 5, "{t}");
}

#[test]
fn unwinding_frees_the_stack_and_keeps_memory_usable() {
    // 10 000 jumps out of a recursion 200 deep: no call-depth or stack growth, and the frames
    // the jump discarded are dead stack afterwards (a pointer into one traps).
    let src = format!(
        "{PRELUDE}static jmp_buf b;\nstatic int *leak;\nstatic int down(int n) {{ int local[4]; local[0] = n; if (n == 0) {{ leak = local; longjmp(b, 5); }} return down(n - 1) + local[0]; }}\n\
         int f() {{ int k, s = 0; for (k = 0; k < 10000; k++) {{ int r = setjmp(b); if (r == 0) down(200); else s += r; }} return s; }}\n\
         int g() {{ if (setjmp(b) == 0) down(3); return *leak; }}\n"
    );
    let mut i = instance(&src);
    assert_eq!(i.call(&mut NoHost, "f", &[]).ok(), Some(Value::I32(50_000)));
    let t = trap_of(&src, "g", Limits::default());
    assert!(matches!(t.kind, TrapKind::DeadStack { .. }), "{t}");
}

#[test]
fn metering_counts_the_path_taken_exactly() {
    // The budget that runs a program with jumps is exact: one less traps.
    let src = format!(
        "{PRELUDE}static jmp_buf b;\nstatic void g(int n) {{ if (n) longjmp(b, n); }}\n\
         int main() {{ volatile int s = 0; int r = setjmp(b); s += r; if (r < 30) g(r + 1); return s; }}\n"
    );
    let p = Arc::new(build("j.c", &src).unwrap_or_else(|e| panic!("{e}")));
    let mut i = Instance::new(p.clone(), Limits::default()).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(i.call(&mut NoHost, "main", &[]).ok(), Some(Value::I32(465)));
    let n = i.last_call_instructions();
    let with = |budget| {
        let limits = Limits {
            instructions_per_call: budget,
            ..Limits::default()
        };
        let mut j = Instance::new(p.clone(), limits).unwrap_or_else(|e| panic!("{e}"));
        j.call(&mut NoHost, "main", &[])
    };
    assert_eq!(with(n).ok(), Some(Value::I32(465)));
    assert!(matches!(
        with(n - 1).err().map(|t| t.kind),
        Some(TrapKind::InstructionBudget { .. })
    ));
    // The count is the same as the IR instructions run: each of the 30 jumps lands on a block
    // whose instructions are charged once more.
    assert!(n > 30 * 5, "{n}");
}
