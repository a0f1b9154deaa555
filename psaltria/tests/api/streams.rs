//! `<stdio.h>` streams: `stderr` text is kept apart from `stdout`'s (and taken on its own), and a
//! pointer that is not one of the three streams traps naming the function and the line.

use super::*;

#[test]
fn stderr_is_its_own_buffer() {
    let src = "#include <stdio.h>\nint f() {\n  printf(\"out \");\n  fprintf(stderr, \"err %d\\n\", 7);\n  fputs(\"more\", stderr);\n  fputc('!', stdout);\n  return 0;\n}\n";
    let mut inst = instance(src);
    inst.call(&mut NoHost, "f", &[]).expect("runs");
    assert_eq!(inst.take_output(), "out !");
    assert_eq!(inst.take_error_output(), "err 7\nmore");
    assert_eq!(inst.take_error_output(), "", "taken");
}

#[test]
fn a_pointer_that_is_not_a_stream_traps() {
    let cases = [
        // NULL, which C leaves undefined.
        (
            "  FILE *f = fopen(\"x\", \"r\");\n  fprintf(f, \"%d\", 1);",
            "fprintf",
            4,
        ),
        // Any other pointer.
        ("  char buf[4];\n  fputs(\"x\", (FILE *)buf);", "fputs", 4),
        ("  fclose((FILE *)4);", "fclose", 3),
    ];
    for (body, name, line) in cases {
        let src = format!(
            "#include <stdio.h>\nint f() {{\n{body}\n  return 0;\n}}\nint ok() {{ return 1; }}\n"
        );
        let t = trap_of(&src, "f", Limits::default());
        assert!(t.to_string().contains(&format!("{name}: ")), "{body}: {t}");
        assert!(t.to_string().contains("is not a stream"), "{t}");
        assert_eq!(t.line, line, "{body}: {t}");
    }
}
