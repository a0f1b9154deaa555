//! The executor: a tight `match` loop over the program's instruction vector.
//!
//! Registers of all active calls live in one flat `Vec<u64>`; each call sees a
//! window starting at its `base`. Fuel is charged per basic block when control
//! enters it: at taken and not-taken branches and at calls (from the program's
//! per-leader fuel table), and by a `Fuel` instruction only where a block falls
//! through into a leader, so the executed instruction count is exact and
//! deterministic while metering costs one compare per block. The current
//! function is not tracked: a fault's function is derived from its pc.

use super::intrinsics::{self, IntrCtx};
use super::ir::{BranchFuel, Cmp, FPREG, Instr, R};
use super::memory::Heap;
use crate::error::TrapKind;
use crate::front::check::NULL_GUARD;
use crate::program::Program;
use crate::{Host, Value};

/// One suspended caller.
#[derive(Debug, Clone, Copy)]
pub(crate) struct CallFrame {
    ret_pc: u32,
    base: u32,
    fp: u32,
}

/// Where a `longjmp` returns to: the activation that called `setjmp` (its depth in the call
/// stack, registers, frame and stack pointers) and the instruction after the `setjmp`. The
/// `jmp_buf` holds only `(generation << 32) | index` into [`Machine::jumps`] and the activation's
/// frame pointer, so a forged or stale buffer can name no state the VM did not save.
#[derive(Debug, Clone, Copy)]
pub(crate) struct JumpPoint {
    /// `frames.len()` while the activation runs.
    pub(crate) depth: u32,
    pub(crate) pc: u32,
    pub(crate) base: u32,
    pub(crate) fp: u32,
    pub(crate) sp: u32,
    /// The register `setjmp`'s result goes to.
    pub(crate) dst: R,
    pub(crate) generation: u32,
}

/// The most jump points alive at once (each activation may keep several `jmp_buf`s).
const MAX_JUMP_POINTS: usize = 4096;

/// Mutable machine state owned by an instance.
#[derive(Debug)]
pub(crate) struct Machine {
    pub mem: Vec<u8>,
    pub regs: Vec<u64>,
    pub frames: Vec<CallFrame>,
    /// Live `setjmp` points, by non-decreasing depth: those of an activation are dropped when it
    /// returns or is unwound by a `longjmp`.
    pub jumps: Vec<JumpPoint>,
    /// The generation of the last jump point made. It runs on across calls, so a `jmp_buf` kept
    /// in a global from an earlier call names no point of a later one.
    pub jump_generation: u32,
    pub stack_base: u32,
    pub heap: Heap,
    pub output: Outputs,
    pub max_output: usize,
    pub rand: u32,
}

/// The text a program wrote: to `stdout` (and by `printf`, `puts`, `putchar`) and to `stderr`.
#[derive(Debug, Default)]
pub struct Outputs {
    pub out: String,
    pub err: String,
}

/// Where execution stopped with a trap.
#[derive(Debug)]
pub(crate) struct Fault {
    pub kind: TrapKind,
    pub pc: u32,
    pub func: u32,
}

#[inline(always)]
fn cmp_i32(c: Cmp, a: u64, b: u64) -> bool {
    let (x, y) = (a as u32, b as u32);
    match c {
        Cmp::Eq => x == y,
        Cmp::Ne => x != y,
        Cmp::LtS => (x as i32) < (y as i32),
        Cmp::LeS => (x as i32) <= (y as i32),
        Cmp::GtS => (x as i32) > (y as i32),
        Cmp::GeS => (x as i32) >= (y as i32),
        Cmp::LtU => x < y,
        Cmp::LeU => x <= y,
        Cmp::GtU => x > y,
        Cmp::GeU => x >= y,
    }
}

#[inline(always)]
fn cmp_i64(c: Cmp, x: u64, y: u64) -> bool {
    match c {
        Cmp::Eq => x == y,
        Cmp::Ne => x != y,
        Cmp::LtS => (x as i64) < (y as i64),
        Cmp::LeS => (x as i64) <= (y as i64),
        Cmp::GtS => (x as i64) > (y as i64),
        Cmp::GeS => (x as i64) >= (y as i64),
        Cmp::LtU => x < y,
        Cmp::LeU => x <= y,
        Cmp::GtU => x > y,
        Cmp::GeU => x >= y,
    }
}

#[inline(always)]
fn cmp_f(c: Cmp, x: f64, y: f64) -> bool {
    match c {
        Cmp::Eq => x == y,
        Cmp::Ne => x != y,
        Cmp::LtS | Cmp::LtU => x < y,
        Cmp::LeS | Cmp::LeU => x <= y,
        Cmp::GtS | Cmp::GtU => x > y,
        Cmp::GeS | Cmp::GeU => x >= y,
    }
}

#[inline(always)]
fn f32b(v: u64) -> f32 {
    f32::from_bits(v as u32)
}
#[inline(always)]
fn bf32(v: f32) -> u64 {
    u64::from(v.to_bits())
}
#[inline(always)]
fn w32(v: u32) -> u64 {
    u64::from(v)
}

/// The function whose code contains `pc` (functions are laid out in order of their entries).
pub(crate) fn func_at(prog: &Program, pc: u32) -> u32 {
    prog.funcs
        .partition_point(|f| f.entry <= pc)
        .saturating_sub(1) as u32
}

/// Builds the fault for a trap at `pc` (kept out of the dispatch loop).
#[cold]
#[inline(never)]
fn fault_at(prog: &Program, kind: TrapKind, pc: u32) -> Fault {
    Fault {
        kind,
        pc,
        func: func_at(prog, pc),
    }
}

/// Pushes the caller's frame and reserves the callee's registers and memory frame; returns the
/// callee's entry and new stack pointer. Kept out of the dispatch loop (inlining it makes
/// fib ~17% cheaper but every other kernel 3-5% dearer through register pressure).
#[inline(never)]
#[allow(clippy::too_many_arguments)]
fn enter_call(
    prog: &Program,
    frames: &mut Vec<CallFrame>,
    regs: &mut Vec<u64>,
    heap_low: u32,
    max_depth: u32,
    target: u32,
    nb: usize,
    frame: CallFrame,
    sp: u32,
) -> Result<(u32, u32), TrapKind> {
    let Some(fi) = prog.funcs.get(target as usize) else {
        return Err(TrapKind::BadFunctionPointer);
    };
    if frames.len() + 1 >= max_depth as usize {
        return Err(TrapKind::CallDepth { limit: max_depth });
    }
    let need = nb + WIN;
    if regs.len() < need {
        regs.resize(need, 0);
    }
    let nsp = match sp.checked_add(fi.frame_size) {
        Some(s) if s <= heap_low => s,
        _ => return Err(TrapKind::MemoryExhausted),
    };
    frames.push(frame);
    Ok((fi.entry, nsp))
}

/// Drops the jump points of the activations at depth `from` and deeper (returned or unwound).
#[cold]
pub(crate) fn drop_jump_points(jumps: &mut Vec<JumpPoint>, from: usize) {
    while jumps.last().is_some_and(|p| p.depth as usize >= from) {
        jumps.pop();
    }
}

/// The little-endian `u64` at `mem[at..at + 8]` (the range checked by the caller).
fn read_u64(mem: &[u8], at: usize) -> u64 {
    let mut b = [0u8; 8];
    if let Some(s) = mem.get(at..at + 8) {
        b.copy_from_slice(s);
    }
    u64::from_le_bytes(b)
}

/// Saves `point` as the target of the `jmp_buf` at `env` (`setjmp`): a buffer set again by
/// the same activation keeps its slot, else a new slot of a new generation is taken. The
/// buffer receives the token and the activation's frame pointer. For the compiled tier: the
/// interpreter's `SetJmp` and `LongJmp` arms keep the same logic inline, since calling these
/// from the dispatch loop cost fib 3.7 % more instructions (cachegrind).
#[cold]
#[inline(never)]
pub(crate) fn set_jump(
    jumps: &mut Vec<JumpPoint>,
    generation: &mut u32,
    mem: &mut [u8],
    heap: &Heap,
    env: u64,
    mut point: JumpPoint,
) -> Result<(), TrapKind> {
    let at = heap.check_range(mem.len(), point.sp, env, 16)?;
    let token = read_u64(mem, at);
    let slot = (token as u32) as usize;
    let again = jumps.get(slot).is_some_and(|p| {
        p.generation == (token >> 32) as u32 && p.depth == point.depth && p.fp == point.fp
    });
    let slot = if again {
        point.generation = jumps[slot].generation;
        jumps[slot] = point;
        slot
    } else {
        if jumps.len() >= MAX_JUMP_POINTS {
            return Err(TrapKind::JumpPoints {
                limit: MAX_JUMP_POINTS,
            });
        }
        *generation = generation.wrapping_add(1);
        point.generation = *generation;
        jumps.push(point);
        jumps.len() - 1
    };
    let token = (u64::from(point.generation) << 32) | slot as u64;
    mem[at..at + 8].copy_from_slice(&token.to_le_bytes());
    mem[at + 8..at + 16].copy_from_slice(&u64::from(point.fp).to_le_bytes());
    Ok(())
}

/// The live jump point the `jmp_buf` at `env` names (`longjmp`), or why there is none.
#[cold]
#[inline(never)]
pub(crate) fn find_jump(
    jumps: &[JumpPoint],
    mem: &[u8],
    heap: &Heap,
    sp: u32,
    env: u64,
) -> Result<JumpPoint, TrapKind> {
    let at = heap.check_range(mem.len(), sp, env, 16)?;
    let (token, frame) = (read_u64(mem, at), read_u64(mem, at + 8));
    jumps
        .get((token as u32) as usize)
        .filter(|p| p.generation == (token >> 32) as u32 && u64::from(p.fp) == frame)
        .copied()
        .ok_or(TrapKind::LongJmpTarget)
}

/// Calls host import `i` with the arguments in `w[b..]`. The usual few arguments are decoded into
/// an array of their own count on the stack (no allocation, nothing else initialised); more go
/// in a vector.
#[inline(never)]
pub(crate) fn call_import(
    prog: &Program,
    host: &mut dyn Host,
    w: &[u64],
    i: u32,
    b: R,
) -> Result<u64, TrapKind> {
    call_import_inline(prog, host, w, i, b)
}

/// [`call_import`], inlined into the compiled tier's helper (one call level less per host call).
#[inline(always)]
pub(crate) fn call_import_inline(
    prog: &Program,
    host: &mut dyn Host,
    w: &[u64],
    i: u32,
    b: R,
) -> Result<u64, TrapKind> {
    let Some((ps, ret)) = prog.import_sigs.get(i as usize) else {
        return Err(TrapKind::Other("bad import".into()));
    };
    let at = |k: usize| w.get(b as usize + k).copied().unwrap_or(0);
    let n = i as usize;
    let r = match ps.as_slice() {
        [] => host.call(n, &[]),
        [p] => host.call(n, &[p.decode(at(0))]),
        [p, q] => host.call(n, &[p.decode(at(0)), q.decode(at(1))]),
        [p, q, r] => host.call(n, &[p.decode(at(0)), q.decode(at(1)), r.decode(at(2))]),
        [p, q, r, s] => host.call(
            n,
            &[
                p.decode(at(0)),
                q.decode(at(1)),
                r.decode(at(2)),
                s.decode(at(3)),
            ],
        ),
        _ => {
            let args: Vec<Value> = ps
                .iter()
                .enumerate()
                .map(|(k, p)| p.decode(at(k)))
                .collect();
            host.call(n, &args)
        }
    };
    match r {
        Ok(ref v) => Ok(ret.encode(v)),
        Err(e) => Err(TrapKind::Host(e.0)),
    }
}

/// Registers one call can name: a register operand is a `u16`, so indexing a window of this
/// many slots can never go out of bounds (the optimiser drops the check; no `unsafe`).
const WIN: usize = 1 << 16;

impl Machine {
    /// Runs function `func` (arguments already in registers `0..`) until it returns.
    /// `fuel` is decremented; returns the raw result bits. A budget of `u64::MAX` runs the
    /// unmetered instantiation of the dispatch loop (no fuel is charged or counted).
    pub(crate) fn run(
        &mut self,
        prog: &Program,
        host: &mut dyn Host,
        func: u32,
        fuel: &mut u64,
        max_depth: u32,
    ) -> Result<u64, Fault> {
        if *fuel == u64::MAX {
            self.exec::<false>(prog, host, func, fuel, max_depth)
        } else {
            self.exec::<true>(prog, host, func, fuel, max_depth)
        }
    }

    fn exec<const METER: bool>(
        &mut self,
        prog: &Program,
        host: &mut dyn Host,
        func: u32,
        fuel: &mut u64,
        max_depth: u32,
    ) -> Result<u64, Fault> {
        // The budget lives in a local while the loop runs so that it stays in a register.
        let mut left = *fuel;
        let r = self.exec_inner::<METER>(prog, host, func, &mut left, max_depth);
        *fuel = left;
        r
    }

    #[inline(always)]
    fn exec_inner<const METER: bool>(
        &mut self,
        prog: &Program,
        host: &mut dyn Host,
        func: u32,
        fuel: &mut u64,
        max_depth: u32,
    ) -> Result<u64, Fault> {
        let code = &prog.code[..];
        // Same length as `code`, so one length serves both bounds checks.
        let Some(fuel_at) = prog.fuel.get(..code.len()) else {
            return Err(Fault {
                kind: TrapKind::Other("fuel table".into()),
                pc: 0,
                func,
            });
        };
        let Some(fi) = prog.funcs.get(func as usize) else {
            return Err(Fault {
                kind: TrapKind::UnknownFunction(String::new()),
                pc: 0,
                func,
            });
        };
        let mut pc = fi.entry as usize;
        let mut base: usize = 0;
        let mut fp: u32 = self.stack_base;
        let mut sp: u32 = match self.stack_base.checked_add(fi.frame_size) {
            Some(s) if s <= self.heap.low => s,
            _ => {
                return Err(Fault {
                    kind: TrapKind::MemoryExhausted,
                    pc: pc as u32,
                    func,
                });
            }
        };
        if self.regs.len() < WIN {
            self.regs.resize(WIN, 0);
        }
        self.frames.clear();
        self.jumps.clear();
        let regs = &mut self.regs;
        let mem = &mut self.mem;
        let mut w: &mut [u64; WIN] = match (&mut regs[..WIN]).try_into() {
            Ok(w) => w,
            Err(_) => {
                return Err(Fault {
                    kind: TrapKind::Other("register file".into()),
                    pc: pc as u32,
                    func,
                });
            }
        };
        macro_rules! r {
            ($x:expr) => {
                w[$x as usize]
            };
        }
        macro_rules! fault {
            ($k:expr) => {
                return Err(fault_at(prog, $k, (pc - 1) as u32))
            };
        }
        // Charges the block whose leader is at `pc` (control has just been transferred there).
        // Charges `$n` for the block control has just entered at `pc`; `u16::MAX` means the
        // block's cost is in the fuel table.
        macro_rules! charge_n {
            ($n:expr) => {
                if METER {
                    let n: u16 = $n;
                    let n = if n == u16::MAX {
                        u64::from(fuel_at.get(pc).copied().unwrap_or(0))
                    } else {
                        u64::from(n)
                    };
                    if *fuel < n {
                        *fuel = 0;
                        return Err(fault_at(
                            prog,
                            TrapKind::InstructionBudget { limit: 0 },
                            pc as u32,
                        ));
                    }
                    *fuel -= n;
                }
            };
        }
        macro_rules! charge {
            () => {
                if METER {
                    let n = u64::from(fuel_at.get(pc).copied().unwrap_or(0));
                    if *fuel < n {
                        *fuel = 0;
                        return Err(fault_at(
                            prog,
                            TrapKind::InstructionBudget { limit: 0 },
                            pc as u32,
                        ));
                    }
                    *fuel -= n;
                }
            };
        }
        // Re-derives the register window after `base` changed.
        macro_rules! window {
            () => {
                w = match regs
                    .get_mut(base..base + WIN)
                    .map(<&mut [u64; WIN]>::try_from)
                {
                    Some(Ok(w)) => w,
                    _ => fault!(TrapKind::Other("register file".into())),
                }
            };
        }
        macro_rules! ea {
            ($a:expr, $off:expr) => {{
                let a: R = $a;
                // One compare on the common path: both sentinels sit above every register.
                let b = if a < FPREG {
                    r!(a)
                } else if a == FPREG {
                    u64::from(fp)
                } else {
                    0u64
                };
                b.wrapping_add($off as i64 as u64)
            }};
        }
        // Checks an aligned `$n`-byte access at `$e`: null, alignment, then one compare against
        // the stack pointer (below it: globals and live frames); above it the heap's shadow
        // decides (see `memory`). Yields the byte index.
        macro_rules! at {
            ($e:expr, $n:literal) => {{
                let e: u64 = $e;
                if e < u64::from(NULL_GUARD) {
                    fault!(TrapKind::NullPointer);
                }
                if !e.is_multiple_of($n) {
                    fault!(TrapKind::Misaligned {
                        address: e,
                        size: $n
                    });
                }
                if e >= u64::from(sp)
                    && let Err(k) = self.heap.check_high(mem.len(), e, $n)
                {
                    fault!(k);
                }
                e as usize
            }};
        }
        // A checked load (store) of `$n` bytes at effective address `$e`.
        macro_rules! load_at {
            ($d:expr, $e:expr, $n:literal, $conv:expr) => {{
                let i = at!($e, $n);
                let Some(bytes) = mem.get(i..i + $n) else {
                    fault!(TrapKind::OutOfBounds {
                        address: i as i64,
                        size: $n
                    })
                };
                let mut buf = [0u8; $n];
                buf.copy_from_slice(bytes);
                r!($d) = $conv(buf);
            }};
        }
        macro_rules! store_at {
            ($v:expr, $e:expr, $n:literal) => {{
                let i = at!($e, $n);
                let v = r!($v).to_le_bytes();
                let Some(bytes) = mem.get_mut(i..i + $n) else {
                    fault!(TrapKind::OutOfBounds {
                        address: i as i64,
                        size: $n
                    })
                };
                bytes.copy_from_slice(&v[..$n]);
            }};
        }
        macro_rules! load {
            ($d:expr, $a:expr, $off:expr, $n:literal, $conv:expr) => {
                load_at!($d, ea!($a, $off), $n, $conv)
            };
        }
        macro_rules! store {
            ($v:expr, $a:expr, $off:expr, $n:literal) => {
                store_at!($v, ea!($a, $off), $n)
            };
        }
        // Subscript: checks the index, yields the effective address.
        macro_rules! idx_ea {
            ($i:expr, $b:expr, $len:expr, $off:expr, $n:literal) => {{
                let i = i64::from(r!($i) as u32 as i32);
                if i < 0 || i >= i64::from($len) {
                    fault!(TrapKind::IndexOutOfBounds {
                        index: i,
                        len: $len
                    });
                }
                ea!($b, $off).wrapping_add((i as u64).wrapping_mul($n))
            }};
        }
        macro_rules! load_idx {
            ($d:expr, $i:expr, $b:expr, $len:expr, $off:expr, $n:literal, $conv:expr) => {
                load_at!($d, idx_ea!($i, $b, $len, $off, $n), $n, $conv)
            };
        }
        macro_rules! store_idx {
            ($v:expr, $i:expr, $b:expr, $len:expr, $off:expr, $n:literal) => {
                store_at!($v, idx_ea!($i, $b, $len, $off, $n), $n)
            };
        }
        // Pointer subscript: base + offset + the sign-extended index times the access size.
        macro_rules! ptr_ea {
            ($i:expr, $b:expr, $off:expr, $n:literal) => {{
                let i = r!($i) as u32 as i32 as i64 as u64;
                ea!($b, $off).wrapping_add(i.wrapping_mul($n))
            }};
        }
        macro_rules! load_ptr {
            ($d:expr, $i:expr, $b:expr, $off:expr, $n:literal, $conv:expr) => {
                load_at!($d, ptr_ea!($i, $b, $off, $n), $n, $conv)
            };
        }
        macro_rules! store_ptr {
            ($v:expr, $i:expr, $b:expr, $off:expr, $n:literal) => {
                store_at!($v, ptr_ea!($i, $b, $off, $n), $n)
            };
        }
        macro_rules! bin32 {
            ($d:expr, $a:expr, $b:expr, $f:expr) => {{
                let x = r!($a) as u32;
                let y = r!($b) as u32;
                r!($d) = w32($f(x, y));
            }};
        }
        macro_rules! bin64 {
            ($d:expr, $a:expr, $b:expr, $f:expr) => {{
                let x = r!($a);
                let y = r!($b);
                r!($d) = $f(x, y);
            }};
        }
        macro_rules! binf32 {
            ($d:expr, $a:expr, $b:expr, $op:tt) => {{
                r!($d) = bf32(f32b(r!($a)) $op f32b(r!($b)));
            }};
        }
        macro_rules! binf64 {
            ($d:expr, $a:expr, $b:expr, $op:tt) => {{
                r!($d) = (f64::from_bits(r!($a)) $op f64::from_bits(r!($b))).to_bits();
            }};
        }
        macro_rules! un {
            ($d:expr, $a:expr, $f:expr) => {{
                let x = r!($a);
                r!($d) = $f(x);
            }};
        }
        // Fused compare-and-branch: the block control lands in is charged from the fuel the
        // instruction carries.
        macro_rules! brf {
            ($cond:expr, $t:expr, $f:expr) => {{
                let f: BranchFuel = $f;
                if $cond {
                    pc = $t as usize;
                    charge_n!(f.taken);
                } else {
                    charge_n!(f.fall);
                }
            }};
        }
        charge!();
        loop {
            let Some(ins) = code.get(pc) else {
                return Err(fault_at(
                    prog,
                    TrapKind::Other("control left the code".into()),
                    pc as u32,
                ));
            };
            pc += 1;
            match *ins {
                Instr::Fuel(n) => {
                    if METER {
                        let n = u64::from(n);
                        if *fuel < n {
                            *fuel = 0;
                            return Err(fault_at(
                                prog,
                                TrapKind::InstructionBudget { limit: 0 },
                                pc as u32,
                            ));
                        }
                        *fuel -= n;
                    }
                }
                Instr::Mov(d, a) => r!(d) = r!(a),
                Instr::ConstI32(d, k) => r!(d) = w32(k as u32),
                Instr::ConstI64(d, k) => r!(d) = prog.consts.get(k as usize).copied().unwrap_or(0),

                Instr::AddI32(d, a, b) => bin32!(d, a, b, u32::wrapping_add),
                Instr::SubI32(d, a, b) => bin32!(d, a, b, u32::wrapping_sub),
                Instr::MulI32(d, a, b) => bin32!(d, a, b, u32::wrapping_mul),
                Instr::DivSI32(d, a, b) | Instr::RemSI32(d, a, b) => {
                    let x = r!(a) as u32 as i32;
                    let y = r!(b) as u32 as i32;
                    if y == 0 {
                        fault!(TrapKind::DivisionByZero);
                    }
                    if x == i32::MIN && y == -1 {
                        fault!(TrapKind::IntegerOverflow);
                    }
                    let v = if matches!(*ins, Instr::DivSI32(..)) {
                        x / y
                    } else {
                        x % y
                    };
                    r!(d) = w32(v as u32);
                }
                Instr::DivUI32(d, a, b) | Instr::RemUI32(d, a, b) => {
                    let x = r!(a) as u32;
                    let y = r!(b) as u32;
                    if y == 0 {
                        fault!(TrapKind::DivisionByZero);
                    }
                    r!(d) = w32(if matches!(*ins, Instr::DivUI32(..)) {
                        x / y
                    } else {
                        x % y
                    });
                }
                Instr::AndI32(d, a, b) => bin32!(d, a, b, |x, y| x & y),
                Instr::OrI32(d, a, b) => bin32!(d, a, b, |x, y| x | y),
                Instr::XorI32(d, a, b) => bin32!(d, a, b, |x, y| x ^ y),
                Instr::ShlI32(d, a, b) => bin32!(d, a, b, u32::wrapping_shl),
                Instr::ShrSI32(d, a, b) => {
                    bin32!(d, a, b, |x: u32, y: u32| (x as i32).wrapping_shr(y) as u32)
                }
                Instr::ShrUI32(d, a, b) => bin32!(d, a, b, u32::wrapping_shr),
                Instr::AddI32Imm(d, a, k) => r!(d) = w32((r!(a) as u32).wrapping_add(k as u32)),
                Instr::MulI32Imm(d, a, k) => r!(d) = w32((r!(a) as u32).wrapping_mul(k as u32)),
                Instr::RSubI32Imm(d, a, k) => r!(d) = w32((k as u32).wrapping_sub(r!(a) as u32)),
                // The compiler emits these only for k ∉ {0, −1}; wrapping_* keeps any other IR
                // from panicking (k = 0 would still be caught by Rust's own check, as a panic,
                // so it is mapped to a trap).
                Instr::DivSI32Imm(d, a, k) => {
                    let x = r!(a) as u32 as i32;
                    match x.checked_div(k) {
                        Some(v) => r!(d) = w32(v as u32),
                        None => fault!(TrapKind::DivisionByZero),
                    }
                }
                Instr::RemSI32Imm(d, a, k) => {
                    let x = r!(a) as u32 as i32;
                    match x.checked_rem(k) {
                        Some(v) => r!(d) = w32(v as u32),
                        None => fault!(TrapKind::DivisionByZero),
                    }
                }
                Instr::DivUI32Imm(d, a, k) => match (r!(a) as u32).checked_div(k as u32) {
                    Some(v) => r!(d) = w32(v),
                    None => fault!(TrapKind::DivisionByZero),
                },
                Instr::RemUI32Imm(d, a, k) => match (r!(a) as u32).checked_rem(k as u32) {
                    Some(v) => r!(d) = w32(v),
                    None => fault!(TrapKind::DivisionByZero),
                },
                Instr::AndI32Imm(d, a, k) => r!(d) = w32(r!(a) as u32 & k as u32),
                Instr::OrI32Imm(d, a, k) => r!(d) = w32(r!(a) as u32 | k as u32),
                Instr::XorI32Imm(d, a, k) => r!(d) = w32(r!(a) as u32 ^ k as u32),
                Instr::ShlI32Imm(d, a, k) => r!(d) = w32((r!(a) as u32).wrapping_shl(k as u32)),
                Instr::ShrSI32Imm(d, a, k) => {
                    r!(d) = w32((r!(a) as u32 as i32).wrapping_shr(k as u32) as u32)
                }
                Instr::ShrUI32Imm(d, a, k) => r!(d) = w32((r!(a) as u32).wrapping_shr(k as u32)),
                Instr::CmpI32(c, d, a, b) => r!(d) = u64::from(cmp_i32(c, r!(a), r!(b))),
                Instr::CmpI32Imm(c, d, a, k) => r!(d) = u64::from(cmp_i32(c, r!(a), w32(k as u32))),
                Instr::NegI32(d, a) => r!(d) = w32((r!(a) as u32).wrapping_neg()),
                Instr::NotI32(d, a) => r!(d) = w32(!(r!(a) as u32)),

                Instr::AddI64(d, a, b) => bin64!(d, a, b, u64::wrapping_add),
                Instr::SubI64(d, a, b) => bin64!(d, a, b, u64::wrapping_sub),
                Instr::MulI64(d, a, b) => bin64!(d, a, b, u64::wrapping_mul),
                Instr::DivSI64(d, a, b) | Instr::RemSI64(d, a, b) => {
                    let x = r!(a) as i64;
                    let y = r!(b) as i64;
                    if y == 0 {
                        fault!(TrapKind::DivisionByZero);
                    }
                    if x == i64::MIN && y == -1 {
                        fault!(TrapKind::IntegerOverflow);
                    }
                    r!(d) = (if matches!(*ins, Instr::DivSI64(..)) {
                        x / y
                    } else {
                        x % y
                    }) as u64;
                }
                Instr::DivUI64(d, a, b) | Instr::RemUI64(d, a, b) => {
                    let x = r!(a);
                    let y = r!(b);
                    if y == 0 {
                        fault!(TrapKind::DivisionByZero);
                    }
                    r!(d) = if matches!(*ins, Instr::DivUI64(..)) {
                        x / y
                    } else {
                        x % y
                    };
                }
                Instr::AndI64(d, a, b) => bin64!(d, a, b, |x, y| x & y),
                Instr::OrI64(d, a, b) => bin64!(d, a, b, |x, y| x | y),
                Instr::XorI64(d, a, b) => bin64!(d, a, b, |x, y| x ^ y),
                Instr::ShlI64(d, a, b) => {
                    bin64!(d, a, b, |x: u64, y: u64| x.wrapping_shl(y as u32))
                }
                Instr::ShrSI64(d, a, b) => bin64!(d, a, b, |x: u64, y: u64| (x as i64)
                    .wrapping_shr(y as u32)
                    as u64),
                Instr::ShrUI64(d, a, b) => {
                    bin64!(d, a, b, |x: u64, y: u64| x.wrapping_shr(y as u32))
                }
                Instr::AddI64Imm(d, a, k) => r!(d) = r!(a).wrapping_add(k as i64 as u64),
                Instr::RSubI64Imm(d, a, k) => r!(d) = (k as i64 as u64).wrapping_sub(r!(a)),
                Instr::ShlI64Imm(d, a, k) => r!(d) = r!(a).wrapping_shl(k as u32),
                Instr::ShrSI64Imm(d, a, k) => r!(d) = (r!(a) as i64).wrapping_shr(k as u32) as u64,
                Instr::ShrUI64Imm(d, a, k) => r!(d) = r!(a).wrapping_shr(k as u32),
                Instr::MulI64Imm(d, a, k) => r!(d) = r!(a).wrapping_mul(k as i64 as u64),
                Instr::CmpI64(c, d, a, b) => r!(d) = u64::from(cmp_i64(c, r!(a), r!(b))),
                Instr::NegI64(d, a) => r!(d) = r!(a).wrapping_neg(),
                Instr::NotI64(d, a) => r!(d) = !r!(a),

                Instr::AddF32(d, a, b) => binf32!(d, a, b, +),
                Instr::SubF32(d, a, b) => binf32!(d, a, b, -),
                Instr::MulF32(d, a, b) => binf32!(d, a, b, *),
                Instr::DivF32(d, a, b) => binf32!(d, a, b, /),
                Instr::NegF32(d, a) => r!(d) = bf32(-f32b(r!(a))),
                Instr::CmpF32(c, d, a, b) => {
                    r!(d) = u64::from(cmp_f(c, f64::from(f32b(r!(a))), f64::from(f32b(r!(b)))))
                }
                Instr::AddF64(d, a, b) => binf64!(d, a, b, +),
                Instr::SubF64(d, a, b) => binf64!(d, a, b, -),
                Instr::MulF64(d, a, b) => binf64!(d, a, b, *),
                Instr::DivF64(d, a, b) => binf64!(d, a, b, /),
                Instr::NegF64(d, a) => r!(d) = (-f64::from_bits(r!(a))).to_bits(),
                Instr::SqrtF64(d, a) => r!(d) = f64::from_bits(r!(a)).sqrt().to_bits(),
                Instr::CmpF64(c, d, a, b) => {
                    r!(d) = u64::from(cmp_f(c, f64::from_bits(r!(a)), f64::from_bits(r!(b))))
                }

                Instr::Sext8(d, a) => un!(d, a, |x: u64| w32(x as u8 as i8 as i32 as u32)),
                Instr::Sext16(d, a) => un!(d, a, |x: u64| w32(x as u16 as i16 as i32 as u32)),
                Instr::Zext8(d, a) => un!(d, a, |x: u64| x & 0xff),
                Instr::Zext16(d, a) => un!(d, a, |x: u64| x & 0xffff),
                Instr::Wrap32(d, a) => un!(d, a, |x: u64| x & 0xffff_ffff),
                Instr::I32ToI64(d, a) => un!(d, a, |x: u64| x as u32 as i32 as i64 as u64),
                Instr::Bool64(d, a) => un!(d, a, |x: u64| u64::from(x != 0)),
                Instr::BoolF32(d, a) => un!(d, a, |x: u64| u64::from(f32b(x) != 0.0)),
                Instr::BoolF64(d, a) => un!(d, a, |x: u64| u64::from(f64::from_bits(x) != 0.0)),
                Instr::I32ToF32(d, a) => un!(d, a, |x: u64| bf32(x as u32 as i32 as f32)),
                Instr::U32ToF32(d, a) => un!(d, a, |x: u64| bf32(x as u32 as f32)),
                Instr::I64ToF32(d, a) => un!(d, a, |x: u64| bf32(x as i64 as f32)),
                Instr::U64ToF32(d, a) => un!(d, a, |x: u64| bf32(x as f32)),
                Instr::I32ToF64(d, a) => un!(d, a, |x: u64| f64::from(x as u32 as i32).to_bits()),
                Instr::U32ToF64(d, a) => un!(d, a, |x: u64| f64::from(x as u32).to_bits()),
                Instr::I64ToF64(d, a) => un!(d, a, |x: u64| (x as i64 as f64).to_bits()),
                Instr::U64ToF64(d, a) => un!(d, a, |x: u64| (x as f64).to_bits()),
                Instr::F32ToI32(d, a) => un!(d, a, |x: u64| w32(f32b(x) as i32 as u32)),
                Instr::F32ToU32(d, a) => un!(d, a, |x: u64| w32(f32b(x) as u32)),
                Instr::F32ToI64(d, a) => un!(d, a, |x: u64| f32b(x) as i64 as u64),
                Instr::F32ToU64(d, a) => un!(d, a, |x: u64| f32b(x) as u64),
                Instr::F64ToI32(d, a) => un!(d, a, |x: u64| w32(f64::from_bits(x) as i32 as u32)),
                Instr::F64ToU32(d, a) => un!(d, a, |x: u64| w32(f64::from_bits(x) as u32)),
                Instr::F64ToI64(d, a) => un!(d, a, |x: u64| f64::from_bits(x) as i64 as u64),
                Instr::F64ToU64(d, a) => un!(d, a, |x: u64| f64::from_bits(x) as u64),
                Instr::F32ToF64(d, a) => un!(d, a, |x: u64| f64::from(f32b(x)).to_bits()),
                Instr::F64ToF32(d, a) => un!(d, a, |x: u64| bf32(f64::from_bits(x) as f32)),

                Instr::Load8S(d, a, o) => {
                    load!(d, a, o, 1, |b: [u8; 1]| w32(b[0] as i8 as i32 as u32))
                }
                Instr::Load8U(d, a, o) => load!(d, a, o, 1, |b: [u8; 1]| u64::from(b[0])),
                Instr::Load16S(d, a, o) => load!(d, a, o, 2, |b: [u8; 2]| w32(
                    i16::from_le_bytes(b) as i32 as u32
                )),
                Instr::Load16U(d, a, o) => {
                    load!(d, a, o, 2, |b: [u8; 2]| u64::from(u16::from_le_bytes(b)))
                }
                Instr::Load32(d, a, o) => {
                    load!(d, a, o, 4, |b: [u8; 4]| u64::from(u32::from_le_bytes(b)))
                }
                Instr::Load64(d, a, o) => load!(d, a, o, 8, u64::from_le_bytes),
                Instr::Store8(v, a, o) => store!(v, a, o, 1),
                Instr::Store16(v, a, o) => store!(v, a, o, 2),
                Instr::Store32(v, a, o) => store!(v, a, o, 4),
                Instr::Store64(v, a, o) => store!(v, a, o, 8),
                Instr::LdIdx8S(d, i, b, n, o) => {
                    load_idx!(d, i, b, n, o, 1, |x: [u8; 1]| w32(x[0] as i8 as i32 as u32))
                }
                Instr::LdIdx8U(d, i, b, n, o) => {
                    load_idx!(d, i, b, n, o, 1, |x: [u8; 1]| u64::from(x[0]))
                }
                Instr::LdIdx16S(d, i, b, n, o) => load_idx!(d, i, b, n, o, 2, |x: [u8; 2]| w32(
                    i16::from_le_bytes(x) as i32 as u32
                )),
                Instr::LdIdx16U(d, i, b, n, o) => {
                    load_idx!(d, i, b, n, o, 2, |x: [u8; 2]| u64::from(
                        u16::from_le_bytes(x)
                    ))
                }
                Instr::LdIdx32(d, i, b, n, o) => {
                    load_idx!(d, i, b, n, o, 4, |x: [u8; 4]| u64::from(
                        u32::from_le_bytes(x)
                    ))
                }
                Instr::LdIdx64(d, i, b, n, o) => load_idx!(d, i, b, n, o, 8, u64::from_le_bytes),
                Instr::StIdx8(v, i, b, n, o) => store_idx!(v, i, b, n, o, 1),
                Instr::StIdx16(v, i, b, n, o) => store_idx!(v, i, b, n, o, 2),
                Instr::StIdx32(v, i, b, n, o) => store_idx!(v, i, b, n, o, 4),
                Instr::StIdx64(v, i, b, n, o) => store_idx!(v, i, b, n, o, 8),
                Instr::LdPtr8S(d, i, b, o) => {
                    load_ptr!(d, i, b, o, 1, |x: [u8; 1]| w32(x[0] as i8 as i32 as u32))
                }
                Instr::LdPtr8U(d, i, b, o) => {
                    load_ptr!(d, i, b, o, 1, |x: [u8; 1]| u64::from(x[0]))
                }
                Instr::LdPtr16S(d, i, b, o) => load_ptr!(d, i, b, o, 2, |x: [u8; 2]| w32(
                    i16::from_le_bytes(x) as i32 as u32
                )),
                Instr::LdPtr16U(d, i, b, o) => {
                    load_ptr!(d, i, b, o, 2, |x: [u8; 2]| u64::from(u16::from_le_bytes(x)))
                }
                Instr::LdPtr32(d, i, b, o) => {
                    load_ptr!(d, i, b, o, 4, |x: [u8; 4]| u64::from(u32::from_le_bytes(x)))
                }
                Instr::LdPtr64(d, i, b, o) => load_ptr!(d, i, b, o, 8, u64::from_le_bytes),
                Instr::StPtr8(v, i, b, o) => store_ptr!(v, i, b, o, 1),
                Instr::StPtr16(v, i, b, o) => store_ptr!(v, i, b, o, 2),
                Instr::StPtr32(v, i, b, o) => store_ptr!(v, i, b, o, 4),
                Instr::StPtr64(v, i, b, o) => store_ptr!(v, i, b, o, 8),
                Instr::LocalAddr(d, o) => r!(d) = u64::from(fp) + u64::from(o),
                Instr::MemZero(a, n) => {
                    let e = r!(a);
                    let i = match self.heap.check_range(mem.len(), sp, e, u64::from(n)) {
                        Ok(i) => i,
                        Err(k) => fault!(k),
                    };
                    mem[i..i + n as usize].fill(0);
                }
                Instr::MemCopy(dst, src, n) => {
                    let (de, se) = (r!(dst), r!(src));
                    let di = match self.heap.check_range(mem.len(), sp, de, u64::from(n)) {
                        Ok(i) => i,
                        Err(k) => fault!(k),
                    };
                    let si = match self.heap.check_range(mem.len(), sp, se, u64::from(n)) {
                        Ok(i) => i,
                        Err(k) => fault!(k),
                    };
                    mem.copy_within(si..si + n as usize, di);
                }
                Instr::BoundsCheckI32(d, a, len) => {
                    let i = i64::from(r!(a) as u32 as i32);
                    if i < 0 || i >= i64::from(len) {
                        fault!(TrapKind::IndexOutOfBounds { index: i, len });
                    }
                    r!(d) = i as u64;
                }
                Instr::BoundsCheck(a, len) => {
                    let i = r!(a) as i64;
                    if i < 0 || i >= i64::from(len) {
                        fault!(TrapKind::IndexOutOfBounds { index: i, len });
                    }
                }

                Instr::Jmp(t) => {
                    pc = t as usize;
                    charge!();
                }
                Instr::BrIf(c, t) => {
                    if r!(c) as u32 != 0 {
                        pc = t as usize;
                    }
                    charge!();
                }
                Instr::BrIfNot(c, t) => {
                    if r!(c) as u32 == 0 {
                        pc = t as usize;
                    }
                    charge!();
                }
                Instr::BrCmpI32(c, a, b, t, f) => brf!(cmp_i32(c, r!(a), r!(b)), t, f),
                Instr::BrCmpI32Imm(c, a, k, t, f) => {
                    brf!(cmp_i32(c, r!(a), w32(k as u32)), t, f)
                }
                Instr::BrEqI32(a, b, t, f) => brf!(r!(a) as u32 == r!(b) as u32, t, f),
                Instr::BrNeI32(a, b, t, f) => brf!(r!(a) as u32 != r!(b) as u32, t, f),
                Instr::BrLtSI32(a, b, t, f) => brf!((r!(a) as i32) < (r!(b) as i32), t, f),
                Instr::BrLeSI32(a, b, t, f) => brf!((r!(a) as i32) <= (r!(b) as i32), t, f),
                Instr::BrGtSI32(a, b, t, f) => brf!((r!(a) as i32) > (r!(b) as i32), t, f),
                Instr::BrGeSI32(a, b, t, f) => brf!((r!(a) as i32) >= (r!(b) as i32), t, f),
                Instr::BrEqI32Imm(a, k, t, f) => brf!(r!(a) as i32 == k, t, f),
                Instr::BrNeI32Imm(a, k, t, f) => brf!(r!(a) as i32 != k, t, f),
                Instr::BrLtSI32Imm(a, k, t, f) => brf!((r!(a) as i32) < k, t, f),
                Instr::BrLeSI32Imm(a, k, t, f) => brf!((r!(a) as i32) <= k, t, f),
                Instr::BrGtSI32Imm(a, k, t, f) => brf!((r!(a) as i32) > k, t, f),
                Instr::BrGeSI32Imm(a, k, t, f) => brf!((r!(a) as i32) >= k, t, f),
                Instr::Call(_, b) | Instr::CallInd(_, b) => {
                    let target = if let Instr::CallInd(f, _) = *ins {
                        let v = r!(f);
                        match v.checked_sub(1) {
                            Some(i)
                                if (i as usize) < prog.funcs.len()
                                    && Some(i as u32) != prog.init_func =>
                            {
                                i as u32
                            }
                            _ => fault!(TrapKind::BadFunctionPointer),
                        }
                    } else if let Instr::Call(f, _) = *ins {
                        f
                    } else {
                        0
                    };
                    let nb = base + b as usize;
                    let frame = CallFrame {
                        ret_pc: pc as u32,
                        base: base as u32,
                        fp,
                    };
                    let (entry, nsp) = match enter_call(
                        prog,
                        &mut self.frames,
                        regs,
                        self.heap.low,
                        max_depth,
                        target,
                        nb,
                        frame,
                        sp,
                    ) {
                        Ok(x) => x,
                        Err(k) => fault!(k),
                    };
                    base = nb;
                    fp = sp;
                    sp = nsp;
                    pc = entry as usize;
                    window!();
                    charge!();
                }
                Instr::SetJmp(b) => {
                    let env = r!(b);
                    let at = match self.heap.check_range(mem.len(), sp, env, 16) {
                        Ok(i) => i,
                        Err(k) => fault!(k),
                    };
                    let depth = self.frames.len() as u32;
                    let mut point = JumpPoint {
                        depth,
                        pc: pc as u32,
                        base: base as u32,
                        fp,
                        sp,
                        dst: b,
                        generation: 0,
                    };
                    // A buffer set again by the same activation keeps its slot.
                    let token = read_u64(mem, at);
                    let slot = (token as u32) as usize;
                    let again = self.jumps.get(slot).is_some_and(|p| {
                        p.generation == (token >> 32) as u32 && p.depth == depth && p.fp == fp
                    });
                    let slot = if again {
                        point.generation = self.jumps[slot].generation;
                        self.jumps[slot] = point;
                        slot
                    } else {
                        if self.jumps.len() >= MAX_JUMP_POINTS {
                            fault!(TrapKind::JumpPoints {
                                limit: MAX_JUMP_POINTS
                            });
                        }
                        self.jump_generation = self.jump_generation.wrapping_add(1);
                        point.generation = self.jump_generation;
                        self.jumps.push(point);
                        self.jumps.len() - 1
                    };
                    let token = (u64::from(point.generation) << 32) | slot as u64;
                    mem[at..at + 8].copy_from_slice(&token.to_le_bytes());
                    mem[at + 8..at + 16].copy_from_slice(&u64::from(fp).to_le_bytes());
                    r!(b) = 0;
                    charge!();
                }
                Instr::LongJmp(b) => {
                    let env = r!(b);
                    let value = r!(b + 1) as u32;
                    let at = match self.heap.check_range(mem.len(), sp, env, 16) {
                        Ok(i) => i,
                        Err(k) => fault!(k),
                    };
                    let (token, frame) = (read_u64(mem, at), read_u64(mem, at + 8));
                    let Some(&point) = self.jumps.get((token as u32) as usize).filter(|p| {
                        p.generation == (token >> 32) as u32 && u64::from(p.fp) == frame
                    }) else {
                        fault!(TrapKind::LongJmpTarget)
                    };
                    // Unwind to the activation that called setjmp; its deeper callees' jump
                    // points go with them.
                    self.frames.truncate(point.depth as usize);
                    drop_jump_points(&mut self.jumps, point.depth as usize + 1);
                    base = point.base as usize;
                    fp = point.fp;
                    sp = point.sp;
                    pc = point.pc as usize;
                    window!();
                    r!(point.dst) = w32(if value == 0 { 1 } else { value });
                    charge!();
                }
                Instr::CallImport(i, b) => match call_import(prog, host, &w[..], i, b) {
                    Ok(v) => r!(b) = v,
                    Err(k) => fault!(k),
                },
                Instr::CallIntr(id, b, n) => {
                    let lo = b as usize;
                    let mut ctx = IntrCtx {
                        mem,
                        heap: &mut self.heap,
                        out: &mut self.output,
                        max_output: self.max_output,
                        sp,
                        rand: &mut self.rand,
                    };
                    let args = match w.get(lo..lo + n as usize) {
                        Some(a) => a,
                        None => fault!(TrapKind::Other("bad intrinsic call".into())),
                    };
                    match intrinsics::call(id, args, &mut ctx) {
                        Ok(v) => w[lo] = v,
                        Err(k) => fault!(k),
                    }
                }
                Instr::Ret(a) => {
                    let v = r!(a);
                    if !self.jumps.is_empty() {
                        drop_jump_points(&mut self.jumps, self.frames.len());
                    }
                    match self.frames.pop() {
                        None => return Ok(v),
                        Some(fr) => {
                            w[0] = v;
                            sp = fp;
                            fp = fr.fp;
                            base = fr.base as usize;
                            pc = fr.ret_pc as usize;
                            window!();
                        }
                    }
                }
                Instr::RetVoid => {
                    if !self.jumps.is_empty() {
                        drop_jump_points(&mut self.jumps, self.frames.len());
                    }
                    match self.frames.pop() {
                        None => return Ok(0),
                        Some(fr) => {
                            sp = fp;
                            fp = fr.fp;
                            base = fr.base as usize;
                            pc = fr.ret_pc as usize;
                            window!();
                        }
                    }
                }
            }
        }
    }
}
