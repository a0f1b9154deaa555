//! Whole-system tests of `ultraport carmina run|check`: output, exit status, diagnostics, traps and
//! includes, through the built binary.

use crate::support;

use std::path::Path;

use support::{scratch, text, ultraport};

fn write(dir: &Path, name: &str, src: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, src).expect("write source");
    path.to_string_lossy().into_owned()
}

#[test]
fn run_prints_output_and_exits_with_mains_value() {
    let dir = scratch("carmina-run");
    let f = write(
        &dir,
        "hello.c",
        "#include <stdio.h>\nint main(void) { int i; for (i = 0; i < 3; i++) printf(\"%d,\", i * i); \
         printf(\"done\\n\"); return 300; }\n",
    );
    let out = ultraport(&["carmina", "run", &f], &[]);
    assert_eq!(text(&out.stdout), "0,1,4,done\n");
    assert_eq!(out.status.code(), Some(300 & 0xff), "{}", text(&out.stderr));

    let ok = write(&dir, "zero.c", "int main(void) { return 0; }\n");
    let out = ultraport(&["carmina", "run", &ok], &[]);
    assert_eq!(out.status.code(), Some(0));
}

#[test]
fn compile_error_is_status_2_with_position_and_caret() {
    let dir = scratch("carmina-error");
    let f = write(
        &dir,
        "bad.c",
        "int main(void)\n{\n    int x = 1;\n    return x + undefined_name;\n}\n",
    );
    for cmd in ["run", "check"] {
        let out = ultraport(&["carmina", cmd, &f], &[]);
        assert_eq!(out.status.code(), Some(2), "{cmd}");
        let err = text(&out.stderr);
        assert!(err.contains("bad.c:4:16"), "{cmd}: {err}");
        assert!(err.contains('^'), "{cmd}: {err}");
        assert!(out.stdout.is_empty());
    }
    let good = write(&dir, "good.c", "int main(void) { return 7; }\n");
    let out = ultraport(&["carmina", "check", &good], &[]);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
}

#[test]
fn exhausted_budget_is_status_3_and_output_is_flushed() {
    let dir = scratch("carmina-budget");
    let f = write(
        &dir,
        "spin.c",
        "int main(void) { int n = 0; printf(\"start\\n\"); for (;;) n++; return n; }\n",
    );
    let out = ultraport(&["carmina", "run", &f, "--budget", "10000"], &[]);
    assert_eq!(out.status.code(), Some(3));
    assert_eq!(text(&out.stdout), "start\n");
    assert!(
        text(&out.stderr).contains("budget"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn division_by_zero_is_status_3_with_position() {
    let dir = scratch("carmina-div");
    let f = write(
        &dir,
        "div.c",
        "int f(int a, int b)\n{\n    return a / b;\n}\nint main(void) { printf(\"x\\n\"); return f(1, 0); }\n",
    );
    let out = ultraport(&["carmina", "run", &f], &[]);
    assert_eq!(out.status.code(), Some(3));
    assert_eq!(text(&out.stdout), "x\n");
    let err = text(&out.stderr);
    assert!(err.contains("div.c:3:"), "{err}");
    assert!(err.contains("division by zero"), "{err}");
}

#[test]
fn quoted_include_is_relative_to_the_including_file() {
    let dir = scratch("carmina-include");
    std::fs::create_dir_all(dir.join("lib")).expect("mkdir");
    write(
        &dir,
        "lib/twice.h",
        "#include \"inner.h\"\n#define TWICE(x) ((x) * K)\n",
    );
    write(&dir, "lib/inner.h", "#define K 2\n");
    let f = write(
        &dir,
        "main.c",
        "#include \"lib/twice.h\"\n#include <string.h>\nint main(void) { return TWICE(21) + (int)strlen(\"\"); }\n",
    );
    // Run from another folder: includes must not depend on the working directory.
    let out = ultraport(&["carmina", "run", &f], &[]);
    assert_eq!(out.status.code(), Some(42), "{}", text(&out.stderr));
}

#[test]
fn main_gets_argc_and_argv_after_a_double_dash() {
    let dir = scratch("carmina-argv");
    let f = write(
        &dir,
        "args.c",
        "#include <stdio.h>\n#include <stdlib.h>\n#include <string.h>\n\
         int main(int argc, char **argv) {\n  int i, total = 0;\n  \
         for (i = 1; i < argc; i++) { total += atoi(argv[i]); printf(\"[%s]\", argv[i]); }\n  \
         printf(\" %d %d %s\\n\", argc, argv[argc] == NULL, strstr(argv[0], \"args.c\") ? \"named\" : \"?\");\n  \
         return total;\n}\n",
    );
    let out = ultraport(
        &["carmina", "run", &f, "--", "3", "4", "35", "two words"],
        &[],
    );
    assert_eq!(text(&out.stdout), "[3][4][35][two words] 5 1 named\n");
    assert_eq!(out.status.code(), Some(42), "{}", text(&out.stderr));
    // No arguments: argc is 1.
    let out = ultraport(&["carmina", "run", &f], &[]);
    assert_eq!(text(&out.stdout), " 1 1 named\n");
    // A main of another shape is refused, naming it.
    let odd = write(&dir, "odd.c", "int main(int a) { return a; }\n");
    let out = ultraport(&["carmina", "run", &odd, "--", "x"], &[]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        text(&out.stderr).contains("`main` takes 1 parameters"),
        "{}",
        text(&out.stderr)
    );
}
