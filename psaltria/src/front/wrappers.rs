//! Library functions as values. The C library is built into the VM (intrinsics, called by
//! name), so it has no code whose address could be taken; when a unit uses one as a value
//! (`int (*p)(FILE *, const char *, ...) = &fprintf;`, `qsort`'s comparator aside), [`crate::compile`]
//! compiles it a second time with a wrapper appended: a Carmina function that calls the library
//! function with its own arguments (the variadic `printf` family through its `v` form), which the
//! checker then hands out in its place, with the library function's type. The wrappers come after
//! a `#line` of their own, so the unit's positions are unchanged.

use std::fmt::Write;
use std::rc::Rc;

use super::intrinsic_sigs::INTRINSICS;

/// The name of the wrapper of library function `lib`.
pub fn name(lib: &str) -> String {
    format!("__psaltria_addr_{lib}")
}

/// The C type of a signature letter of [`INTRINSICS`]; pointers are `void *`, which converts to
/// and from every object pointer the library's prototypes use.
fn c_type(c: char) -> &'static str {
    match c {
        'v' => "void",
        'i' => "int",
        'u' => "unsigned",
        'l' => "long",
        'L' => "unsigned long",
        'f' => "float",
        'd' => "double",
        _ => "void *",
    }
}

/// The `v` form of a variadic library function: it takes the arguments after the named ones as a
/// `va_list` last.
fn v_form(lib: &str) -> Option<&'static str> {
    Some(match lib {
        "printf" => "vprintf",
        "fprintf" => "vfprintf",
        "sprintf" => "vsprintf",
        "snprintf" => "vsnprintf",
        _ => return None,
    })
}

/// The source text of the wrappers of `libs` (library function names), after a `#line` naming
/// them; `None` when one of them has no wrapper (not a library function, or variadic without a
/// `v` form), in which case the unit keeps its error.
pub fn source(libs: &[Rc<str>]) -> Option<String> {
    let mut s = String::from("\n#line 1 \"<library function wrappers>\"\n#include <stdarg.h>\n");
    for lib in libs {
        let &(_, ret, params, variadic) = INTRINSICS.iter().find(|(n, ..)| *n == &**lib)?;
        let args: Vec<String> = (0..params.len()).map(|k| format!("__a{k}")).collect();
        let decl: Vec<String> = params
            .chars()
            .zip(&args)
            .map(|(c, a)| format!("{} {a}", c_type(c)))
            .collect();
        let mut decl = if decl.is_empty() {
            "void".to_string()
        } else {
            decl.join(", ")
        };
        let ret_ty = c_type(ret);
        let give = if ret == 'v' { "" } else { "return " };
        if variadic {
            let v = v_form(lib)?;
            let last = args.last()?;
            decl.push_str(", ...");
            let _ = writeln!(
                s,
                "{ret_ty} {}({decl}) {{ va_list __ap; {ret_ty} __r; va_start(__ap, {last}); \
                 __r = {v}({}, __ap); va_end(__ap); return __r; }}",
                name(lib),
                args.join(", ")
            );
        } else {
            let _ = writeln!(
                s,
                "{ret_ty} {}({decl}) {{ {give}{lib}({}); }}",
                name(lib),
                args.join(", ")
            );
        }
    }
    Some(s)
}
