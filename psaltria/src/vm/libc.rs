//! The C library intrinsics implemented by name (`<math.h>`'s `ldexp`/`frexp`/`modf`, the rest of
//! `<string.h>`, `<stdlib.h>`'s conversions, `<ctype.h>`, `assert`), on the instance's
//! bounds-checked memory, with C's semantics in the "C" locale (checked against gcc by
//! `tests/conformance/lib_*.c`). Each reads its arguments from the raw registers the
//! signature table (`front/intrinsic_sigs.rs`) typed.

use super::intrinsics::IntrCtx;
use crate::error::TrapKind;
use crate::front::intrinsic_sigs::INTRINSICS;

fn d(v: u64) -> f64 {
    f64::from_bits(v)
}

fn rd(v: f64) -> u64 {
    v.to_bits()
}

fn f(v: u64) -> f32 {
    f32::from_bits(v as u32)
}

fn rf(v: f32) -> u64 {
    u64::from(v.to_bits())
}

/// C99's `<math.h>` functions of one or two doubles or floats (libm, as the rest of `<math.h>`).
fn math(name: &str, a: &[u64]) -> Option<u64> {
    let x = |k: usize| d(a.get(k).copied().unwrap_or(0));
    let y = |k: usize| f(a.get(k).copied().unwrap_or(0));
    Some(match name {
        "ldexpf" => rf(libm::ldexpf(
            y(0),
            a.get(1).copied().unwrap_or(0) as u32 as i32,
        )),
        "expf" => rf(libm::expf(y(0))),
        "logf" => rf(libm::logf(y(0))),
        "round" => rd(libm::round(x(0))),
        "roundf" => rf(libm::roundf(y(0))),
        "trunc" => rd(libm::trunc(x(0))),
        "truncf" => rf(libm::truncf(y(0))),
        "rint" => rd(libm::rint(x(0))),
        "fmin" => rd(libm::fmin(x(0), x(1))),
        "fmax" => rd(libm::fmax(x(0), x(1))),
        "fminf" => rf(libm::fminf(y(0), y(1))),
        "fmaxf" => rf(libm::fmaxf(y(0), y(1))),
        "fdim" => rd(libm::fdim(x(0), x(1))),
        "hypot" => rd(libm::hypot(x(0), x(1))),
        "hypotf" => rf(libm::hypotf(y(0), y(1))),
        "cbrt" => rd(libm::cbrt(x(0))),
        "log2" => rd(libm::log2(x(0))),
        "exp2" => rd(libm::exp2(x(0))),
        "log1p" => rd(libm::log1p(x(0))),
        "expm1" => rd(libm::expm1(x(0))),
        "copysign" => rd(libm::copysign(x(0), x(1))),
        "fma" => rd(libm::fma(x(0), x(1), x(2))),
        _ => return None,
    })
}

/// `-1`, `0` or `1` as a C `int` in a register.
fn sign(o: std::cmp::Ordering) -> u64 {
    match o {
        std::cmp::Ordering::Less => u64::from(u32::MAX),
        std::cmp::Ordering::Equal => 0,
        std::cmp::Ordering::Greater => 1,
    }
}

fn int(v: i32) -> u64 {
    u64::from(v as u32)
}

impl IntrCtx<'_> {
    fn write(&mut self, addr: u64, bytes: &[u8]) -> Result<(), TrapKind> {
        let i = self.range(addr, bytes.len() as u64)?;
        self.mem[i..i + bytes.len()].copy_from_slice(bytes);
        Ok(())
    }

    /// Stores `end` through `endptr` (a `char **`) unless it is null.
    fn set_end(&mut self, endptr: u64, end: u64) -> Result<(), TrapKind> {
        if endptr == 0 {
            return Ok(());
        }
        self.write(endptr, &end.to_le_bytes())
    }
}

/// `isspace` in the "C" locale.
fn space(c: u8) -> bool {
    matches!(c, b' ' | b'\t' | b'\n' | b'\x0b' | b'\x0c' | b'\r')
}

/// `strtol`/`strtoul` on `s`: the value (wrapped as C does for `strtoul` of a negative number,
/// saturated on overflow), and the bytes consumed (0 when there is no number).
fn parse_integer(s: &[u8], base: u32, signed: bool) -> (u64, usize) {
    let mut i = 0;
    while i < s.len() && space(s[i]) {
        i += 1;
    }
    let neg = match s.get(i) {
        Some(b'-') => {
            i += 1;
            true
        }
        Some(b'+') => {
            i += 1;
            false
        }
        _ => false,
    };
    let hex_prefix = |i: usize| {
        s.get(i) == Some(&b'0')
            && matches!(s.get(i + 1), Some(b'x' | b'X'))
            && s.get(i + 2).is_some_and(|c| c.is_ascii_hexdigit())
    };
    let base = match base {
        0 if hex_prefix(i) => {
            i += 2;
            16
        }
        0 if s.get(i) == Some(&b'0') => 8,
        0 => 10,
        16 if hex_prefix(i) => {
            i += 2;
            16
        }
        b if (2..=36).contains(&b) => b,
        _ => return (0, 0),
    };
    let start = i;
    let mut value: u64 = 0;
    let mut overflow = false;
    while let Some(digit) = s.get(i).and_then(|&c| char::from(c).to_digit(base)) {
        match value
            .checked_mul(u64::from(base))
            .and_then(|v| v.checked_add(u64::from(digit)))
        {
            Some(v) => value = v,
            None => overflow = true,
        }
        i += 1;
    }
    if i == start {
        return (0, 0);
    }
    let v = if signed {
        let limit = if neg { 1u64 << 63 } else { (1u64 << 63) - 1 };
        if overflow || value > limit {
            if neg { 1u64 << 63 } else { limit }
        } else if neg {
            value.wrapping_neg()
        } else {
            value
        }
    } else if overflow {
        u64::MAX
    } else if neg {
        value.wrapping_neg()
    } else {
        value
    };
    (v, i)
}

/// `strtod` on `s`: the value (correctly rounded, as glibc's) and the bytes consumed (0: none).
/// Decimal numbers with an optional exponent, `inf`, `infinity` and `nan`, any case.
fn parse_double(s: &[u8]) -> (f64, usize) {
    let mut i = 0;
    while i < s.len() && space(s[i]) {
        i += 1;
    }
    let start = i;
    if matches!(s.get(i), Some(b'+' | b'-')) {
        i += 1;
    }
    let word = |i: usize, w: &str| {
        s.get(i..i + w.len())
            .is_some_and(|t| t.eq_ignore_ascii_case(w.as_bytes()))
    };
    let neg = s.get(start) == Some(&b'-');
    if word(i, "infinity") || word(i, "inf") {
        let n = if word(i, "infinity") { 8 } else { 3 };
        let v = if neg {
            f64::NEG_INFINITY
        } else {
            f64::INFINITY
        };
        return (v, i + n);
    }
    if word(i, "nan") {
        return (if neg { -f64::NAN } else { f64::NAN }, i + 3);
    }
    let digits = |mut i: usize| {
        while s.get(i).is_some_and(u8::is_ascii_digit) {
            i += 1;
        }
        i
    };
    let int_end = digits(i);
    let mut end = int_end;
    let mut any = int_end > i;
    if s.get(end) == Some(&b'.') {
        let frac_end = digits(end + 1);
        any |= frac_end > end + 1;
        end = frac_end;
    }
    if !any {
        return (0.0, 0);
    }
    if matches!(s.get(end), Some(b'e' | b'E')) {
        let mut e = end + 1;
        if matches!(s.get(e), Some(b'+' | b'-')) {
            e += 1;
        }
        let exp_end = digits(e);
        if exp_end > e {
            end = exp_end;
        }
    }
    let text = String::from_utf8_lossy(&s[start..end]);
    // Rust's parser is correctly rounded; it refuses a trailing `.` ("1."), which C accepts.
    let value = text
        .parse::<f64>()
        .or_else(|_| {
            text.replace(".e", "e")
                .replace(".E", "E")
                .trim_end_matches('.')
                .parse()
        })
        .unwrap_or(0.0);
    (value, end)
}

/// `frexp`: the mantissa in `[0.5, 1)` and the exponent.
fn frexp(x: f64) -> (f64, i32) {
    if x == 0.0 || !x.is_finite() {
        return (x, 0);
    }
    let (x, bias) = if x.abs() < f64::MIN_POSITIVE {
        (x * 2f64.powi(64), -64)
    } else {
        (x, 0)
    };
    let bits = x.to_bits();
    let e = ((bits >> 52) & 0x7ff) as i32 - 1022;
    let m = f64::from_bits((bits & !(0x7ff << 52)) | (1022 << 52));
    (m, e + bias)
}

/// The ctype classes of the "C" locale.
fn ctype(name: &str, c: i32) -> Option<i32> {
    let Ok(b) = u8::try_from(c) else {
        // EOF and everything outside unsigned char: no class, unchanged by the conversions.
        return Some(if matches!(name, "toupper" | "tolower") {
            c
        } else {
            0
        });
    };
    let yes = |t: bool| i32::from(t);
    Some(match name {
        "isalpha" => yes(b.is_ascii_alphabetic()),
        "isdigit" => yes(b.is_ascii_digit()),
        "isalnum" => yes(b.is_ascii_alphanumeric()),
        "isspace" => yes(space(b)),
        "isupper" => yes(b.is_ascii_uppercase()),
        "islower" => yes(b.is_ascii_lowercase()),
        "isprint" => yes((0x20..0x7f).contains(&b)),
        "isgraph" => yes(b.is_ascii_graphic()),
        "ispunct" => yes(b.is_ascii_punctuation()),
        "iscntrl" => yes(b < 0x20 || b == 0x7f),
        "isxdigit" => yes(b.is_ascii_hexdigit()),
        "toupper" => i32::from(b.to_ascii_uppercase()),
        "tolower" => i32::from(b.to_ascii_lowercase()),
        _ => return None,
    })
}

/// Calls the intrinsic of table entry `id` by its name.
pub(crate) fn call(id: u16, a: &[u64], ctx: &mut IntrCtx<'_>) -> Result<u64, TrapKind> {
    let arg = |k: usize| a.get(k).copied().unwrap_or(0);
    let Some(&(name, ..)) = INTRINSICS.get(usize::from(id)) else {
        return Err(TrapKind::Other(format!("unknown intrinsic {id}")));
    };
    Ok(match name {
        "__psaltria_vla_alloc" => {
            let n = arg(0) as i64;
            if n < 0 {
                return Err(TrapKind::VlaSize { bytes: n });
            }
            match ctx.heap.malloc(ctx.mem, ctx.sp, n.max(1) as u64) {
                0 => return Err(TrapKind::MemoryExhausted),
                p => p,
            }
        }
        "__psaltria_vla_free" => {
            ctx.heap.free_now(ctx.mem, arg(0))?;
            0
        }
        "ldexp" => {
            let e = arg(1) as u32 as i32;
            rd(libm::ldexp(d(arg(0)), e))
        }
        "frexp" => {
            let (m, e) = frexp(d(arg(0)));
            ctx.write(arg(1), &e.to_le_bytes())?;
            rd(m)
        }
        "modf" => {
            let x = d(arg(0));
            let whole = if x.is_infinite() { x } else { x.trunc() };
            let frac = if x.is_infinite() {
                0f64.copysign(x)
            } else {
                (x - whole).copysign(x)
            };
            ctx.write(arg(1), &whole.to_le_bytes())?;
            rd(frac)
        }
        "strrchr" => {
            let s = ctx.cstr(arg(0))?;
            let c = arg(1) as u8;
            if c == 0 {
                arg(0) + s.len() as u64
            } else {
                s.iter()
                    .rposition(|&b| b == c)
                    .map_or(0, |k| arg(0) + k as u64)
            }
        }
        "strpbrk" | "strcspn" | "strspn" => {
            let set = ctx.cstr(arg(1))?.to_vec();
            let s = ctx.cstr(arg(0))?;
            let in_set = |b: &u8| set.contains(b);
            match name {
                "strspn" => s.iter().take_while(|b| in_set(b)).count() as u64,
                "strcspn" => s.iter().take_while(|b| !in_set(b)).count() as u64,
                _ => s.iter().position(in_set).map_or(0, |k| arg(0) + k as u64),
            }
        }
        "strstr" => {
            let needle = ctx.cstr(arg(1))?.to_vec();
            let s = ctx.cstr(arg(0))?;
            if needle.is_empty() {
                arg(0)
            } else {
                s.windows(needle.len())
                    .position(|w| w == needle.as_slice())
                    .map_or(0, |k| arg(0) + k as u64)
            }
        }
        "strncat" => {
            let n = arg(2) as usize;
            let src = ctx.cstr(arg(1))?;
            let src = src[..src.len().min(n)].to_vec();
            let dl = ctx.cstr(arg(0))?.len() as u64;
            let mut out = src;
            out.push(0);
            ctx.write(arg(0).wrapping_add(dl), &out)?;
            arg(0)
        }
        "memchr" => {
            let n = arg(2);
            let i = ctx.range(arg(0), n)?;
            let c = arg(1) as u8;
            ctx.mem[i..i + n as usize]
                .iter()
                .position(|&b| b == c)
                .map_or(0, |k| arg(0) + k as u64)
        }
        "strcoll" => sign(ctx.cstr(arg(0))?.cmp(ctx.cstr(arg(1))?)),
        "atoi" => int(parse_integer(ctx.cstr(arg(0))?, 10, true).0 as i64 as i32),
        "atol" => parse_integer(ctx.cstr(arg(0))?, 10, true).0,
        "strtol" | "strtoul" => {
            let (v, used) = parse_integer(ctx.cstr(arg(0))?, arg(2) as u32, name == "strtol");
            ctx.set_end(arg(1), arg(0) + used as u64)?;
            v
        }
        "atof" => rd(parse_double(ctx.cstr(arg(0))?).0),
        "strtod" => {
            let (v, used) = parse_double(ctx.cstr(arg(0))?);
            ctx.set_end(arg(1), arg(0) + used as u64)?;
            rd(v)
        }
        "snprintf" | "vsnprintf" => {
            let (buf, size, fmt) = (arg(0), arg(1), arg(2));
            let s = if name == "snprintf" {
                super::printf::format(&ctx.space(), fmt, &a[3.min(a.len())..])?
            } else {
                let args = ctx.va_slots(fmt, arg(3))?;
                super::printf::format(&ctx.space(), fmt, &args)?
            };
            // At most size - 1 characters and the terminator; the result is the full length.
            if size > 0 {
                let n = s.len().min(size as usize - 1);
                let mut out = s[..n].to_vec();
                out.push(0);
                ctx.write(buf, &out)?;
            }
            s.len() as u64 & 0xffff_ffff
        }
        "exit" => {
            return Err(TrapKind::Exit {
                status: arg(0) as u32 as i32,
            });
        }
        "abort" => return Err(TrapKind::Abort),
        // The compiler lowers these to their own instructions; reaching here is a VM bug.
        "setjmp" | "longjmp" => {
            return Err(TrapKind::Other(format!(
                "{name} called as a library function"
            )));
        }
        "__psaltria_assert_fail" => {
            let expr = String::from_utf8_lossy(ctx.cstr(arg(0))?).into_owned();
            let file = String::from_utf8_lossy(ctx.cstr(arg(1))?).into_owned();
            let line = arg(2) as u32 as i32;
            return Err(TrapKind::Other(format!(
                "assertion `{expr}` failed at {file}:{line}"
            )));
        }
        other if let Some(r) = super::streams::call(other, a, ctx) => r?,
        other => match (ctype(other, arg(0) as u32 as i32), math(other, a)) {
            (Some(v), _) => int(v),
            (None, Some(v)) => v,
            (None, None) => return Err(TrapKind::Other(format!("unknown intrinsic `{other}`"))),
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_follow_c() {
        for (s, base, v, used) in [
            ("  -42xyz", 10, -42i64, 5),
            ("0x1fG", 0, 31, 4),
            ("0x", 16, 0, 1),
            ("017", 0, 15, 3),
            ("z", 36, 35, 1),
            ("99999999999999999999", 10, i64::MAX, 20),
            ("-99999999999999999999", 10, i64::MIN, 21),
            ("+", 10, 0, 0),
            ("12", 1, 0, 0),
        ] {
            let (got, n) = parse_integer(s.as_bytes(), base, true);
            assert_eq!((got as i64, n), (v, used), "{s:?} base {base}");
        }
        assert_eq!(parse_integer(b"-1", 10, false).0, u64::MAX);
        for (s, v, used) in [
            ("3.25e2x", 325.0, 6),
            (" -.5", -0.5, 4),
            ("1.", 1.0, 2),
            ("1e", 1.0, 1),
            ("1.e3", 1000.0, 4),
            ("INFINITY", f64::INFINITY, 8),
            ("-inf", f64::NEG_INFINITY, 4),
            (".", 0.0, 0),
            ("0.1", 0.1, 3),
        ] {
            assert_eq!(parse_double(s.as_bytes()), (v, used), "{s:?}");
        }
        assert!(parse_double(b"nan").0.is_nan());
        assert_eq!(frexp(8.0), (0.5, 4));
        assert_eq!(frexp(-3.0), (-0.75, 2));
        assert_eq!(frexp(f64::MIN_POSITIVE / 4.0), (0.5, -1023));
        assert_eq!(frexp(0.0), (0.0, 0));
    }
}
