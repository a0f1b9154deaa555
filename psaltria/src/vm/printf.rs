//! `printf`-family formatting: `%d %i %u %x %X %o %c %s %f %F %e %E %g %G %p %%`
//! with flags `-+ 0#`, width, precision (`*` too) and length modifiers `hh h l ll z`.

use super::memory::Space;
use crate::error::TrapKind;

#[derive(Default)]
struct Spec {
    left: bool,
    plus: bool,
    space: bool,
    zero: bool,
    alt: bool,
    width: usize,
    prec: Option<usize>,
}

fn pad(out: &mut Vec<u8>, body: &str, sp: &Spec, numeric: bool) {
    let len = body.len();
    if len >= sp.width {
        out.extend_from_slice(body.as_bytes());
        return;
    }
    let fill = sp.width - len;
    if sp.left {
        out.extend_from_slice(body.as_bytes());
        out.extend(std::iter::repeat_n(b' ', fill));
    } else if sp.zero && numeric {
        let (sign, rest) = match body.as_bytes().first() {
            Some(b'-' | b'+' | b' ') => body.split_at(1),
            _ => ("", body),
        };
        let (pfx, rest) = if rest.starts_with("0x") || rest.starts_with("0X") {
            rest.split_at(2)
        } else {
            ("", rest)
        };
        out.extend_from_slice(sign.as_bytes());
        out.extend_from_slice(pfx.as_bytes());
        out.extend(std::iter::repeat_n(b'0', fill));
        out.extend_from_slice(rest.as_bytes());
    } else {
        out.extend(std::iter::repeat_n(b' ', fill));
        out.extend_from_slice(body.as_bytes());
    }
}

fn exp_form(v: f64, prec: usize, upper: bool) -> String {
    let s = format!("{v:.prec$e}");
    let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
    let ev: i32 = e.parse().unwrap_or(0);
    let r = format!("{m}e{}{:02}", if ev < 0 { '-' } else { '+' }, ev.abs());
    if upper { r.to_uppercase() } else { r }
}

fn float_str(v: f64, conv: u8, sp: &Spec) -> String {
    let upper = conv.is_ascii_uppercase();
    if !v.is_finite() {
        let s = if v.is_nan() {
            "nan"
        } else if v < 0.0 {
            "-inf"
        } else {
            "inf"
        };
        return if upper {
            s.to_uppercase()
        } else {
            s.to_string()
        };
    }
    let prec = sp.prec.unwrap_or(6).min(60);
    let mut s = match conv.to_ascii_lowercase() {
        b'f' => format!("{v:.prec$}"),
        b'e' => exp_form(v, prec, upper),
        _ => {
            let p = if prec == 0 { 1 } else { prec };
            let x = if v == 0.0 {
                0
            } else {
                v.abs().log10().floor() as i32
            };
            // Recompute exponent after rounding to p significant digits.
            let e_str = exp_form(v, p - 1, false);
            let x = e_str
                .split_once('e')
                .and_then(|(_, e)| e.parse::<i32>().ok())
                .unwrap_or(x);
            let mut r = if x < -4 || x >= p as i32 {
                exp_form(v, p - 1, upper)
            } else {
                let fp = (p as i32 - 1 - x).max(0) as usize;
                format!("{v:.fp$}")
            };
            if !sp.alt {
                let (mant, exp) = match r.find(['e', 'E']) {
                    Some(i) => (r[..i].to_string(), r[i..].to_string()),
                    None => (r.clone(), String::new()),
                };
                let mant = if mant.contains('.') {
                    mant.trim_end_matches('0').trim_end_matches('.').to_string()
                } else {
                    mant
                };
                r = mant + &exp;
            }
            r
        }
    };
    if sp.alt && !s.contains('.') {
        // `#`: always a decimal point (`%#.0f` of 3 is `3.`).
        let at = s.find(['e', 'E']).unwrap_or(s.len());
        s.insert(at, '.');
    }
    if v >= 0.0 && !s.starts_with('-') {
        if sp.plus {
            s.insert(0, '+');
        } else if sp.space {
            s.insert(0, ' ');
        }
    }
    s
}

/// Formats `fmt` (address in memory) with raw variadic argument registers.
pub(crate) fn format(mem: &Space<'_>, fmt: u64, args: &[u64]) -> Result<Vec<u8>, TrapKind> {
    let f = mem.cstr(fmt)?.to_vec();
    let mut out = Vec::new();
    let mut ai = 0;
    let mut next = || {
        let v = args.get(ai).copied().unwrap_or(0);
        ai += 1;
        v
    };
    let mut i = 0;
    while i < f.len() {
        let c = f[i];
        i += 1;
        if c != b'%' {
            out.push(c);
            continue;
        }
        let mut sp = Spec::default();
        while let Some(&fl) = f.get(i) {
            match fl {
                b'-' => sp.left = true,
                b'+' => sp.plus = true,
                b' ' => sp.space = true,
                b'0' => sp.zero = true,
                b'#' => sp.alt = true,
                _ => break,
            }
            i += 1;
        }
        if f.get(i) == Some(&b'*') {
            i += 1;
            let w = next() as u32 as i32;
            if w < 0 {
                sp.left = true;
            }
            sp.width = (w.unsigned_abs() as usize).min(4096);
        } else {
            while let Some(d) = f.get(i).filter(|d| d.is_ascii_digit()) {
                sp.width = (sp.width * 10 + usize::from(d - b'0')).min(4096);
                i += 1;
            }
        }
        if f.get(i) == Some(&b'.') {
            i += 1;
            let mut p = 0usize;
            if f.get(i) == Some(&b'*') {
                i += 1;
                let v = next() as u32 as i32;
                sp.prec = if v < 0 {
                    None
                } else {
                    Some((v as usize).min(4096))
                };
            } else {
                while let Some(d) = f.get(i).filter(|d| d.is_ascii_digit()) {
                    p = (p * 10 + usize::from(d - b'0')).min(4096);
                    i += 1;
                }
                sp.prec = Some(p);
            }
        }
        let mut long = false;
        let mut half = 0;
        while let Some(&m) = f.get(i) {
            match m {
                b'l' | b'z' | b'j' | b't' | b'L' => long = true,
                b'h' => half += 1,
                _ => break,
            }
            i += 1;
        }
        let Some(&conv) = f.get(i) else { break };
        i += 1;
        match conv {
            b'%' => out.push(b'%'),
            b'd' | b'i' => {
                let raw = next();
                let v: i64 = if long {
                    raw as i64
                } else if half == 1 {
                    i64::from(raw as i16)
                } else if half >= 2 {
                    i64::from(raw as i8)
                } else {
                    i64::from(raw as u32 as i32)
                };
                let mut s = v.unsigned_abs().to_string();
                if let Some(p) = sp.prec {
                    if s.len() < p {
                        s = "0".repeat(p - s.len()) + &s;
                    }
                    if p == 0 && v == 0 {
                        s.clear();
                    }
                }
                let sign = if v < 0 {
                    "-"
                } else if sp.plus {
                    "+"
                } else if sp.space {
                    " "
                } else {
                    ""
                };
                let z = sp.prec.is_none();
                let body = format!("{sign}{s}");
                pad(&mut out, &body, &sp, z);
            }
            b'u' | b'x' | b'X' | b'o' => {
                let raw = next();
                let v: u64 = if long {
                    raw
                } else if half == 1 {
                    u64::from(raw as u16)
                } else if half >= 2 {
                    u64::from(raw as u8)
                } else {
                    u64::from(raw as u32)
                };
                let mut s = match conv {
                    b'u' => v.to_string(),
                    b'x' => format!("{v:x}"),
                    b'X' => format!("{v:X}"),
                    _ => format!("{v:o}"),
                };
                if let Some(p) = sp.prec {
                    if s.len() < p {
                        s = "0".repeat(p - s.len()) + &s;
                    }
                    if p == 0 && v == 0 {
                        s.clear();
                    }
                }
                if sp.alt && v != 0 {
                    match conv {
                        b'x' => s.insert_str(0, "0x"),
                        b'X' => s.insert_str(0, "0X"),
                        b'o' if !s.starts_with('0') => s.insert(0, '0'),
                        _ => {}
                    }
                }
                let z = sp.prec.is_none();
                pad(&mut out, &s, &sp, z);
            }
            b'c' => {
                let ch = next() as u8;
                let tmp = vec![ch];
                let body = String::from_utf8_lossy(&tmp).into_owned();
                pad(&mut out, &body, &sp, false);
            }
            b's' => {
                let p = next();
                let bytes: Vec<u8> = if p == 0 {
                    b"(null)".to_vec()
                } else {
                    mem.cstr(p)?.to_vec()
                };
                let bytes = match sp.prec {
                    Some(n) if n < bytes.len() => bytes[..n].to_vec(),
                    _ => bytes,
                };
                let body = String::from_utf8_lossy(&bytes).into_owned();
                pad(&mut out, &body, &sp, false);
            }
            b'p' => {
                let v = next();
                pad(&mut out, &format!("{v:#x}"), &sp, false);
            }
            b'f' | b'F' | b'e' | b'E' | b'g' | b'G' => {
                let v = f64::from_bits(next());
                let s = float_str(v, conv, &sp);
                pad(&mut out, &s, &sp, v.is_finite());
            }
            other => {
                out.push(b'%');
                out.push(other);
            }
        }
        if out.len() > 1 << 20 {
            break;
        }
    }
    Ok(out)
}
