//! Signatures of the C library functions psaltria implements itself (intrinsics).
//!
//! Encoding: `v` void, `i` int, `u` unsigned, `l` long, `L` unsigned long,
//! `f` float, `d` double, `p` pointer.

use super::types::{FuncSig, Type};

/// (name, return, params, variadic); the index is the intrinsic id.
pub const INTRINSICS: &[(&str, char, &str, bool)] = &[
    ("sin", 'd', "d", false),
    ("cos", 'd', "d", false),
    ("tan", 'd', "d", false),
    ("asin", 'd', "d", false),
    ("acos", 'd', "d", false),
    ("atan", 'd', "d", false),
    ("atan2", 'd', "dd", false),
    ("sinh", 'd', "d", false),
    ("cosh", 'd', "d", false),
    ("tanh", 'd', "d", false),
    ("sqrt", 'd', "d", false),
    ("pow", 'd', "dd", false),
    ("exp", 'd', "d", false),
    ("log", 'd', "d", false),
    ("log10", 'd', "d", false),
    ("floor", 'd', "d", false),
    ("ceil", 'd', "d", false),
    ("fabs", 'd', "d", false),
    ("fmod", 'd', "dd", false),
    ("sinf", 'f', "f", false),
    ("cosf", 'f', "f", false),
    ("tanf", 'f', "f", false),
    ("sqrtf", 'f', "f", false),
    ("fabsf", 'f', "f", false),
    ("floorf", 'f', "f", false),
    ("ceilf", 'f', "f", false),
    ("powf", 'f', "ff", false),
    ("atan2f", 'f', "ff", false),
    ("fmodf", 'f', "ff", false),
    ("abs", 'i', "i", false),
    ("labs", 'l', "l", false),
    ("printf", 'i', "p", true),
    ("sprintf", 'i', "pp", true),
    ("puts", 'i', "p", false),
    ("putchar", 'i', "i", false),
    ("strlen", 'L', "p", false),
    ("strcmp", 'i', "pp", false),
    ("strncmp", 'i', "ppL", false),
    ("strcpy", 'p', "pp", false),
    ("strncpy", 'p', "ppL", false),
    ("strcat", 'p', "pp", false),
    ("memset", 'p', "piL", false),
    ("memcpy", 'p', "ppL", false),
    ("memmove", 'p', "ppL", false),
    ("memcmp", 'i', "ppL", false),
    ("malloc", 'p', "L", false),
    ("calloc", 'p', "LL", false),
    ("free", 'v', "p", false),
    ("rand", 'i', "", false),
    ("srand", 'v', "u", false),
    ("realloc", 'p', "pL", false),
    ("strchr", 'p', "pi", false),
    ("vprintf", 'i', "pp", false),
    ("vsprintf", 'i', "ppp", false),
    // From here on, implemented by name in `vm/libc.rs`.
    ("ldexp", 'd', "di", false),
    ("frexp", 'd', "dp", false),
    ("modf", 'd', "dp", false),
    ("strrchr", 'p', "pi", false),
    ("strpbrk", 'p', "pp", false),
    ("strspn", 'L', "pp", false),
    ("strcspn", 'L', "pp", false),
    ("strstr", 'p', "pp", false),
    ("strncat", 'p', "ppL", false),
    ("memchr", 'p', "piL", false),
    ("strcoll", 'i', "pp", false),
    ("atoi", 'i', "p", false),
    ("atol", 'l', "p", false),
    ("atof", 'd', "p", false),
    ("strtol", 'l', "ppi", false),
    ("strtoul", 'L', "ppi", false),
    ("strtod", 'd', "pp", false),
    ("isalpha", 'i', "i", false),
    ("isdigit", 'i', "i", false),
    ("isalnum", 'i', "i", false),
    ("isspace", 'i', "i", false),
    ("isupper", 'i', "i", false),
    ("islower", 'i', "i", false),
    ("isprint", 'i', "i", false),
    ("isgraph", 'i', "i", false),
    ("ispunct", 'i', "i", false),
    ("iscntrl", 'i', "i", false),
    ("isxdigit", 'i', "i", false),
    ("toupper", 'i', "i", false),
    ("tolower", 'i', "i", false),
    ("__psaltria_assert_fail", 'v', "ppi", false),
    ("snprintf", 'i', "pLp", true),
    ("vsnprintf", 'i', "pLpp", false),
];

/// The first id implemented by name (`vm/libc.rs`).
pub const FIRST_NAMED: u16 = 54;

fn ty(c: char) -> Type {
    match c {
        'v' => Type::Void,
        'i' => Type::I32,
        'u' => Type::U32,
        'l' => Type::I64,
        'L' => Type::U64,
        'f' => Type::F32,
        'd' => Type::F64,
        _ => Type::ptr(Type::I8),
    }
}

/// Looks up an intrinsic by name: id and signature.
pub fn lookup(name: &str) -> Option<(u16, FuncSig)> {
    let id = INTRINSICS.iter().position(|(n, ..)| *n == name)?;
    let (_, r, ps, variadic) = INTRINSICS[id];
    Some((
        id as u16,
        FuncSig {
            ret: ty(r),
            params: ps.chars().map(ty).collect(),
            variadic,
            unspecified: false,
        },
    ))
}
