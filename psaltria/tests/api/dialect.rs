//! The dialects: `--std c89` refuses each C99 construct by name.

use super::*;

/// The test options in dialect `std`.
fn dialect(std: psaltria::Std) -> CompileOptions<'static> {
    CompileOptions { std, ..opts() }
}

#[test]
fn strict_c89_names_every_c99_construct_it_refuses() {
    let src = "struct S { int a; };\n\
               inline static int f(long long x) { return (int)x; }\n\
               int g(int v[static 2]) { return v[0]; }\n\
               int main(void)\n{\n    struct S s = { .a = 1 };\n    int n = 0;\n    n += f(2);\n\
               \x20   int late = 3;\n    for (int i = 0; i < 2; i++) n += i;\n\
               \x20   n += (struct S){4}.a;\n    _Bool b = 1;\n\
               \x20   return n + late + s.a + b + __func__[0];\n}\n\
               int h(int k) { int v[k]; v[0] = k; return v[0]; }\n";
    let c99 = dialect(psaltria::Std::C99);
    assert!(compile("c99.c", src, &c99).is_ok(), "C99 accepts it all");
    let c89 = dialect(psaltria::Std::C89);
    let errs = compile("c99.c", src, &c89)
        .expect_err("C89 refuses")
        .to_string();
    for (at, what) in [
        ("2:1", "`inline`"),
        ("2:26", "`long long`"),
        ("3:13", "a qualified array parameter"),
        ("6:20", "a designated initialiser"),
        ("9:5", "a declaration after a statement"),
        ("10:10", "a declaration in `for`"),
        ("11:10", "a compound literal"),
        ("12:5", "`_Bool`"),
        ("13:33", "`__func__`"),
        ("15:22", "a variable length array"),
    ] {
        let line = format!("c99.c:{at}: error: {what} is C99: `--std c89` refuses it");
        assert!(errs.contains(&line), "missing {line}:\n{errs}");
    }
    // A C89 program compiles the same in both.
    let plain = "int main(void) { int i, t = 0; for (i = 0; i < 4; i++) t += i; return t; }";
    assert!(compile("p.c", plain, &c89).is_ok());
}

#[test]
fn strict_c89_refuses_line_comments_variadic_macros_and_c99_library_calls() {
    let src = "#include <math.h>\n#include <stdio.h>\n\
               #define LOG(...) printf(__VA_ARGS__)\n\
               int main(void) // C99 comment\n{\n    char b[8];\n\
               \x20   double r = round(2.5) + floor(1.5);\n\
               \x20   snprintf(b, 8, \"%d\", 1);\n    LOG(\"x\");\n    return (int)r;\n}\n";
    let c99 = dialect(psaltria::Std::C99);
    assert!(compile("c99.c", src, &c99).is_ok(), "C99 accepts it all");
    let c89 = dialect(psaltria::Std::C89);
    let errs = compile("c99.c", src, &c89)
        .expect_err("C89 refuses")
        .to_string();
    for (at, what) in [
        ("3:13", "a variadic macro is C99"),
        ("4:16", "a `//` comment is C99"),
        ("7:16", "`round` is a C99 library function"),
        ("8:5", "`snprintf` is a C99 library function"),
    ] {
        let line = format!("c99.c:{at}: error: {what}: `--std c89` refuses it");
        assert!(errs.contains(&line), "missing {line}:\n{errs}");
    }
    // C89's own library (floor, printf) is not refused, nor a program's own function of a C99
    // library name.
    assert!(!errs.contains("`floor`"), "{errs}");
    let own =
        "static double round(double x) { return x; }\nint main(void) { return (int)round(2.0); }";
    assert!(compile("own.c", own, &c89).is_ok());
}

#[test]
fn strict_c89_refuses_anonymous_members_that_c99_mode_accepts() {
    let src = "struct S { int a; union { int b; float f; }; };\n\
               int main(void) { struct S s; s.b = 2; return s.a = 1, s.a + s.b; }\n";
    assert!(compile("anon.c", src, &dialect(psaltria::Std::C99)).is_ok());
    let errs = compile("anon.c", src, &dialect(psaltria::Std::C89))
        .expect_err("C89 refuses")
        .to_string();
    assert!(
        errs.contains(
            "anon.c:1:44: error: an anonymous struct or union member is C11: `--std c89` refuses it"
        ),
        "{errs}"
    );
}
