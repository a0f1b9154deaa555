//! Implementations of the C library intrinsics (math, stdlib, stdio, string),
//! all operating on the instance's bounds-checked linear memory.

use super::memory::{Heap, Space};
use super::printf;
use crate::error::TrapKind;

/// What an intrinsic may touch.
pub(crate) struct IntrCtx<'a> {
    pub mem: &'a mut Vec<u8>,
    pub heap: &'a mut Heap,
    pub out: &'a mut super::exec::Outputs,
    pub max_output: usize,
    pub sp: u32,
    pub rand: &'a mut u32,
}

fn d(v: u64) -> f64 {
    f64::from_bits(v)
}
fn f(v: u64) -> f32 {
    f32::from_bits(v as u32)
}
fn rd(v: f64) -> u64 {
    v.to_bits()
}
fn rf(v: f32) -> u64 {
    u64::from(v.to_bits())
}

/// Appends text to the output buffer, respecting the output limit.
pub(crate) fn emit(ctx: &mut IntrCtx<'_>, s: &str) {
    push_bounded(&mut ctx.out.out, ctx.max_output, s);
}

/// Appends text to the `stderr` buffer, respecting the output limit.
pub(crate) fn emit_error(ctx: &mut IntrCtx<'_>, s: &str) {
    push_bounded(&mut ctx.out.err, ctx.max_output, s);
}

fn push_bounded(out: &mut String, max: usize, s: &str) {
    let room = max.saturating_sub(out.len());
    if s.len() <= room {
        out.push_str(s);
    } else {
        let mut cut = room;
        while cut > 0 && !s.is_char_boundary(cut) {
            cut -= 1;
        }
        out.push_str(&s[..cut]);
    }
}

impl IntrCtx<'_> {
    pub(super) fn space(&self) -> Space<'_> {
        Space {
            mem: self.mem,
            heap: self.heap,
            sp: self.sp,
        }
    }
    pub(super) fn range(&self, addr: u64, n: u64) -> Result<usize, TrapKind> {
        self.heap.check_range(self.mem.len(), self.sp, addr, n)
    }
    pub(super) fn cstr(&self, addr: u64) -> Result<&[u8], TrapKind> {
        self.space().cstr(addr)
    }
    /// The variable-argument slots at `ap` (see `stdarg.h`) that format `fmt` can consume: at
    /// most one per `%` or `*` in it, stopping at the first slot that is not addressable.
    pub(super) fn va_slots(&self, fmt: u64, ap: u64) -> Result<Vec<u64>, TrapKind> {
        let wanted = self
            .cstr(fmt)?
            .iter()
            .filter(|&&c| c == b'%' || c == b'*')
            .count() as u64;
        let mut out = Vec::new();
        for k in 0..wanted {
            let Ok(i) = self.range(ap.wrapping_add(8 * k), 8) else {
                break;
            };
            let mut b = [0u8; 8];
            b.copy_from_slice(&self.mem[i..i + 8]);
            out.push(u64::from_le_bytes(b));
        }
        Ok(out)
    }
}

/// Calls intrinsic `id` with raw argument registers; returns the raw result.
/// The intrinsic number of `malloc` (`front::intrinsic_sigs`' order).
pub(crate) const MALLOC: u16 = 45;
/// The intrinsic number of `free`.
pub(crate) const FREE: u16 = 47;

pub(crate) fn call(id: u16, a: &[u64], ctx: &mut IntrCtx<'_>) -> Result<u64, TrapKind> {
    let arg = |k: usize| a.get(k).copied().unwrap_or(0);
    Ok(match id {
        0 => rd(libm::sin(d(arg(0)))),
        1 => rd(libm::cos(d(arg(0)))),
        2 => rd(libm::tan(d(arg(0)))),
        3 => rd(libm::asin(d(arg(0)))),
        4 => rd(libm::acos(d(arg(0)))),
        5 => rd(libm::atan(d(arg(0)))),
        6 => rd(libm::atan2(d(arg(0)), d(arg(1)))),
        7 => rd(libm::sinh(d(arg(0)))),
        8 => rd(libm::cosh(d(arg(0)))),
        9 => rd(libm::tanh(d(arg(0)))),
        10 => rd(libm::sqrt(d(arg(0)))),
        11 => rd(libm::pow(d(arg(0)), d(arg(1)))),
        12 => rd(libm::exp(d(arg(0)))),
        13 => rd(libm::log(d(arg(0)))),
        14 => rd(libm::log10(d(arg(0)))),
        15 => rd(libm::floor(d(arg(0)))),
        16 => rd(libm::ceil(d(arg(0)))),
        17 => rd(libm::fabs(d(arg(0)))),
        18 => rd(libm::fmod(d(arg(0)), d(arg(1)))),
        19 => rf(libm::sinf(f(arg(0)))),
        20 => rf(libm::cosf(f(arg(0)))),
        21 => rf(libm::tanf(f(arg(0)))),
        22 => rf(libm::sqrtf(f(arg(0)))),
        23 => rf(libm::fabsf(f(arg(0)))),
        24 => rf(libm::floorf(f(arg(0)))),
        25 => rf(libm::ceilf(f(arg(0)))),
        26 => rf(libm::powf(f(arg(0)), f(arg(1)))),
        27 => rf(libm::atan2f(f(arg(0)), f(arg(1)))),
        28 => rf(libm::fmodf(f(arg(0)), f(arg(1)))),
        29 => u64::from((arg(0) as u32 as i32).wrapping_abs() as u32),
        30 => (arg(0) as i64).wrapping_abs() as u64,
        31 => {
            let s = printf::format(&ctx.space(), arg(0), &a[1.min(a.len())..])?;
            let n = s.len();
            emit(ctx, &String::from_utf8_lossy(&s));
            n as u64 & 0xffff_ffff
        }
        32 => {
            let s = printf::format(&ctx.space(), arg(1), &a[2.min(a.len())..])?;
            let i = ctx.range(arg(0), s.len() as u64 + 1)?;
            ctx.mem[i..i + s.len()].copy_from_slice(&s);
            ctx.mem[i + s.len()] = 0;
            s.len() as u64 & 0xffff_ffff
        }
        33 => {
            let s = String::from_utf8_lossy(ctx.cstr(arg(0))?).into_owned();
            emit(ctx, &s);
            emit(ctx, "\n");
            0
        }
        34 => {
            let c = arg(0) as u8;
            let s = String::from_utf8_lossy(&[c]).into_owned();
            emit(ctx, &s);
            u64::from(c)
        }
        35 => ctx.cstr(arg(0))?.len() as u64,
        36 | 37 => {
            let x = ctx.cstr(arg(0))?;
            let y = ctx.cstr(arg(1))?;
            let (x, y) = if id == 37 {
                let n = arg(2) as usize;
                (&x[..x.len().min(n)], &y[..y.len().min(n)])
            } else {
                (x, y)
            };
            match x.cmp(y) {
                std::cmp::Ordering::Less => u64::from(u32::MAX),
                std::cmp::Ordering::Equal => 0,
                std::cmp::Ordering::Greater => 1,
            }
        }
        38 => {
            let s = ctx.cstr(arg(1))?.to_vec();
            let i = ctx.range(arg(0), s.len() as u64 + 1)?;
            ctx.mem[i..i + s.len()].copy_from_slice(&s);
            ctx.mem[i + s.len()] = 0;
            arg(0)
        }
        39 => {
            let n = arg(2);
            let s = ctx.cstr(arg(1))?.to_vec();
            let i = ctx.range(arg(0), n)?;
            for k in 0..n as usize {
                ctx.mem[i + k] = s.get(k).copied().unwrap_or(0);
            }
            arg(0)
        }
        40 => {
            let dl = ctx.cstr(arg(0))?.len() as u64;
            let s = ctx.cstr(arg(1))?.to_vec();
            let i = ctx.range(arg(0).wrapping_add(dl), s.len() as u64 + 1)?;
            ctx.mem[i..i + s.len()].copy_from_slice(&s);
            ctx.mem[i + s.len()] = 0;
            arg(0)
        }
        41 => {
            let i = ctx.range(arg(0), arg(2))?;
            ctx.mem[i..i + arg(2) as usize].fill(arg(1) as u8);
            arg(0)
        }
        42 | 43 => {
            let n = arg(2);
            let di = ctx.range(arg(0), n)?;
            let si = ctx.range(arg(1), n)?;
            ctx.mem.copy_within(si..si + n as usize, di);
            arg(0)
        }
        44 => {
            let n = arg(2);
            let x = ctx.range(arg(0), n)?;
            let y = ctx.range(arg(1), n)?;
            match ctx.mem[x..x + n as usize].cmp(&ctx.mem[y..y + n as usize]) {
                std::cmp::Ordering::Less => u64::from(u32::MAX),
                std::cmp::Ordering::Equal => 0,
                std::cmp::Ordering::Greater => 1,
            }
        }
        MALLOC => ctx.heap.malloc(ctx.mem, ctx.sp, arg(0)),
        46 => {
            let Some(n) = arg(0).checked_mul(arg(1)) else {
                return Ok(0);
            };
            let p = ctx.heap.malloc(ctx.mem, ctx.sp, n);
            if p != 0 {
                let i = ctx.range(p, n)?;
                ctx.mem[i..i + n as usize].fill(0);
            }
            p
        }
        FREE => {
            ctx.heap.free(ctx.mem, arg(0))?;
            0
        }
        48 => {
            *ctx.rand = ctx.rand.wrapping_mul(1_103_515_245).wrapping_add(12345);
            u64::from((*ctx.rand >> 16) & 0x7fff)
        }
        49 => {
            *ctx.rand = arg(0) as u32;
            0
        }
        50 => ctx.heap.realloc(ctx.mem, ctx.sp, arg(0), arg(1))?,
        51 => {
            let s = ctx.cstr(arg(0))?;
            let c = arg(1) as u8;
            match s.iter().position(|&b| b == c) {
                Some(k) => arg(0) + k as u64,
                None if c == 0 => arg(0) + s.len() as u64,
                None => 0,
            }
        }
        52 | 53 => {
            let (buf, fmt, ap) = if id == 52 {
                (None, arg(0), arg(1))
            } else {
                (Some(arg(0)), arg(1), arg(2))
            };
            let args = ctx.va_slots(fmt, ap)?;
            let s = printf::format(&ctx.space(), fmt, &args)?;
            match buf {
                None => emit(ctx, &String::from_utf8_lossy(&s)),
                Some(b) => {
                    let i = ctx.range(b, s.len() as u64 + 1)?;
                    ctx.mem[i..i + s.len()].copy_from_slice(&s);
                    ctx.mem[i + s.len()] = 0;
                }
            }
            s.len() as u64 & 0xffff_ffff
        }
        _ => return super::libc::call(id, a, ctx),
    })
}

#[cfg(test)]
mod tests {
    /// The named intrinsic numbers are the library table's.
    #[test]
    fn named_numbers_are_the_tables() {
        let id = |name| crate::front::intrinsic_sigs::lookup(name).map(|(id, _)| id);
        assert_eq!(id("malloc"), Some(super::MALLOC));
        assert_eq!(id("free"), Some(super::FREE));
    }
}
