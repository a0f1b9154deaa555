//! The compiling tier: a program's register IR translated to native code with Cranelift
//! (`cranelift-jit`), beside the interpreter, chosen with [`crate::Limits::tier`].
//!
//! Compiled code keeps every promise the interpreter makes: the same bounds, null, alignment
//! and heap checks, the same traps at the same positions, the same call-depth and memory-stack
//! limits, and the same metered instruction count (each basic block charges the fuel the
//! interpreter charges for it, at the same leader), so a program's output, trap and
//! `last_call_instructions` do not depend on the tier. The one thing it does not reproduce is
//! the value of a register read before anything was written to it (an uninitialised local,
//! undefined behaviour in C): the interpreter sees whatever an earlier call left in the
//! register file, compiled code sees 0.
//!
//! A program is compiled once per metering mode and kept with it (`Program::jit`), so instances
//! sharing a program share its code.

mod runtime;
mod translate;

use std::collections::HashMap;
use std::ffi::c_void;
use std::sync::Arc;

use cranelift_codegen::ir::{AbiParam, types};
use cranelift_codegen::settings::{self, Configurable};
use cranelift_frontend::{FunctionBuilder, FunctionBuilderContext};
use cranelift_jit::{JITBuilder, JITModule};
use cranelift_module::{FuncId, Linkage, Module, default_libcall_names};

use crate::Host;
use crate::error::TrapKind;
use crate::program::Program;
use crate::vm::exec::{Fault, Machine, func_at};
use crate::vm::ir::Instr;
use runtime::{FnSlot, JitCtx, STATUS_OK, STATUS_TRAP};
use translate::{FnTranslator, HelperRefs, function_signature};

/// Why a program could not be compiled to native code.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum JitError {
    /// The IR holds something the translator refuses (it never guesses).
    #[error("compiled tier: `{function}` at pc {pc}: {what}")]
    Unsupported {
        /// The function.
        function: String,
        /// The instruction.
        pc: u32,
        /// What is wrong.
        what: String,
    },
    /// Cranelift failed (an unsupported host, or a verifier error).
    #[error("compiled tier: Cranelift: {0}")]
    Codegen(String),
}

/// Native stack compiled code may use below the point where a call enters it: deeper, a
/// script call traps ([`TrapKind::NativeStack`]) instead of overflowing the host's stack. So a
/// thread that runs compiled code needs this much stack free, plus a little for the helpers
/// (Rust's threads have 2 MiB, the main thread 8 MiB).
const NATIVE_STACK_BUDGET: u64 = 512 << 10;

/// A compiled function: `(ctx, window, fp, sp, depth) -> status`.
type CompiledFn = extern "C" fn(*mut JitCtx, *mut u64, u64, u64, u32) -> u32;
/// A compiled function of a metered program: `(ctx, window, fp, sp, depth, fuel) -> (status,
/// fuel)`, the pair returned in two registers (the C convention of a two-word struct).
type MeteredFn = extern "C" fn(*mut JitCtx, *mut u64, u64, u64, u32, u64) -> StatusFuel;

/// The two results of a [`MeteredFn`].
#[repr(C)]
struct StatusFuel {
    status: u32,
    fuel: u64,
}

/// A program's native code.
pub(crate) struct JitCode {
    module: Option<JITModule>,
    slots: Vec<FnSlot>,
    max_nregs: u32,
    metered: bool,
}

// SAFETY: after `finalize_definitions` the module is never used again but to free its memory
// (in `drop`); the code it holds is immutable and re-entrant, and the function table is plain
// data.
#[allow(unsafe_code)]
unsafe impl Send for JitCode {}
// SAFETY: as above: shared references only read the function table.
#[allow(unsafe_code)]
unsafe impl Sync for JitCode {}

impl Drop for JitCode {
    fn drop(&mut self) {
        if let Some(m) = self.module.take() {
            // SAFETY: no compiled function runs (running code borrows `self`).
            #[allow(unsafe_code)]
            unsafe {
                m.free_memory()
            };
        }
    }
}

impl std::fmt::Debug for JitCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("JitCode")
            .field("functions", &self.slots.len())
            .field("metered", &self.metered)
            .finish()
    }
}

/// A program's native code, compiled on first use, one per metering mode.
#[derive(Debug, Clone, Default)]
pub(crate) struct JitCache {
    metered: std::sync::OnceLock<Result<Arc<JitCode>, JitError>>,
    unmetered: std::sync::OnceLock<Result<Arc<JitCode>, JitError>>,
}

impl JitCache {
    /// The program's code for this metering mode (compiled now if it is not yet).
    pub(crate) fn get(&self, prog: &Program, metered: bool) -> Result<Arc<JitCode>, JitError> {
        let cell = if metered {
            &self.metered
        } else {
            &self.unmetered
        };
        cell.get_or_init(|| JitCode::compile(prog, metered).map(Arc::new))
            .clone()
    }
}

fn codegen<E: std::fmt::Debug>(e: E) -> JitError {
    JitError::Codegen(format!("{e:?}"))
}

/// The helpers' names, addresses and signatures (parameters, result).
fn helper_table() -> Vec<(
    &'static str,
    *const u8,
    Vec<types::Type>,
    Option<types::Type>,
)> {
    use types::{I32, I64};
    vec![
        (
            "psaltria_jit_trap",
            runtime::jit_trap as *const u8,
            vec![I64, I32, I32, I64, I64],
            None,
        ),
        (
            "psaltria_jit_mem_check",
            runtime::jit_mem_check as *const u8,
            vec![I64, I64, I32, I32, I32],
            Some(I32),
        ),
        (
            "psaltria_jit_mem_zero",
            runtime::jit_mem_zero as *const u8,
            vec![I64, I64, I32, I32, I32],
            Some(I32),
        ),
        (
            "psaltria_jit_mem_copy",
            runtime::jit_mem_copy as *const u8,
            vec![I64, I64, I64, I32, I32, I32],
            Some(I32),
        ),
        (
            "psaltria_jit_intrinsic",
            runtime::jit_intrinsic as *const u8,
            vec![I64, I32, I64, I32, I32, I32],
            Some(I32),
        ),
        (
            "psaltria_jit_import",
            runtime::jit_import as *const u8,
            vec![I64, I32, I64, I32],
            Some(I32),
        ),
        (
            "psaltria_jit_setjmp",
            runtime::jit_setjmp as *const u8,
            vec![I64, I64, I32, I32, I32, I32, I32, I32],
            Some(I32),
        ),
        (
            "psaltria_jit_longjmp",
            runtime::jit_longjmp as *const u8,
            vec![I64, I64, I32, I32, I32],
            Some(I32),
        ),
        (
            "psaltria_jit_land",
            runtime::jit_land as *const u8,
            vec![I64, I32],
            Some(I64),
        ),
        (
            "psaltria_jit_drop_points",
            runtime::jit_drop_points as *const u8,
            vec![I64, I32],
            None,
        ),
    ]
}

impl JitCode {
    /// Compiles every function of `prog` (with fuel charged per block when `metered`).
    pub(crate) fn compile(prog: &Program, metered: bool) -> Result<JitCode, JitError> {
        let mut flags = settings::builder();
        flags.set("opt_level", "speed").map_err(codegen)?;
        flags
            .set("use_colocated_libcalls", "false")
            .map_err(codegen)?;
        flags.set("is_pic", "false").map_err(codegen)?;
        let isa = cranelift_native::builder()
            .map_err(codegen)?
            .finish(settings::Flags::new(flags))
            .map_err(codegen)?;
        let mut jb = JITBuilder::with_isa(isa, default_libcall_names());
        let table = helper_table();
        for (name, ptr, _, _) in &table {
            jb.symbol(*name, *ptr);
        }
        let mut module = JITModule::new(jb);
        let mut helper_ids = Vec::new();
        for (name, _, params, ret) in &table {
            let mut sig = module.make_signature();
            sig.params.extend(params.iter().map(|&t| AbiParam::new(t)));
            sig.returns.extend(ret.iter().map(|&t| AbiParam::new(t)));
            helper_ids.push(
                module
                    .declare_function(name, Linkage::Import, &sig)
                    .map_err(codegen)?,
            );
        }
        let mut fsig = module.make_signature();
        function_signature(&mut fsig, metered);
        let ids: Vec<FuncId> = (0..prog.funcs.len())
            .map(|i| {
                module
                    .declare_function(&format!("f{i}"), Linkage::Local, &fsig)
                    .map_err(codegen)
            })
            .collect::<Result<_, _>>()?;

        let mut cctx = module.make_context();
        let mut sizes = Vec::with_capacity(prog.funcs.len());
        let mut fbctx = FunctionBuilderContext::new();
        for (fid, fi) in prog.funcs.iter().enumerate() {
            let start = fi.entry;
            let end = prog
                .funcs
                .get(fid + 1)
                .map_or(prog.code.len() as u32, |n| n.entry);
            cctx.func.signature = fsig.clone();
            let mut b = FunctionBuilder::new(&mut cctx.func, &mut fbctx);
            let mut r = |k: usize| module.declare_func_in_func(helper_ids[k], b.func);
            let helpers = HelperRefs {
                trap: r(0),
                mem_check: r(1),
                mem_zero: r(2),
                mem_copy: r(3),
                intrinsic: r(4),
                import: r(5),
                setjmp: r(6),
                longjmp: r(7),
                land: r(8),
                drop_points: r(9),
            };
            let mut callees = HashMap::new();
            for ins in prog.code.get(start as usize..end as usize).unwrap_or(&[]) {
                if let Instr::Call(f, _) = *ins
                    && let Some(&id) = ids.get(f as usize)
                {
                    callees
                        .entry(f)
                        .or_insert_with(|| module.declare_func_in_func(id, b.func));
                }
            }
            let fn_sig = b.import_signature(fsig.clone());
            FnTranslator::new(b, prog, fid as u32, metered, helpers, callees, fn_sig).translate(
                start,
                end,
                module.isa().frontend_config(),
            )?;
            if std::env::var("PSALTRIA_JIT_DUMP").is_ok_and(|v| v == fi.name) {
                // `PSALTRIA_JIT_DUMP=<function>`: its Cranelift IR as translated.
                eprintln!("{}", cctx.func.display());
                cctx.set_disasm(true);
            }
            module
                .define_function(ids[fid], &mut cctx)
                .map_err(|e| JitError::Codegen(format!("`{}`: {e:?}", fi.name)))?;
            if let Some(cc) = cctx.compiled_code()
                && let Some(d) = &cc.vcode
            {
                // The IR as Cranelift optimised it, and the machine code.
                eprintln!("{}", cctx.func.display());
                eprintln!("{d}");
            }
            sizes.push(cctx.compiled_code().map_or(0, |cc| cc.code_buffer().len()));
            module.clear_context(&mut cctx);
        }
        module.finalize_definitions().map_err(codegen)?;
        let slots: Vec<FnSlot> = prog
            .funcs
            .iter()
            .zip(&ids)
            .map(|(fi, &id)| FnSlot {
                code: module.get_finalized_function(id) as usize,
                frame_size: u64::from(fi.frame_size),
            })
            .collect();
        if std::env::var_os("PSALTRIA_PERF_MAP").is_some() {
            write_perf_map(prog, &slots, &sizes);
        }
        Ok(JitCode {
            module: Some(module),
            slots,
            max_nregs: prog.funcs.iter().map(|f| f.nregs).max().unwrap_or(0),
            metered,
        })
    }

    /// Runs function `func` (arguments in registers `0..`) as [`Machine::run`] does.
    pub(crate) fn run(
        &self,
        m: &mut Machine,
        prog: &Program,
        host: &mut dyn Host,
        func: u32,
        fuel: &mut u64,
        max_depth: u32,
    ) -> Result<u64, Fault> {
        let fault = |kind, pc| Fault { kind, pc, func };
        let (Some(fi), Some(slot)) = (prog.funcs.get(func as usize), self.slots.get(func as usize))
        else {
            return Err(fault(TrapKind::UnknownFunction(String::new()), 0));
        };
        let sp = match m.stack_base.checked_add(fi.frame_size) {
            Some(s) if s <= m.heap.low => s,
            _ => return Err(fault(TrapKind::MemoryExhausted, fi.entry)),
        };
        m.frames.clear();
        m.jumps.clear();
        // Each activation's window starts inside its caller's: depth × widest function.
        let need = (max_depth as usize + 2) * (self.max_nregs as usize + 1);
        if m.regs.len() < need {
            m.regs.resize(need, 0);
        }
        let mut host: &mut dyn Host = host;
        let marker = 0u8;
        let here = std::ptr::addr_of!(marker) as u64;
        let stack_base = m.stack_base;
        let mp: *mut Machine = m;
        #[allow(unsafe_code)]
        // SAFETY: the pointers are derived from `mp`, which outlives the call; no reference to
        // the machine is used until compiled code returns. `slot.code` is a function this
        // module compiled with the `CompiledFn` or, metered, `MeteredFn` signature (the platform's C
        // convention).
        let (status, mut ctx, result) = unsafe {
            let regs = (*mp).regs.as_mut_ptr();
            let mut ctx = JitCtx {
                mem: (*mp).mem.as_mut_ptr(),
                heap_low: std::ptr::addr_of!((*mp).heap.low),
                fuel: *fuel,
                stack_limit: here.saturating_sub(NATIVE_STACK_BUDGET),
                funcs: self.slots.as_ptr(),
                shadow: std::ptr::null(),
                granule_top: 0,
                granules: 0,
                trap_pc: 0,
                max_depth,
                machine: mp,
                prog,
                host: std::ptr::addr_of_mut!(host).cast::<c_void>(),
                trap: None,
                landing: None,
            };
            runtime::refresh_heap(&mut ctx, &*mp);
            let (fp, sp) = (u64::from(stack_base), u64::from(sp));
            let status = if self.metered {
                let f = std::mem::transmute::<usize, MeteredFn>(slot.code);
                let r = f(&mut ctx, regs, fp, sp, 0, ctx.fuel);
                if r.status == STATUS_OK {
                    ctx.fuel = r.fuel;
                }
                r.status
            } else {
                let f = std::mem::transmute::<usize, CompiledFn>(slot.code);
                f(&mut ctx, regs, fp, sp, 0)
            };
            let result = *regs;
            (status, ctx, result)
        };
        if self.metered {
            *fuel = ctx.fuel;
        }
        match status {
            STATUS_OK => Ok(result),
            STATUS_TRAP => {
                let kind = ctx
                    .trap
                    .take()
                    .unwrap_or_else(|| TrapKind::Other("compiled code: trap".into()));
                Err(Fault {
                    kind,
                    pc: ctx.trap_pc,
                    func: func_at(prog, ctx.trap_pc),
                })
            }
            _ => Err(fault(
                TrapKind::Other("compiled code: a longjmp left the call".into()),
                fi.entry,
            )),
        }
    }
}

/// `PSALTRIA_PERF_MAP=1`: appends each compiled function's address, size and name to
/// `/tmp/perf-<pid>.map`, the file `perf report` reads to name JIT code (a profiling aid; write
/// errors are ignored, the program runs the same).
fn write_perf_map(prog: &Program, slots: &[FnSlot], sizes: &[usize]) {
    use std::io::Write;
    let path = format!("/tmp/perf-{}.map", std::process::id());
    let Ok(mut f) = std::fs::OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
    else {
        return;
    };
    for ((fi, slot), size) in prog.funcs.iter().zip(slots).zip(sizes) {
        let _ = writeln!(f, "{:x} {:x} carmina:{}", slot.code, size, fi.name);
    }
}
