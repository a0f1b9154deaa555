//! Implementations of the C library intrinsics (math, stdlib, stdio, string),
//! all operating on the instance's bounds-checked linear memory.

use super::exec::check;
use super::printf;
use crate::error::TrapKind;

/// Heap allocator state: the heap grows down from the top of memory; freed
/// blocks go to a first-fit free list. Block header: 8 bytes holding the size.
#[derive(Debug, Clone)]
pub(crate) struct Heap {
    /// Lowest heap address in use (the memory stack must stay below it).
    pub low: u32,
    /// Free blocks (address of header, total size).
    pub free: Vec<(u32, u32)>,
}

/// What an intrinsic may touch.
pub(crate) struct IntrCtx<'a> {
    pub mem: &'a mut Vec<u8>,
    pub heap: &'a mut Heap,
    pub out: &'a mut String,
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

/// Reads a NUL-terminated string starting at `addr` (bounded by memory).
pub(crate) fn cstr(mem: &[u8], addr: u64) -> Result<&[u8], TrapKind> {
    let start = check(mem.len(), addr, 1)?;
    let rest = &mem[start..];
    match rest.iter().position(|&b| b == 0) {
        Some(n) => Ok(&rest[..n]),
        None => Err(TrapKind::OutOfBounds {
            address: addr as i64,
            size: rest.len() as u32 + 1,
        }),
    }
}

fn range(mem: &[u8], addr: u64, n: u64) -> Result<usize, TrapKind> {
    let n32 = u32::try_from(n).map_err(|_| TrapKind::OutOfBounds {
        address: addr as i64,
        size: u32::MAX,
    })?;
    if n32 == 0 {
        return Ok(0);
    }
    check(mem.len(), addr, n32)
}

/// Appends text to the output buffer, respecting the output limit.
pub(crate) fn emit(ctx: &mut IntrCtx<'_>, s: &str) {
    let room = ctx.max_output.saturating_sub(ctx.out.len());
    if s.len() <= room {
        ctx.out.push_str(s);
    } else {
        let mut cut = room;
        while cut > 0 && !s.is_char_boundary(cut) {
            cut -= 1;
        }
        ctx.out.push_str(&s[..cut]);
    }
}

fn malloc(ctx: &mut IntrCtx<'_>, size: u64) -> u64 {
    let Some(total) = size
        .checked_add(15)
        .map(|s| (s & !7) + 8)
        .and_then(|t| u32::try_from(t).ok())
    else {
        return 0;
    };
    if let Some(k) = ctx.heap.free.iter().position(|&(_, s)| s >= total) {
        let (a, s) = ctx.heap.free.remove(k);
        if let Some(h) = ctx.mem.get_mut(a as usize..a as usize + 4) {
            h.copy_from_slice(&s.to_le_bytes());
        }
        return u64::from(a) + 8;
    }
    let Some(a) = ctx.heap.low.checked_sub(total) else {
        return 0;
    };
    if a < ctx.sp.saturating_add(256) {
        return 0;
    }
    ctx.heap.low = a;
    if let Some(h) = ctx.mem.get_mut(a as usize..a as usize + 4) {
        h.copy_from_slice(&total.to_le_bytes());
    }
    u64::from(a) + 8
}

/// Validates a pointer returned by `malloc`: the address of its block header
/// and the block's total size.
fn heap_block(ctx: &IntrCtx<'_>, p: u64) -> Result<(u32, u32), TrapKind> {
    let h = p.wrapping_sub(8);
    if !p.is_multiple_of(8) || h < u64::from(ctx.heap.low) || h >= ctx.mem.len() as u64 {
        return Err(TrapKind::InvalidFree { address: p });
    }
    if ctx.heap.free.iter().any(|&(a, _)| u64::from(a) == h) {
        return Err(TrapKind::DoubleFree { address: p });
    }
    let i = check(ctx.mem.len(), h, 4)?;
    let mut b = [0u8; 4];
    b.copy_from_slice(&ctx.mem[i..i + 4]);
    Ok((h as u32, u32::from_le_bytes(b)))
}

fn free(ctx: &mut IntrCtx<'_>, p: u64) -> Result<(), TrapKind> {
    if p == 0 {
        return Ok(());
    }
    let (h, size) = heap_block(ctx, p)?;
    ctx.heap.free.push((h, size));
    Ok(())
}

/// `realloc`: keeps the block when it is big enough, else moves the contents
/// to a new block. `realloc(0, n)` is `malloc(n)`; `realloc(p, 0)` frees `p`
/// and returns null. On failure the old block is left untouched.
fn realloc(ctx: &mut IntrCtx<'_>, p: u64, n: u64) -> Result<u64, TrapKind> {
    if p == 0 {
        return Ok(malloc(ctx, n));
    }
    if n == 0 {
        free(ctx, p)?;
        return Ok(0);
    }
    let (_, total) = heap_block(ctx, p)?;
    let usable = u64::from(total.saturating_sub(8));
    if n <= usable {
        return Ok(p);
    }
    let q = malloc(ctx, n);
    if q == 0 {
        return Ok(0);
    }
    let si = range(ctx.mem, p, usable)?;
    let di = range(ctx.mem, q, usable)?;
    ctx.mem.copy_within(si..si + usable as usize, di);
    free(ctx, p)?;
    Ok(q)
}

/// Calls intrinsic `id` with raw argument registers; returns the raw result.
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
            let s = printf::format(ctx.mem, arg(0), &a[1.min(a.len())..])?;
            let n = s.len();
            emit(ctx, &String::from_utf8_lossy(&s));
            n as u64 & 0xffff_ffff
        }
        32 => {
            let s = printf::format(ctx.mem, arg(1), &a[2.min(a.len())..])?;
            let i = range(ctx.mem, arg(0), s.len() as u64 + 1)?;
            ctx.mem[i..i + s.len()].copy_from_slice(&s);
            ctx.mem[i + s.len()] = 0;
            s.len() as u64 & 0xffff_ffff
        }
        33 => {
            let s = String::from_utf8_lossy(cstr(ctx.mem, arg(0))?).into_owned();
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
        35 => cstr(ctx.mem, arg(0))?.len() as u64,
        36 | 37 => {
            let x = cstr(ctx.mem, arg(0))?;
            let y = cstr(ctx.mem, arg(1))?;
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
            let s = cstr(ctx.mem, arg(1))?.to_vec();
            let i = range(ctx.mem, arg(0), s.len() as u64 + 1)?;
            ctx.mem[i..i + s.len()].copy_from_slice(&s);
            ctx.mem[i + s.len()] = 0;
            arg(0)
        }
        39 => {
            let n = arg(2);
            let s = cstr(ctx.mem, arg(1))?.to_vec();
            let i = range(ctx.mem, arg(0), n)?;
            for k in 0..n as usize {
                ctx.mem[i + k] = s.get(k).copied().unwrap_or(0);
            }
            arg(0)
        }
        40 => {
            let dl = cstr(ctx.mem, arg(0))?.len() as u64;
            let s = cstr(ctx.mem, arg(1))?.to_vec();
            let i = range(ctx.mem, arg(0).wrapping_add(dl), s.len() as u64 + 1)?;
            ctx.mem[i..i + s.len()].copy_from_slice(&s);
            ctx.mem[i + s.len()] = 0;
            arg(0)
        }
        41 => {
            let i = range(ctx.mem, arg(0), arg(2))?;
            ctx.mem[i..i + arg(2) as usize].fill(arg(1) as u8);
            arg(0)
        }
        42 | 43 => {
            let n = arg(2);
            let di = range(ctx.mem, arg(0), n)?;
            let si = range(ctx.mem, arg(1), n)?;
            ctx.mem.copy_within(si..si + n as usize, di);
            arg(0)
        }
        44 => {
            let n = arg(2);
            let x = range(ctx.mem, arg(0), n)?;
            let y = range(ctx.mem, arg(1), n)?;
            match ctx.mem[x..x + n as usize].cmp(&ctx.mem[y..y + n as usize]) {
                std::cmp::Ordering::Less => u64::from(u32::MAX),
                std::cmp::Ordering::Equal => 0,
                std::cmp::Ordering::Greater => 1,
            }
        }
        45 => malloc(ctx, arg(0)),
        46 => {
            let Some(n) = arg(0).checked_mul(arg(1)) else {
                return Ok(0);
            };
            let p = malloc(ctx, n);
            if p != 0 {
                let i = range(ctx.mem, p, n)?;
                ctx.mem[i..i + n as usize].fill(0);
            }
            p
        }
        47 => {
            free(ctx, arg(0))?;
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
        50 => realloc(ctx, arg(0), arg(1))?,
        51 => {
            let s = cstr(ctx.mem, arg(0))?;
            let c = arg(1) as u8;
            match s.iter().position(|&b| b == c) {
                Some(k) => arg(0) + k as u64,
                None if c == 0 => arg(0) + s.len() as u64,
                None => 0,
            }
        }
        _ => return Err(TrapKind::Other(format!("unknown intrinsic {id}"))),
    })
}
