//! Compile-time evaluation with exact C semantics: normalisation of integer bit
//! patterns to their type, conversions and binary operators on constants.

use crate::front::typed::TBin;
use crate::front::types::Type;

/// Normalises an integer bit pattern to type `t` (sign- or zero-extended to 64 bits).
pub fn norm(t: &Type, v: u64) -> u64 {
    match t {
        Type::Bool => u64::from(v != 0),
        Type::I8 => v as i8 as i64 as u64,
        Type::U8 => u64::from(v as u8),
        Type::I16 => v as i16 as i64 as u64,
        Type::U16 => u64::from(v as u16),
        Type::I32 => v as i32 as i64 as u64,
        Type::U32 => u64::from(v as u32),
        _ => v,
    }
}

fn as_f64(t: &Type, v: u64) -> f64 {
    match t {
        Type::F32 | Type::F64 => f64::from_bits(v),
        t if t.is_signed() => v as i64 as f64,
        _ => v as f64,
    }
}

/// Converts constant `v` of type `from` to type `to`. Floats are held as f64 bits.
pub fn cast(from: &Type, to: &Type, v: u64) -> u64 {
    if from.is_float() {
        let f = f64::from_bits(v);
        return match to {
            Type::F32 => f64::from(f as f32).to_bits(),
            Type::F64 => v,
            Type::Bool => u64::from(f != 0.0),
            t if t.is_signed() => norm(t, f as i64 as u64),
            Type::U64 | Type::Ptr(_) => f as u64,
            t => norm(t, f as i64 as u64),
        };
    }
    match to {
        Type::F32 => {
            let f = if from.is_signed() {
                v as i64 as f32
            } else {
                v as f32
            };
            f64::from(f).to_bits()
        }
        Type::F64 => as_f64(from, v).to_bits(),
        t => norm(t, v),
    }
}

/// Folds `a op b` in type `t` (comparisons yield int 0/1). `None` if it must trap at run time.
pub fn binary(op: TBin, t: &Type, a: u64, b: u64) -> Option<u64> {
    if t.is_float() {
        let (x, y) = (f64::from_bits(a), f64::from_bits(b));
        if *t == Type::F32 {
            let (x, y) = (x as f32, y as f32);
            let r = match op {
                TBin::Add => x + y,
                TBin::Sub => x - y,
                TBin::Mul => x * y,
                TBin::Div => x / y,
                _ => return Some(u64::from(cmp_f(op, f64::from(x), f64::from(y))?)),
            };
            return Some(f64::from(r).to_bits());
        }
        let r = match op {
            TBin::Add => x + y,
            TBin::Sub => x - y,
            TBin::Mul => x * y,
            TBin::Div => x / y,
            _ => return Some(u64::from(cmp_f(op, x, y)?)),
        };
        return Some(r.to_bits());
    }
    let wide = matches!(t, Type::I64 | Type::U64 | Type::Ptr(_));
    let signed = t.is_signed();
    let bits = if wide { 64 } else { 32 };
    let r = match op {
        TBin::Add => a.wrapping_add(b),
        TBin::Sub => a.wrapping_sub(b),
        TBin::Mul => a.wrapping_mul(b),
        TBin::Div | TBin::Rem => {
            if b == 0 {
                return None;
            }
            if signed {
                let (x, y) = (a as i64, b as i64);
                let min = if wide { i64::MIN } else { i64::from(i32::MIN) };
                if x == min && y == -1 {
                    return None;
                }
                (if op == TBin::Div {
                    x.wrapping_div(y)
                } else {
                    x.wrapping_rem(y)
                }) as u64
            } else if op == TBin::Div {
                a / b
            } else {
                a % b
            }
        }
        TBin::Shl => a.wrapping_shl((b % bits) as u32),
        TBin::Shr => {
            let s = (b % bits) as u32;
            if signed {
                ((a as i64) >> s) as u64
            } else {
                a >> s
            }
        }
        TBin::And => a & b,
        TBin::Or => a | b,
        TBin::Xor => a ^ b,
        _ => {
            let r = if signed {
                let (x, y) = (a as i64, b as i64);
                match op {
                    TBin::Eq => x == y,
                    TBin::Ne => x != y,
                    TBin::Lt => x < y,
                    TBin::Le => x <= y,
                    TBin::Gt => x > y,
                    _ => x >= y,
                }
            } else {
                match op {
                    TBin::Eq => a == b,
                    TBin::Ne => a != b,
                    TBin::Lt => a < b,
                    TBin::Le => a <= b,
                    TBin::Gt => a > b,
                    _ => a >= b,
                }
            };
            return Some(u64::from(r));
        }
    };
    Some(norm(t, r))
}

fn cmp_f(op: TBin, x: f64, y: f64) -> Option<bool> {
    Some(match op {
        TBin::Eq => x == y,
        TBin::Ne => x != y,
        TBin::Lt => x < y,
        TBin::Le => x <= y,
        TBin::Gt => x > y,
        TBin::Ge => x >= y,
        _ => return None,
    })
}

/// Whether constant `v` of type `t` is zero.
pub fn is_zero(t: &Type, v: u64) -> bool {
    if t.is_float() {
        f64::from_bits(v) == 0.0
    } else {
        v == 0
    }
}
