//! Built-in headers shipped with psaltria, used when the embedder's resolver has no such file.

/// Text of a built-in header, if `name` is one.
pub fn builtin(name: &str) -> Option<&'static str> {
    Some(match name {
        "math.h" => include_str!("../../include/math.h"),
        "stdio.h" => include_str!("../../include/stdio.h"),
        "stdlib.h" => include_str!("../../include/stdlib.h"),
        "string.h" => include_str!("../../include/string.h"),
        "um_types.h" => include_str!("../../include/um_types.h"),
        "stddef.h" => include_str!("../../include/stddef.h"),
        "limits.h" => include_str!("../../include/limits.h"),
        "stdbool.h" => include_str!("../../include/stdbool.h"),
        "stdarg.h" => include_str!("../../include/stdarg.h"),
        "ctype.h" => include_str!("../../include/ctype.h"),
        "assert.h" => include_str!("../../include/assert.h"),
        "float.h" => include_str!("../../include/float.h"),
        "stdint.h" => include_str!("../../include/stdint.h"),
        "setjmp.h" => include_str!("../../include/setjmp.h"),
        _ => return None,
    })
}
