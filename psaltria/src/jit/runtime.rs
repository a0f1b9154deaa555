//! What compiled code sees of the machine: the [`JitCtx`] it is passed, and the helpers it
//! calls for everything that is not a few instructions (host calls, intrinsics, heap-checked
//! accesses, `setjmp`/`longjmp`, building a trap).
//!
//! Every helper that can fail records the [`TrapKind`] and the pc of the faulting instruction
//! in the context and returns [`STATUS_TRAP`]; compiled code then returns that status up to
//! [`super::JitCode::run`], which turns it into the same fault the interpreter reports.
#![allow(unsafe_code)]

use std::ffi::c_void;

use crate::Host;
use crate::error::TrapKind;
use crate::front::check::NULL_GUARD;
use crate::program::Program;
use crate::vm::exec::{self, JumpPoint, Machine};
use crate::vm::intrinsics::{self, IntrCtx};

/// A compiled function returned normally.
pub(crate) const STATUS_OK: u32 = 0;
/// A trap was recorded in the context: return at once.
pub(crate) const STATUS_TRAP: u32 = 1;
/// A `longjmp` is unwinding towards the activation that called `setjmp`.
pub(crate) const STATUS_LONGJMP: u32 = 2;

/// One entry of the function table compiled code calls through (`CallInd`).
#[repr(C)]
#[derive(Debug, Clone, Copy)]
pub(crate) struct FnSlot {
    /// The compiled function's address.
    pub code: usize,
    /// Its memory-stack frame, in bytes.
    pub frame_size: u64,
}

/// Where an unwinding `longjmp` lands: the depth of the activation, the leader after its
/// `setjmp` and the value `setjmp` returns there.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Landing {
    pub depth: u32,
    pub pc: u32,
    pub value: u32,
}

/// The state compiled code reads and writes. The first fields are read by compiled code at
/// fixed offsets (`repr(C)`, offsets from `offset_of!`); the rest only by the helpers.
#[repr(C)]
#[derive(Debug)]
pub(crate) struct JitCtx {
    /// Base of the instance's linear memory (its length never changes during a call).
    pub mem: *mut u8,
    /// The heap's lowest address (`Heap::low`): the memory stack must stay below it.
    pub heap_low: *const u32,
    /// Fuel left (metered code keeps it in a register and stores it here around calls).
    pub fuel: u64,
    /// Compiled code traps rather than let the native stack pointer go below this.
    pub stack_limit: u64,
    /// The function table, by function index.
    pub funcs: *const FnSlot,
    /// The heap as the inline access check reads it, refreshed after every intrinsic (an
    /// allocation may move it): the shadow map's bytes (`Heap::shadow_view`), the index of
    /// the last granule below the end of memory (granule `i` covers `[top - 8(i + 1), top - 8i)`)
    /// and the number of heap granules, from the first 8-aligned address at or above `Heap::low`.
    pub shadow: *const u8,
    pub granule_top: u64,
    pub granules: u64,
    /// The pc of the instruction that trapped.
    pub trap_pc: u32,
    /// `Limits::max_call_depth`.
    pub max_depth: u32,
    pub machine: *mut Machine,
    pub prog: *const Program,
    /// A `*mut &mut dyn Host` (a thin pointer to the fat one).
    pub host: *mut c_void,
    pub trap: Option<TrapKind>,
    pub landing: Option<Landing>,
}

/// Trap codes compiled code passes to [`jit_trap`] for the faults it detects inline.
pub(crate) mod code {
    pub const BUDGET: u32 = 0;
    pub const DIV_ZERO: u32 = 1;
    pub const OVERFLOW: u32 = 2;
    pub const INDEX: u32 = 3;
    pub const CALL_DEPTH: u32 = 4;
    pub const MEMORY: u32 = 5;
    pub const BAD_FN: u32 = 6;
    pub const NATIVE_STACK: u32 = 7;
}

/// Safety (every helper): `ctx` is the context [`super::JitCode::run`] made for this call; it
/// and everything it points to outlive the call, and no Rust reference to the machine is live
/// while compiled code runs.
unsafe fn ctx_mut<'a>(ctx: *mut JitCtx) -> &'a mut JitCtx {
    // SAFETY: see above.
    unsafe { &mut *ctx }
}

/// Re-reads the heap's shadow map after it may have moved.
pub(crate) fn refresh_heap(c: &mut JitCtx, m: &Machine) {
    let (shadow, len, top) = m.heap.shadow_view();
    let low = u64::from(m.heap.low).div_ceil(8);
    c.shadow = shadow;
    c.granule_top = (top / 8).saturating_sub(1);
    // The shadow covers the heap; `min` keeps the index inside it whatever happens.
    c.granules = (top / 8).saturating_sub(low).min(len);
}

fn fail(c: &mut JitCtx, kind: TrapKind, pc: u32) -> u32 {
    c.trap = Some(kind);
    c.trap_pc = pc;
    STATUS_TRAP
}

/// Records a fault compiled code detected itself (`code::*`, with its operands).
pub(crate) extern "C" fn jit_trap(ctx: *mut JitCtx, code: u32, pc: u32, a: u64, b: u64) {
    // SAFETY: the context of the running call.
    let c = unsafe { ctx_mut(ctx) };
    let kind = match code {
        code::BUDGET => TrapKind::InstructionBudget { limit: 0 },
        code::DIV_ZERO => TrapKind::DivisionByZero,
        code::OVERFLOW => TrapKind::IntegerOverflow,
        code::INDEX => TrapKind::IndexOutOfBounds {
            index: a as i64,
            len: b as u32,
        },
        code::CALL_DEPTH => TrapKind::CallDepth { limit: c.max_depth },
        code::MEMORY => TrapKind::MemoryExhausted,
        code::BAD_FN => TrapKind::BadFunctionPointer,
        code::NATIVE_STACK => TrapKind::NativeStack,
        _ => TrapKind::Other(format!("compiled code: trap code {code}")),
    };
    fail(c, kind, pc);
}

/// The slow path of an aligned `n`-byte access at `e`: what the interpreter checks (null,
/// alignment, above the stack: the heap's shadow; the memory's end).
pub(crate) extern "C" fn jit_mem_check(ctx: *mut JitCtx, e: u64, n: u32, sp: u32, pc: u32) -> u32 {
    // SAFETY: the context of the running call.
    let c = unsafe { ctx_mut(ctx) };
    // SAFETY: as above; the machine is not otherwise borrowed while compiled code runs.
    let m = unsafe { &*c.machine };
    let kind = if e < u64::from(NULL_GUARD) {
        TrapKind::NullPointer
    } else if !e.is_multiple_of(u64::from(n)) {
        TrapKind::Misaligned {
            address: e,
            size: n,
        }
    } else if e >= u64::from(sp)
        && let Err(k) = m.heap.check_high(m.mem.len(), e, n)
    {
        k
    } else if e
        .checked_add(u64::from(n))
        .is_none_or(|end| end > m.mem.len() as u64)
    {
        TrapKind::OutOfBounds {
            address: e as i64,
            size: n,
        }
    } else {
        return STATUS_OK;
    };
    fail(c, kind, pc)
}

/// `MemZero`: clears `n` bytes at `e`.
pub(crate) extern "C" fn jit_mem_zero(ctx: *mut JitCtx, e: u64, n: u32, sp: u32, pc: u32) -> u32 {
    // SAFETY: the context of the running call.
    let c = unsafe { ctx_mut(ctx) };
    // SAFETY: as above.
    let m = unsafe { &mut *c.machine };
    match m.heap.check_range(m.mem.len(), sp, e, u64::from(n)) {
        Ok(i) => {
            m.mem[i..i + n as usize].fill(0);
            STATUS_OK
        }
        Err(k) => fail(c, k, pc),
    }
}

/// `MemCopy`: copies `n` bytes from `s` to `d`.
pub(crate) extern "C" fn jit_mem_copy(
    ctx: *mut JitCtx,
    d: u64,
    s: u64,
    n: u32,
    sp: u32,
    pc: u32,
) -> u32 {
    // SAFETY: the context of the running call.
    let c = unsafe { ctx_mut(ctx) };
    // SAFETY: as above.
    let m = unsafe { &mut *c.machine };
    let len = m.mem.len();
    let r = m
        .heap
        .check_range(len, sp, d, u64::from(n))
        .and_then(|di| Ok((di, m.heap.check_range(len, sp, s, u64::from(n))?)));
    match r {
        Ok((di, si)) => {
            m.mem.copy_within(si..si + n as usize, di);
            STATUS_OK
        }
        Err(k) => fail(c, k, pc),
    }
}

/// `CallIntr`: the intrinsic `id` with the `n` arguments at `args`; its result into `args[0]`.
pub(crate) extern "C" fn jit_intrinsic(
    ctx: *mut JitCtx,
    id: u32,
    args: *mut u64,
    n: u32,
    sp: u32,
    pc: u32,
) -> u32 {
    // SAFETY: the context of the running call.
    let c = unsafe { ctx_mut(ctx) };
    // SAFETY: as above.
    let m = unsafe { &mut *c.machine };
    // SAFETY: `args` points into the register file, at least `max(n, 1)` slots long (the
    // window of the calling function holds its operands).
    let a = unsafe { std::slice::from_raw_parts_mut(args, (n as usize).max(1)) };
    // The allocator's two calls, the commonest in allocation-heavy code, go to the heap directly.
    match id as u16 {
        intrinsics::MALLOC => {
            a[0] = m.heap.malloc(&mut m.mem, sp, a[0]);
            refresh_heap(c, m);
            return STATUS_OK;
        }
        intrinsics::FREE => {
            return match m.heap.free(&m.mem, a[0]) {
                Ok(()) => {
                    a[0] = 0;
                    STATUS_OK
                }
                Err(k) => fail(c, k, pc),
            };
        }
        _ => {}
    }
    let mut ictx = IntrCtx {
        mem: &mut m.mem,
        heap: &mut m.heap,
        out: &mut m.output,
        max_output: m.max_output,
        sp,
        rand: &mut m.rand,
    };
    let r = intrinsics::call(id as u16, &a[..n as usize], &mut ictx);
    refresh_heap(c, m);
    match r {
        Ok(v) => {
            a[0] = v;
            STATUS_OK
        }
        Err(k) => fail(c, k, pc),
    }
}

/// `CallImport`: host import `i` with its arguments at `args`; the result into `args[0]`.
pub(crate) extern "C" fn jit_import(ctx: *mut JitCtx, i: u32, args: *mut u64, pc: u32) -> u32 {
    // SAFETY: the context of the running call.
    let c = unsafe { ctx_mut(ctx) };
    // SAFETY: `prog` outlives the call.
    let prog = unsafe { &*c.prog };
    let n = prog
        .import_sigs
        .get(i as usize)
        .map_or(0, |(ps, _)| ps.len())
        .max(1);
    // SAFETY: the window of the calling function holds the import's arguments.
    let a = unsafe { std::slice::from_raw_parts_mut(args, n) };
    // SAFETY: `host` is the `&mut dyn Host` of `JitCode::run`, borrowed for the call.
    let host: &mut &mut dyn Host = unsafe { &mut *c.host.cast::<&mut dyn Host>() };
    match exec::call_import_inline(prog, &mut **host, a, i, 0) {
        Ok(v) => {
            a[0] = v;
            STATUS_OK
        }
        Err(k) => fail(c, k, pc),
    }
}

/// `SetJmp`: saves the activation at `depth` (frame `fp`, stack `sp`) with its landing `next`.
#[allow(clippy::too_many_arguments)]
pub(crate) extern "C" fn jit_setjmp(
    ctx: *mut JitCtx,
    env: u64,
    depth: u32,
    fp: u32,
    sp: u32,
    next: u32,
    dst: u32,
    pc: u32,
) -> u32 {
    // SAFETY: the context of the running call.
    let c = unsafe { ctx_mut(ctx) };
    // SAFETY: as above.
    let m = unsafe { &mut *c.machine };
    let point = JumpPoint {
        depth,
        pc: next,
        base: 0,
        fp,
        sp,
        dst: dst as u16,
        generation: 0,
    };
    match exec::set_jump(
        &mut m.jumps,
        &mut m.jump_generation,
        &mut m.mem,
        &m.heap,
        env,
        point,
    ) {
        Ok(()) => STATUS_OK,
        Err(k) => fail(c, k, pc),
    }
}

/// `LongJmp`: finds the jump point of `env`, drops those of the activations it unwinds and
/// starts the unwinding ([`STATUS_LONGJMP`]).
pub(crate) extern "C" fn jit_longjmp(
    ctx: *mut JitCtx,
    env: u64,
    value: u32,
    sp: u32,
    pc: u32,
) -> u32 {
    // SAFETY: the context of the running call.
    let c = unsafe { ctx_mut(ctx) };
    // SAFETY: as above.
    let m = unsafe { &mut *c.machine };
    match exec::find_jump(&m.jumps, &m.mem, &m.heap, sp, env) {
        Ok(p) => {
            exec::drop_jump_points(&mut m.jumps, p.depth as usize + 1);
            c.landing = Some(Landing {
                depth: p.depth,
                pc: p.pc,
                value: if value == 0 { 1 } else { value },
            });
            STATUS_LONGJMP
        }
        Err(k) => fail(c, k, pc),
    }
}

/// Whether the unwinding `longjmp` lands in the activation at `depth`: then `(value << 32) |
/// pc` of its landing, else `u64::MAX` (unwind further).
pub(crate) extern "C" fn jit_land(ctx: *mut JitCtx, depth: u32) -> u64 {
    // SAFETY: the context of the running call.
    let c = unsafe { ctx_mut(ctx) };
    match c.landing {
        Some(l) if l.depth == depth => {
            c.landing = None;
            (u64::from(l.value) << 32) | u64::from(l.pc)
        }
        _ => u64::MAX,
    }
}

/// At a return from a function that calls `setjmp`: drops its jump points.
pub(crate) extern "C" fn jit_drop_points(ctx: *mut JitCtx, depth: u32) {
    // SAFETY: the context of the running call.
    let c = unsafe { ctx_mut(ctx) };
    // SAFETY: as above.
    let m = unsafe { &mut *c.machine };
    if !m.jumps.is_empty() {
        exec::drop_jump_points(&mut m.jumps, depth as usize);
    }
}
