//! One function of the register IR to Cranelift IR.
//!
//! Registers become Cranelift variables (SSA values the register allocator keeps in machine
//! registers), all of type `i64` with the interpreter's register-class invariant (32-bit
//! integers zero-extended, floats as their bits). Each IR basic block becomes a Cranelift block
//! whose first act is to charge the block's fuel, exactly the amount and at the pc the
//! interpreter charges when control enters that leader, so both tiers count the same
//! instructions and run out of fuel at the same place. Every check the interpreter makes
//! (bounds, null, alignment, the heap's shadow, division, call depth, memory stack) is made
//! here too: the common case inline, the rest in a helper of [`super::runtime`].
//!
//! A compiled function is `fn(ctx, window, fp, sp, depth) -> status` (metered, with the fuel in
//! and out: [`function_signature`]): its registers' first slots (the arguments) are read from its
//! window in the register file at entry and its result written to the window's slot 0; a call stores the arguments into the callee's window, which
//! starts at the callee's base register in the caller's.

use std::collections::HashMap;

use cranelift_codegen::ir::condcodes::{FloatCC, IntCC};
use cranelift_codegen::ir::{
    AbiParam, Block, FuncRef, InstBuilder, MemFlagsData, SigRef, Signature, StackSlot,
    StackSlotData, StackSlotKind, Value, types,
};
use cranelift_frontend::{FunctionBuilder, Variable};

use super::JitError;
use super::runtime::{JitCtx, STATUS_LONGJMP, STATUS_OK, STATUS_TRAP, code};
use crate::front::check::NULL_GUARD;
use crate::program::{Program, Scalar};
use crate::vm::ir::{Cmp, FPREG, Instr, NOREG, R};

mod access;
mod analysis;
mod branch;
mod calls;
mod float;
mod int;

use access::is_access;
use analysis::{f64_registers, outside_innermost_loops};

const I8: types::Type = types::I8;
const I32: types::Type = types::I32;
const I64: types::Type = types::I64;
const F32: types::Type = types::F32;
const F64: types::Type = types::F64;

/// The helpers of [`super::runtime`], imported into the function being built.
#[derive(Debug, Clone, Copy)]
pub(crate) struct HelperRefs {
    pub trap: FuncRef,
    pub mem_check: FuncRef,
    pub mem_zero: FuncRef,
    pub mem_copy: FuncRef,
    pub intrinsic: FuncRef,
    pub import: FuncRef,
    pub setjmp: FuncRef,
    pub longjmp: FuncRef,
    pub land: FuncRef,
    pub drop_points: FuncRef,
}

/// The signature of every compiled function: `(ctx, window, fp, sp, depth) -> status`.
/// A compiled function's signature: `(ctx, window, fp, sp, depth) -> status`; metered, the fuel
/// goes in and comes back in registers: `(ctx, window, fp, sp, depth, fuel) -> (status, fuel)`
/// (the fuel returned counts when the status is OK; otherwise `JitCtx::fuel` holds it).
pub(crate) fn function_signature(sig: &mut Signature, metered: bool) {
    for t in [I64, I64, I64, I64, I32] {
        sig.params.push(AbiParam::new(t));
    }
    sig.returns.push(AbiParam::new(I32));
    if metered {
        sig.params.push(AbiParam::new(I64));
        sig.returns.push(AbiParam::new(I64));
    }
}

fn trusted() -> MemFlagsData {
    MemFlagsData::trusted()
}

fn off(field: usize) -> i32 {
    field as i32
}

fn int_cc(c: Cmp) -> IntCC {
    match c {
        Cmp::Eq => IntCC::Equal,
        Cmp::Ne => IntCC::NotEqual,
        Cmp::LtS => IntCC::SignedLessThan,
        Cmp::LeS => IntCC::SignedLessThanOrEqual,
        Cmp::GtS => IntCC::SignedGreaterThan,
        Cmp::GeS => IntCC::SignedGreaterThanOrEqual,
        Cmp::LtU => IntCC::UnsignedLessThan,
        Cmp::LeU => IntCC::UnsignedLessThanOrEqual,
        Cmp::GtU => IntCC::UnsignedGreaterThan,
        Cmp::GeU => IntCC::UnsignedGreaterThanOrEqual,
    }
}

fn float_cc(c: Cmp) -> FloatCC {
    match c {
        Cmp::Eq => FloatCC::Equal,
        Cmp::Ne => FloatCC::NotEqual,
        Cmp::LtS | Cmp::LtU => FloatCC::LessThan,
        Cmp::LeS | Cmp::LeU => FloatCC::LessThanOrEqual,
        Cmp::GtS | Cmp::GtU => FloatCC::GreaterThan,
        Cmp::GeS | Cmp::GeU => FloatCC::GreaterThanOrEqual,
    }
}

/// The kind of an integer binary operation on 32-bit registers.
#[derive(Clone, Copy)]
enum Op {
    Add,
    Sub,
    Mul,
    And,
    Or,
    Xor,
    Shl,
    ShrS,
    ShrU,
}

/// The function being translated.
pub(crate) struct FnTranslator<'a> {
    pub b: FunctionBuilder<'a>,
    pub prog: &'a Program,
    pub fid: u32,
    pub metered: bool,
    pub helpers: HelperRefs,
    /// The compiled functions this function calls, by function index.
    pub callees: HashMap<u32, FuncRef>,
    /// The signature of compiled functions, for calls through the function table.
    pub fn_sig: SigRef,
    regs: Vec<Variable>,
    fuel: Variable,
    /// The heap as the inline access check reads it (`Heap::low`, the end of memory, the
    /// shadow map), re-read after every call that may allocate.
    granule_top: Variable,
    granules: Variable,
    shadow: Variable,
    ctx: Value,
    win: Value,
    fp: Value,
    sp: Value,
    depth: Value,
    /// The fuel parameter of a metered function.
    fuel_in: Value,
    mem: Value,
    leaders: HashMap<u32, Block>,
    trap_exit: Block,
    propagate: Block,
    unwind: Block,
    /// `(leader after the setjmp, its register)` of each `SetJmp`.
    landings: Vec<(u32, R)>,
    has_setjmp: bool,
    /// The registers kept as `f64` variables (those used mostly by double arithmetic).
    f64_regs: Vec<bool>,
    /// Whether the function makes a scalar access that may reach the heap (else the heap's
    /// bounds are never read).
    uses_heap: bool,
    /// The stack slot [`Self::anchor`] stores to, made at its first use.
    anchor_slot: Option<StackSlot>,
    /// Per instruction (from the function's first): whether it lies outside every innermost
    /// loop ([`analysis::outside_innermost_loops`]), where a division is worth anchoring.
    anchored: Vec<bool>,
    /// The function's first instruction.
    start: u32,
}

impl std::fmt::Debug for FnTranslator<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FnTranslator")
            .field("fid", &self.fid)
            .finish()
    }
}

impl<'a> FnTranslator<'a> {
    /// Starts the function `fid`: its entry block, variables and exit blocks.
    pub fn new(
        mut b: FunctionBuilder<'a>,
        prog: &'a Program,
        fid: u32,
        metered: bool,
        helpers: HelperRefs,
        callees: HashMap<u32, FuncRef>,
        fn_sig: SigRef,
    ) -> Self {
        let entry = b.create_block();
        b.append_block_params_for_function_params(entry);
        b.switch_to_block(entry);
        let p = b.block_params(entry).to_vec();
        let fuel = b.declare_var(I64);
        let granule_top = b.declare_var(I64);
        let granules = b.declare_var(I64);
        let shadow = b.declare_var(I64);
        let trap_exit = b.create_block();
        let propagate = b.create_block();
        let unwind = b.create_block();
        b.set_cold_block(trap_exit);
        b.set_cold_block(propagate);
        b.set_cold_block(unwind);
        b.append_block_param(propagate, I32);
        b.append_block_param(unwind, I32);
        let flags = trusted().with_readonly();
        let mem = b
            .ins()
            .load(I64, flags, p[0], off(std::mem::offset_of!(JitCtx, mem)));
        FnTranslator {
            b,
            prog,
            fid,
            metered,
            helpers,
            callees,
            fn_sig,
            regs: Vec::new(),
            fuel,
            granule_top,
            granules,
            shadow,
            ctx: p[0],
            win: p[1],
            fp: p[2],
            sp: p[3],
            depth: p[4],
            fuel_in: p.get(5).copied().unwrap_or(p[4]),
            mem,
            leaders: HashMap::new(),
            trap_exit,
            propagate,
            unwind,
            landings: Vec::new(),
            has_setjmp: false,
            uses_heap: true,
            f64_regs: Vec::new(),
            anchor_slot: None,
            anchored: Vec::new(),
            start: 0,
        }
    }

    fn is_f64(&self, r: R) -> bool {
        self.f64_regs.get(r as usize).copied().unwrap_or(false)
    }
    fn var(&mut self, r: R) -> Variable {
        while self.regs.len() <= r as usize {
            let ty = if self.is_f64(self.regs.len() as R) {
                F64
            } else {
                I64
            };
            let v = self.b.declare_var(ty);
            self.regs.push(v);
        }
        self.regs[r as usize]
    }
    /// The register's variable as it is (`i64`, or `f64` for a double register).
    fn raw(&mut self, r: R) -> Value {
        let v = self.var(r);
        self.b.use_var(v)
    }
    fn get(&mut self, r: R) -> Value {
        let x = self.raw(r);
        if self.is_f64(r) {
            self.b.ins().bitcast(I64, MemFlagsData::new(), x)
        } else {
            x
        }
    }
    fn set(&mut self, r: R, x: Value) {
        let x = if self.is_f64(r) {
            self.b.ins().bitcast(F64, MemFlagsData::new(), x)
        } else {
            x
        };
        let v = self.var(r);
        self.b.def_var(v, x);
    }
    /// Copies register `a` into `d`, converting only between a double and an integer variable.
    fn mov(&mut self, d: R, a: R) {
        if self.is_f64(d) == self.is_f64(a) {
            let x = self.raw(a);
            let v = self.var(d);
            self.b.def_var(v, x);
        } else {
            let x = self.get(a);
            self.set(d, x);
        }
    }
    fn get32(&mut self, r: R) -> Value {
        let x = self.get(r);
        self.b.ins().ireduce(I32, x)
    }
    fn set32(&mut self, r: R, x: Value) {
        let x = self.b.ins().uextend(I64, x);
        self.set(r, x);
    }
    fn getf32(&mut self, r: R) -> Value {
        let x = self.get32(r);
        self.b.ins().bitcast(F32, MemFlagsData::new(), x)
    }
    fn setf32(&mut self, r: R, x: Value) {
        let x = self.b.ins().bitcast(I32, MemFlagsData::new(), x);
        self.set32(r, x);
    }
    fn getf64(&mut self, r: R) -> Value {
        if self.is_f64(r) {
            return self.raw(r);
        }
        let x = self.get(r);
        self.b.ins().bitcast(F64, MemFlagsData::new(), x)
    }
    fn setf64(&mut self, r: R, x: Value) {
        if self.is_f64(r) {
            let v = self.var(r);
            self.b.def_var(v, x);
            return;
        }
        let x = self.b.ins().bitcast(I64, MemFlagsData::new(), x);
        self.set(r, x);
    }
    fn set_bool(&mut self, r: R, c: Value) {
        let x = self.b.ins().uextend(I64, c);
        self.set(r, x);
    }
    fn k64(&mut self, v: i64) -> Value {
        self.b.ins().iconst(I64, v)
    }
    fn k32(&mut self, v: i32) -> Value {
        self.b.ins().iconst(I32, i64::from(v))
    }

    /// Address of register `r`'s slot in this function's window.
    fn slot(&mut self, r: R) -> Value {
        self.b.ins().iadd_imm_s(self.win, i64::from(r) * 8)
    }
    fn store_reg(&mut self, r: R) {
        let x = self.raw(r);
        self.b
            .ins()
            .store(trusted(), x, self.win, off(usize::from(r) * 8));
    }
    fn load_reg(&mut self, r: R) {
        let ty = if self.is_f64(r) { F64 } else { I64 };
        let x = self
            .b
            .ins()
            .load(ty, trusted(), self.win, off(usize::from(r) * 8));
        let v = self.var(r);
        self.b.def_var(v, x);
    }
    fn store_fuel(&mut self) {
        if self.metered {
            let f = self.b.use_var(self.fuel);
            self.b.ins().store(
                trusted(),
                f,
                self.ctx,
                off(std::mem::offset_of!(JitCtx, fuel)),
            );
        }
    }
    fn load_fuel(&mut self) {
        if self.metered {
            let f = self.b.ins().load(
                I64,
                trusted(),
                self.ctx,
                off(std::mem::offset_of!(JitCtx, fuel)),
            );
            self.b.def_var(self.fuel, f);
        }
    }

    /// Reads the heap's granule bounds and shadow map (`JitCtx::granule_top` and after), after
    /// an allocation may have moved them.
    fn load_heap(&mut self) {
        if !self.uses_heap {
            return;
        }
        for (var, at) in [
            (self.granule_top, std::mem::offset_of!(JitCtx, granule_top)),
            (self.granules, std::mem::offset_of!(JitCtx, granules)),
            (self.shadow, std::mem::offset_of!(JitCtx, shadow)),
        ] {
            let v = self.b.ins().load(I64, trusted(), self.ctx, off(at));
            self.b.def_var(var, v);
        }
    }

    /// Continues in a new block when `ok` holds; otherwise records trap `code` at `pc` (with
    /// operands `a`, `b`) and leaves the function.
    fn trap_unless(&mut self, ok: Value, code: u32, pc: u32, a: Value, b: Value) {
        let cont = self.b.create_block();
        let cold = self.b.create_block();
        self.b.set_cold_block(cold);
        self.b.ins().brif(ok, cont, &[], cold, &[]);
        self.b.switch_to_block(cold);
        self.call_trap(code, pc, a, b);
        self.b.switch_to_block(cont);
    }
    /// Records trap `code` at `pc` and leaves the function (the current block ends).
    fn call_trap(&mut self, code: u32, pc: u32, a: Value, b: Value) {
        let c = self.b.ins().iconst(I32, i64::from(code));
        let p = self.b.ins().iconst(I32, i64::from(pc));
        self.b
            .ins()
            .call(self.helpers.trap, &[self.ctx, c, p, a, b]);
        if code == code::BUDGET {
            let z = self.k64(0);
            self.b.def_var(self.fuel, z);
        }
        self.b.ins().jump(self.trap_exit, &[]);
    }
    fn trap_if_not(&mut self, ok: Value, code: u32, pc: u32) {
        let z = self.k64(0);
        self.trap_unless(ok, code, pc, z, z);
    }
    /// Continues when a helper's status is [`STATUS_OK`], else leaves with the trap it recorded.
    fn check_status(&mut self, st: Value) {
        let cont = self.b.create_block();
        self.b.ins().brif(st, self.trap_exit, &[], cont, &[]);
        self.b.switch_to_block(cont);
    }

    fn error(&self, pc: u32, what: &str) -> JitError {
        JitError::Unsupported {
            function: self
                .prog
                .funcs
                .get(self.fid as usize)
                .map(|f| f.name.clone())
                .unwrap_or_default(),
            pc,
            what: what.to_string(),
        }
    }

    /// Translates the function's code `[start, end)`.
    pub fn translate(
        mut self,
        start: u32,
        end: u32,
        frontend: cranelift_codegen::isa::TargetFrontendConfig,
    ) -> Result<(), JitError> {
        let prog = self.prog;
        let code = prog
            .code
            .get(start as usize..end as usize)
            .ok_or_else(|| self.error(start, "code range"))?;
        // Leaders: the entry, branch targets, and what follows a block's end.
        let mut lead = vec![false; code.len() + 1];
        lead[0] = true;
        for (k, ins) in code.iter().enumerate() {
            let pc = start + k as u32;
            if let Some(t) = ins.target() {
                if t < start || t >= end {
                    return Err(self.error(pc, "a branch out of its function"));
                }
                lead[(t - start) as usize] = true;
            }
            if ins.ends_block() {
                lead[k + 1] = true;
            }
            if matches!(ins, Instr::SetJmp(_)) {
                self.has_setjmp = true;
            }
        }
        self.uses_heap = code.iter().any(is_access);
        self.f64_regs = f64_registers(code);
        self.anchored = outside_innermost_loops(code, start);
        self.start = start;
        for (k, &l) in lead.iter().enumerate().take(code.len()) {
            let pc = start + k as u32;
            let fuel = prog.fuel.get(pc as usize).copied().unwrap_or(0);
            if l {
                let blk = self.b.create_block();
                self.leaders.insert(pc, blk);
            } else if fuel > 0 {
                return Err(self.error(pc, "fuel charged at an instruction that leads no block"));
            }
        }
        // Entry: the arguments from the window.
        let fi = prog
            .funcs
            .get(self.fid as usize)
            .ok_or_else(|| self.error(start, "function"))?;
        for k in 0..fi.params.len() {
            self.load_reg(k as R);
        }
        if self.metered {
            self.b.def_var(self.fuel, self.fuel_in);
        }
        self.load_heap();
        self.jump_to(start)?;
        let mut open = false;
        for (k, ins) in code.iter().enumerate() {
            let pc = start + k as u32;
            if let Some(&blk) = self.leaders.get(&pc) {
                if open {
                    self.b.ins().jump(blk, &[]);
                }
                self.b.switch_to_block(blk);
                let cost = prog.fuel.get(pc as usize).copied().unwrap_or(0);
                if self.metered && cost > 0 {
                    self.charge(cost, pc);
                }
                open = true;
            }
            if !open {
                return Err(self.error(pc, "unreachable code after the end of a block"));
            }
            self.instr(*ins, pc)?;
            open = !ins.ends_block();
        }
        if open {
            let z = self.k64(0);
            self.call_trap(u32::MAX, end, z, z);
        }
        self.finish_exits()?;
        self.b.seal_all_blocks();
        self.b.finalize(frontend);
        Ok(())
    }

    /// Charges `n` for the block entered at `pc`, or traps there when the fuel is short.
    fn charge(&mut self, n: u32, pc: u32) {
        let f = self.b.use_var(self.fuel);
        let ok = self
            .b
            .ins()
            .icmp_imm_u(IntCC::UnsignedGreaterThanOrEqual, f, i64::from(n));
        let z = self.k64(0);
        self.trap_unless(ok, code::BUDGET, pc, z, z);
        let left = self.b.ins().iadd_imm_s(f, -i64::from(n));
        self.b.def_var(self.fuel, left);
    }

    fn instr(&mut self, ins: Instr, pc: u32) -> Result<(), JitError> {
        use Instr as I;
        match ins {
            I::Fuel(n) => {
                // The leader that follows charges the same amount.
                let next = self.prog.fuel.get(pc as usize + 1).copied().unwrap_or(0);
                if next != n {
                    return Err(self.error(pc, "a Fuel instruction unlike its block's fuel"));
                }
            }
            I::Mov(d, a) => self.mov(d, a),
            I::ConstI32(d, k) => {
                let x = self.k64(i64::from(k as u32));
                self.set(d, x);
            }
            I::ConstI64(d, k) => {
                let v = self.prog.consts.get(k as usize).copied().unwrap_or(0);
                if self.is_f64(d) {
                    let x = self.b.ins().f64const(f64::from_bits(v));
                    self.setf64(d, x);
                } else {
                    let x = self.k64(v as i64);
                    self.set(d, x);
                }
            }
            I::AddI32(d, a, b) => self.bin32r(d, a, b, Op::Add),
            I::SubI32(d, a, b) => self.bin32r(d, a, b, Op::Sub),
            I::MulI32(d, a, b) => self.bin32r(d, a, b, Op::Mul),
            I::AndI32(d, a, b) => self.bin32r(d, a, b, Op::And),
            I::OrI32(d, a, b) => self.bin32r(d, a, b, Op::Or),
            I::XorI32(d, a, b) => self.bin32r(d, a, b, Op::Xor),
            I::ShlI32(d, a, b) => self.bin32r(d, a, b, Op::Shl),
            I::ShrSI32(d, a, b) => self.bin32r(d, a, b, Op::ShrS),
            I::ShrUI32(d, a, b) => self.bin32r(d, a, b, Op::ShrU),
            I::DivSI32(d, a, b)
            | I::RemSI32(d, a, b)
            | I::DivUI32(d, a, b)
            | I::RemUI32(d, a, b) => {
                let (x, y) = (self.get32(a), self.get32(b));
                let signed = matches!(ins, I::DivSI32(..) | I::RemSI32(..));
                let rem = matches!(ins, I::RemSI32(..) | I::RemUI32(..));
                self.divide(d, x, y, I32, signed, rem, pc);
            }
            I::AddI32Imm(d, a, k) => self.bin32k(d, a, k, Op::Add),
            I::MulI32Imm(d, a, k) => self.bin32k(d, a, k, Op::Mul),
            I::AndI32Imm(d, a, k) => self.bin32k(d, a, k, Op::And),
            I::OrI32Imm(d, a, k) => self.bin32k(d, a, k, Op::Or),
            I::XorI32Imm(d, a, k) => self.bin32k(d, a, k, Op::Xor),
            I::ShlI32Imm(d, a, k) => self.bin32k(d, a, k, Op::Shl),
            I::ShrSI32Imm(d, a, k) => self.bin32k(d, a, k, Op::ShrS),
            I::ShrUI32Imm(d, a, k) => self.bin32k(d, a, k, Op::ShrU),
            I::RSubI32Imm(d, a, k) => {
                let x = self.get32(a);
                let y = self.k32(k);
                self.bin32(d, y, x, Op::Sub);
            }
            I::DivSI32Imm(d, a, k) => self.divide_k(d, a, k, true, false, pc),
            I::RemSI32Imm(d, a, k) => self.divide_k(d, a, k, true, true, pc),
            I::DivUI32Imm(d, a, k) => self.divide_k(d, a, k, false, false, pc),
            I::RemUI32Imm(d, a, k) => self.divide_k(d, a, k, false, true, pc),
            I::CmpI32(c, d, a, b) => {
                let (x, y) = (self.get32(a), self.get32(b));
                let r = self.b.ins().icmp(int_cc(c), x, y);
                self.set_bool(d, r);
            }
            I::CmpI32Imm(c, d, a, k) => {
                let x = self.get32(a);
                let r = self.b.ins().icmp_imm_s(int_cc(c), x, i64::from(k));
                self.set_bool(d, r);
            }
            I::NegI32(d, a) => {
                let x = self.get32(a);
                let r = self.b.ins().ineg(x);
                self.set32(d, r);
            }
            I::NotI32(d, a) => {
                let x = self.get32(a);
                let r = self.b.ins().bnot(x);
                self.set32(d, r);
            }

            I::AddI64(d, a, b) => self.bin64r(d, a, b, Op::Add),
            I::SubI64(d, a, b) => self.bin64r(d, a, b, Op::Sub),
            I::MulI64(d, a, b) => self.bin64r(d, a, b, Op::Mul),
            I::AndI64(d, a, b) => self.bin64r(d, a, b, Op::And),
            I::OrI64(d, a, b) => self.bin64r(d, a, b, Op::Or),
            I::XorI64(d, a, b) => self.bin64r(d, a, b, Op::Xor),
            I::ShlI64(d, a, b) => self.bin64r(d, a, b, Op::Shl),
            I::ShrSI64(d, a, b) => self.bin64r(d, a, b, Op::ShrS),
            I::ShrUI64(d, a, b) => self.bin64r(d, a, b, Op::ShrU),
            I::DivSI64(d, a, b)
            | I::RemSI64(d, a, b)
            | I::DivUI64(d, a, b)
            | I::RemUI64(d, a, b) => {
                let (x, y) = (self.get(a), self.get(b));
                let signed = matches!(ins, I::DivSI64(..) | I::RemSI64(..));
                let rem = matches!(ins, I::RemSI64(..) | I::RemUI64(..));
                self.divide(d, x, y, I64, signed, rem, pc);
            }
            I::AddI64Imm(d, a, k) => self.bin64k(d, a, k, Op::Add),
            I::MulI64Imm(d, a, k) => self.bin64k(d, a, k, Op::Mul),
            I::ShlI64Imm(d, a, k) => self.bin64k(d, a, k, Op::Shl),
            I::ShrSI64Imm(d, a, k) => self.bin64k(d, a, k, Op::ShrS),
            I::ShrUI64Imm(d, a, k) => self.bin64k(d, a, k, Op::ShrU),
            I::RSubI64Imm(d, a, k) => {
                let x = self.get(a);
                let y = self.k64(i64::from(k));
                self.bin64(d, y, x, Op::Sub);
            }
            I::CmpI64(c, d, a, b) => {
                let (x, y) = (self.get(a), self.get(b));
                let r = self.b.ins().icmp(int_cc(c), x, y);
                self.set_bool(d, r);
            }
            I::NegI64(d, a) => {
                let x = self.get(a);
                let r = self.b.ins().ineg(x);
                self.set(d, r);
            }
            I::NotI64(d, a) => {
                let x = self.get(a);
                let r = self.b.ins().bnot(x);
                self.set(d, r);
            }

            I::AddF32(..)
            | I::SubF32(..)
            | I::MulF32(..)
            | I::DivF32(..)
            | I::AddF64(..)
            | I::SubF64(..)
            | I::MulF64(..)
            | I::DivF64(..)
            | I::NegF32(..)
            | I::NegF64(..)
            | I::SqrtF64(..)
            | I::CmpF32(..)
            | I::CmpF64(..)
            | I::BoolF32(..)
            | I::BoolF64(..)
            | I::I32ToF32(..)
            | I::U32ToF32(..)
            | I::I64ToF32(..)
            | I::U64ToF32(..)
            | I::I32ToF64(..)
            | I::U32ToF64(..)
            | I::I64ToF64(..)
            | I::U64ToF64(..)
            | I::F32ToI32(..)
            | I::F32ToU32(..)
            | I::F64ToI32(..)
            | I::F64ToU32(..)
            | I::F32ToI64(..)
            | I::F32ToU64(..)
            | I::F64ToI64(..)
            | I::F64ToU64(..)
            | I::F32ToF64(..)
            | I::F64ToF32(..) => self.float(ins, pc),
            I::Sext8(d, a) | I::Sext16(d, a) => {
                let x = self.get32(a);
                let narrow = if matches!(ins, I::Sext8(..)) {
                    I8
                } else {
                    types::I16
                };
                let n = self.b.ins().ireduce(narrow, x);
                let r = self.b.ins().sextend(I32, n);
                self.set32(d, r);
            }
            I::Zext8(d, a) | I::Zext16(d, a) | I::Wrap32(d, a) => {
                let mask: i64 = match ins {
                    I::Zext8(..) => 0xff,
                    I::Zext16(..) => 0xffff,
                    _ => 0xffff_ffff,
                };
                let x = self.get(a);
                let r = self.b.ins().band_imm_u(x, mask);
                self.set(d, r);
            }
            I::I32ToI64(d, a) => {
                let x = self.index(a);
                self.set(d, x);
            }
            I::Bool64(d, a) => {
                let x = self.get(a);
                let r = self.b.ins().icmp_imm_u(IntCC::NotEqual, x, 0);
                self.set_bool(d, r);
            }
            I::Load8S(d, a, o) => self.load_ea(d, a, o, 1, true, pc),
            I::Load8U(d, a, o) => self.load_ea(d, a, o, 1, false, pc),
            I::Load16S(d, a, o) => self.load_ea(d, a, o, 2, true, pc),
            I::Load16U(d, a, o) => self.load_ea(d, a, o, 2, false, pc),
            I::Load32(d, a, o) => self.load_ea(d, a, o, 4, false, pc),
            I::Load64(d, a, o) => self.load_ea(d, a, o, 8, false, pc),
            I::Store8(v, a, o) => self.store_ea(v, a, o, 1, pc),
            I::Store16(v, a, o) => self.store_ea(v, a, o, 2, pc),
            I::Store32(v, a, o) => self.store_ea(v, a, o, 4, pc),
            I::Store64(v, a, o) => self.store_ea(v, a, o, 8, pc),
            I::LdIdx8S(d, i, b, n, o) => self.load_idx(d, i, b, n, o, 1, true, pc),
            I::LdIdx8U(d, i, b, n, o) => self.load_idx(d, i, b, n, o, 1, false, pc),
            I::LdIdx16S(d, i, b, n, o) => self.load_idx(d, i, b, n, o, 2, true, pc),
            I::LdIdx16U(d, i, b, n, o) => self.load_idx(d, i, b, n, o, 2, false, pc),
            I::LdIdx32(d, i, b, n, o) => self.load_idx(d, i, b, n, o, 4, false, pc),
            I::LdIdx64(d, i, b, n, o) => self.load_idx(d, i, b, n, o, 8, false, pc),
            I::StIdx8(v, i, b, n, o) => self.store_idx(v, i, b, n, o, 1, pc),
            I::StIdx16(v, i, b, n, o) => self.store_idx(v, i, b, n, o, 2, pc),
            I::StIdx32(v, i, b, n, o) => self.store_idx(v, i, b, n, o, 4, pc),
            I::StIdx64(v, i, b, n, o) => self.store_idx(v, i, b, n, o, 8, pc),
            I::LdPtr8S(d, i, b, o) => self.load_ptr(d, i, b, o, 1, true, pc),
            I::LdPtr8U(d, i, b, o) => self.load_ptr(d, i, b, o, 1, false, pc),
            I::LdPtr16S(d, i, b, o) => self.load_ptr(d, i, b, o, 2, true, pc),
            I::LdPtr16U(d, i, b, o) => self.load_ptr(d, i, b, o, 2, false, pc),
            I::LdPtr32(d, i, b, o) => self.load_ptr(d, i, b, o, 4, false, pc),
            I::LdPtr64(d, i, b, o) => self.load_ptr(d, i, b, o, 8, false, pc),
            I::StPtr8(v, i, b, o) => self.store_ptr(v, i, b, o, 1, pc),
            I::StPtr16(v, i, b, o) => self.store_ptr(v, i, b, o, 2, pc),
            I::StPtr32(v, i, b, o) => self.store_ptr(v, i, b, o, 4, pc),
            I::StPtr64(v, i, b, o) => self.store_ptr(v, i, b, o, 8, pc),
            I::LocalAddr(d, o) => {
                let r = self.b.ins().iadd_imm_u(self.fp, i64::from(o));
                self.set(d, r);
            }
            I::MemZero(a, n) => {
                let e = self.get(a);
                let nn = self.b.ins().iconst(I32, i64::from(n));
                let sp32 = self.b.ins().ireduce(I32, self.sp);
                let p = self.b.ins().iconst(I32, i64::from(pc));
                let call = self
                    .b
                    .ins()
                    .call(self.helpers.mem_zero, &[self.ctx, e, nn, sp32, p]);
                let st = self.b.inst_results(call)[0];
                self.check_status(st);
            }
            I::MemCopy(dst, src, n) => {
                let (de, se) = (self.get(dst), self.get(src));
                let nn = self.b.ins().iconst(I32, i64::from(n));
                let sp32 = self.b.ins().ireduce(I32, self.sp);
                let p = self.b.ins().iconst(I32, i64::from(pc));
                let call = self
                    .b
                    .ins()
                    .call(self.helpers.mem_copy, &[self.ctx, de, se, nn, sp32, p]);
                let st = self.b.inst_results(call)[0];
                self.check_status(st);
            }
            I::BoundsCheckI32(d, a, len) => {
                let ix = self.index(a);
                let ok = self
                    .b
                    .ins()
                    .icmp_imm_u(IntCC::UnsignedLessThan, ix, i64::from(len));
                let l = self.k64(i64::from(len));
                self.trap_unless(ok, code::INDEX, pc, ix, l);
                self.set(d, ix);
            }
            I::BoundsCheck(a, len) => {
                let ix = self.get(a);
                let ok = self
                    .b
                    .ins()
                    .icmp_imm_u(IntCC::UnsignedLessThan, ix, i64::from(len));
                let l = self.k64(i64::from(len));
                self.trap_unless(ok, code::INDEX, pc, ix, l);
            }

            I::Jmp(t) => self.jump_to(t)?,
            I::BrIf(c, t) | I::BrIfNot(c, t) => {
                let x = self.get32(c);
                let cc = if matches!(ins, I::BrIf(..)) {
                    IntCC::NotEqual
                } else {
                    IntCC::Equal
                };
                let cond = self.b.ins().icmp_imm_u(cc, x, 0);
                self.branch(cond, t, pc)?;
            }
            I::BrCmpI32(c, a, b, t, _) => self.br_cmp32(int_cc(c), a, None, b, t, pc)?,
            I::BrEqI32(a, b, t, _) => self.br_cmp32(IntCC::Equal, a, None, b, t, pc)?,
            I::BrNeI32(a, b, t, _) => self.br_cmp32(IntCC::NotEqual, a, None, b, t, pc)?,
            I::BrLtSI32(a, b, t, _) => self.br_cmp32(IntCC::SignedLessThan, a, None, b, t, pc)?,
            I::BrLeSI32(a, b, t, _) => {
                self.br_cmp32(IntCC::SignedLessThanOrEqual, a, None, b, t, pc)?
            }
            I::BrGtSI32(a, b, t, _) => {
                self.br_cmp32(IntCC::SignedGreaterThan, a, None, b, t, pc)?
            }
            I::BrGeSI32(a, b, t, _) => {
                self.br_cmp32(IntCC::SignedGreaterThanOrEqual, a, None, b, t, pc)?
            }
            I::BrCmpI32Imm(c, a, k, t, _) => self.br_imm(int_cc(c), a, k, t, pc)?,
            I::BrEqI32Imm(a, k, t, _) => self.br_imm(IntCC::Equal, a, k, t, pc)?,
            I::BrNeI32Imm(a, k, t, _) => self.br_imm(IntCC::NotEqual, a, k, t, pc)?,
            I::BrLtSI32Imm(a, k, t, _) => self.br_imm(IntCC::SignedLessThan, a, k, t, pc)?,
            I::BrLeSI32Imm(a, k, t, _) => self.br_imm(IntCC::SignedLessThanOrEqual, a, k, t, pc)?,
            I::BrGtSI32Imm(a, k, t, _) => self.br_imm(IntCC::SignedGreaterThan, a, k, t, pc)?,
            I::BrGeSI32Imm(a, k, t, _) => {
                self.br_imm(IntCC::SignedGreaterThanOrEqual, a, k, t, pc)?
            }
            I::Call(f, b) => self.call(Some(f), 0, b, pc)?,
            I::CallInd(f, b) => self.call(None, f, b, pc)?,
            I::CallImport(i, b) => {
                let n = self
                    .prog
                    .import_sigs
                    .get(i as usize)
                    .map_or(0, |(ps, _)| ps.len());
                for k in 0..n {
                    self.store_reg(b + k as R);
                }
                let w = self.slot(b);
                let ii = self.b.ins().iconst(I32, i64::from(i));
                let p = self.b.ins().iconst(I32, i64::from(pc));
                let call = self
                    .b
                    .ins()
                    .call(self.helpers.import, &[self.ctx, ii, w, p]);
                let st = self.b.inst_results(call)[0];
                self.check_status(st);
                self.load_reg(b);
            }
            I::CallIntr(id, b, n) => {
                for k in 0..n {
                    self.store_reg(b + k);
                }
                let w = self.slot(b);
                let idv = self.b.ins().iconst(I32, i64::from(id));
                let nn = self.b.ins().iconst(I32, i64::from(n));
                let sp32 = self.b.ins().ireduce(I32, self.sp);
                let p = self.b.ins().iconst(I32, i64::from(pc));
                let call = self
                    .b
                    .ins()
                    .call(self.helpers.intrinsic, &[self.ctx, idv, w, nn, sp32, p]);
                let st = self.b.inst_results(call)[0];
                self.check_status(st);
                self.load_heap();
                self.load_reg(b);
            }
            I::SetJmp(b) => self.setjmp(b, pc)?,
            I::LongJmp(b) => self.longjmp(b, pc),
            I::Ret(a) => {
                let x = self.get(a);
                self.ret(x);
            }
            I::RetVoid => {
                let z = self.k64(0);
                self.ret(z);
            }
        }
        Ok(())
    }
}
