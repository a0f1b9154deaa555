//! Memory-safety traps of the VM and the documented bit-field layout.

use super::*;

#[test]
fn trap_use_after_free_and_heap_overflow() {
    let cases = [
        // Use after free: a load, a store, and a library function through the stale pointer.
        (
            "int *a = malloc(40);\n  a[0] = 1;\n  free(a);\n  return a[0];",
            8,
            "uaf",
        ),
        (
            "int *a = malloc(40);\n  free(a);\n  a[3] = 1;\n  return 0;",
            7,
            "uaf",
        ),
        (
            "char *s = malloc(8);\n  strcpy(s, \"abc\");\n  free(s);\n  return strlen(s);",
            8,
            "uaf",
        ),
        // One past the requested size, the block header, a library write past the end.
        (
            "char *p = malloc(5);\n  p[4] = 1;\n  p[5] = 1;\n  return 0;",
            7,
            "overflow",
        ),
        (
            "int *p = malloc(16);\n  p[0] = 1;\n  p[-1] = 7;\n  return 0;",
            7,
            "overflow",
        ),
        (
            "char *p = malloc(6);\n  memset(p, 'x', 6);\n  memset(p, 0, 7);\n  return 0;",
            7,
            "overflow",
        ),
        // A heap string without its NUL: strlen reads past the block.
        (
            "char *p = malloc(4);\n  memset(p, 'x', 4);\n  int n = (int)strlen(p);\n  return n;",
            7,
            "overflow",
        ),
    ];
    for (body, line, want) in cases {
        let src = format!(
            "#include <stdlib.h>\n#include <string.h>\nint ok() {{ return 1; }}\nint f() {{\n  {body}\n}}"
        );
        let t = trap_of(&src, "f", Limits::default());
        match want {
            "uaf" => assert!(
                matches!(t.kind, TrapKind::UseAfterFree { .. }),
                "{body}: {t}"
            ),
            _ => assert!(
                matches!(t.kind, TrapKind::HeapOverflow { .. }),
                "{body}: {t}"
            ),
        }
        assert_eq!(t.line, line, "{body}: {t}");
    }
}

#[test]
fn freed_blocks_are_quarantined_then_reused() {
    // A freed block is not handed out again at once (so stale pointers keep trapping)...
    let mut i = instance(
        "#include <stdlib.h>\nint main() { int *a = malloc(40); free(a); int *b = malloc(40); return a == b; }",
    );
    assert_eq!(i.call(&mut NoHost, "main", &[]).ok(), Some(Value::I32(0)));
    // ...but memory is recycled: 100 000 allocate/free rounds of 1 KiB fit in 1 MiB, and
    // realloc keeps the contents while the block grows.
    let mut i = instance(
        "#include <stdlib.h>\nint main() {\n  for (int k = 0; k < 100000; k++) { char *p = malloc(1024); if (!p) return -k; p[1023] = 1; free(p); }\n  int *v = 0; int n = 0;\n  for (int k = 0; k < 5000; k++) { v = realloc(v, (n + 1) * sizeof(int)); if (!v) return -1; v[n++] = k; }\n  long s = 0; for (int k = 0; k < n; k++) s += v[k];\n  free(v);\n  return s == 5000L * 4999 / 2;\n}",
    );
    assert_eq!(i.call(&mut NoHost, "main", &[]).ok(), Some(Value::I32(1)));
}

#[test]
fn trap_dangling_pointer_to_a_returned_frame() {
    let cases = [
        (
            "int *g(void) {\n  int x[2] = {1, 2};\n  return x;\n}\nint f() {\n  int *p = g();\n  return p[1];\n}",
            9,
        ),
        (
            "char *g(void) {\n  char s[8] = \"dead\";\n  char *p = s;\n  return p;\n}\nint f() {\n  return (int)strlen(g());\n}",
            9,
        ),
    ];
    for (src, line) in cases {
        let src = format!("#include <string.h>\nint ok() {{ return 1; }}\n{src}");
        let t = trap_of(&src, "f", Limits::default());
        assert!(matches!(t.kind, TrapKind::DeadStack { .. }), "{src}: {t}");
        assert_eq!(t.line, line, "{src}: {t}");
    }
}

#[test]
fn bit_field_layout_is_msvc_style() {
    // Sizes and unit sharing as documented in the README (C leaves bit-field layout to the
    // implementation; the gcc-checked programs print no layout-dependent values).
    let mut i = instance(
        "struct a { int x : 4; char c; };\nstruct b { unsigned x : 20, y : 12; };\nstruct c { unsigned x : 20, y : 13; };\nstruct d { char x : 3; int y : 3; };\nstruct e { unsigned x : 1; unsigned : 0; unsigned y : 1; };\nunion u { unsigned x : 3; long y : 40; };\nint main() { return sizeof(struct a) * 100000 + sizeof(struct b) * 10000 + sizeof(struct c) * 1000 + sizeof(struct d) * 100 + sizeof(struct e) * 10 + sizeof(union u) / 8; }",
    );
    assert_eq!(
        i.call(&mut NoHost, "main", &[]).ok(),
        Some(Value::I32(
            8 * 100000 + 4 * 10000 + 8 * 1000 + 8 * 100 + 8 * 10 + 1
        ))
    );
}

#[test]
fn trap_misaligned_access() {
    // A scalar access must be aligned to its size; byte-wise library functions need not be.
    let t = trap_of(
        "int ok() { return 1; }\nint f() {\n  unsigned char b[12] = {0, 1, 2, 3, 4, 5, 6, 7, 8};\n  int *p = (int *)(b + 1);\n  return *p;\n}",
        "f",
        Limits::default(),
    );
    assert!(
        matches!(t.kind, TrapKind::Misaligned { size: 4, .. }),
        "{t}"
    );
    assert_eq!((t.line, t.col), (5, 10), "{t}");
    let t = trap_of(
        "int ok() { return 1; }\nint f() {\n  double d[2];\n  double *q = (double *)((char *)d + 4);\n  *q = 0.5;\n  return 0;\n}",
        "f",
        Limits::default(),
    );
    assert!(
        matches!(t.kind, TrapKind::Misaligned { size: 8, .. }),
        "{t}"
    );
    assert_eq!(t.line, 5, "{t}");
    let mut i = instance(
        "#include <string.h>\nint main() { char b[16]; int v = 0x01020304, w = 0; memcpy(b + 1, &v, 4); memcpy(&w, b + 1, 4); return w == v; }",
    );
    assert_eq!(i.call(&mut NoHost, "main", &[]).ok(), Some(Value::I32(1)));
}

#[test]
fn variable_length_arrays_trap_on_a_negative_size_and_when_they_do_not_fit() {
    let t = trap_of(
        "int ok() { return 1; }\nint f() {\n  int n = -3;\n  int a[n];\n  return a[0];\n}",
        "f",
        Limits::default(),
    );
    assert!(matches!(t.kind, TrapKind::VlaSize { bytes: -12 }), "{t}");
    assert_eq!(t.line, 4, "{t}");
    // 2 MB on a 1 MB memory.
    let t = trap_of(
        "int ok() { return 1; }\nint f() {\n  int n = 1 << 19;\n  int a[n];\n  a[0] = 1;\n  return a[0];\n}",
        "f",
        Limits::default(),
    );
    assert!(matches!(t.kind, TrapKind::MemoryExhausted), "{t}");
    assert_eq!(t.line, 4, "{t}");
    // Past its end: outside every live heap block (here, past the end of memory).
    let t = trap_of(
        "int ok() { return 1; }\nint f() {\n  int n = 4;\n  int a[n];\n  int *p = a;\n  return p[6];\n}",
        "f",
        Limits::default(),
    );
    assert!(
        matches!(
            t.kind,
            TrapKind::HeapOverflow { .. } | TrapKind::OutOfBounds { .. }
        ),
        "{t}"
    );
    assert_eq!(t.line, 6, "{t}");
}
