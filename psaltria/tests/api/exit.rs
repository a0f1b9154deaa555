//! `exit` and `abort` (<stdlib.h>): they end the program from any depth; the output so far stays,
//! the instance stays usable, and the host sees the status (or the abort) with its position.

use super::*;

#[test]
fn exit_ends_the_program_from_any_depth_with_its_status() {
    let src = "#include <stdio.h>\n#include <stdlib.h>\nint ok() { return 1; }\n\
               static int depth(int n) {\n  if (n == 0) { printf(\"leaving\\n\"); exit(EXIT_FAILURE + 2); }\n  return depth(n - 1) + 1;\n}\n\
               int f() { printf(\"start\\n\"); depth(5); printf(\"never\\n\"); return 0; }\n\
               int g() { abort(); return 0; }\n";
    let p = build("exit.c", src).unwrap_or_else(|e| panic!("{e}"));
    let mut i = Instance::new(Arc::new(p), Limits::default()).unwrap_or_else(|e| panic!("{e}"));
    let t = i.call(&mut NoHost, "f", &[]).expect_err("exit");
    assert_eq!(t.kind, TrapKind::Exit { status: 3 }, "{t}");
    assert_eq!((t.function.as_str(), t.line), ("depth", 5), "{t}");
    assert_eq!(i.take_output(), "start\nleaving\n");
    assert!(i.call(&mut NoHost, "ok", &[]).is_ok(), "usable after exit");
    let t = i.call(&mut NoHost, "g", &[]).expect_err("abort");
    assert_eq!(t.kind, TrapKind::Abort, "{t}");
    assert_eq!((t.function.as_str(), t.line), ("g", 9), "{t}");
    assert!(t.to_string().contains("abort() called"), "{t}");
}
