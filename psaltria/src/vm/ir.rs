//! The register IR executed by the VM: compact typed instructions over a
//! per-call register window (`u64` slots) and the instance's linear memory.
//!
//! Register-class invariant: a 32-bit integer register always holds its value
//! zero-extended to 64 bits (sub-int types are kept sign/zero-extended within
//! the low 32 bits); f32 registers hold the f32 bits, f64 registers the f64 bits.

/// Register index within a frame window.
pub type R = u16;
/// Address-operand sentinel: absolute address (base 0).
pub const NOREG: R = u16::MAX;
/// Address-operand sentinel: frame-pointer relative.
pub const FPREG: R = u16::MAX - 1;

/// Comparison condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Cmp {
    Eq,
    Ne,
    LtS,
    LeS,
    GtS,
    GeS,
    LtU,
    LeU,
    GtU,
    GeU,
}

impl Cmp {
    /// The condition that is true exactly when `self` is false (integers only).
    pub fn negate(self) -> Cmp {
        match self {
            Cmp::Eq => Cmp::Ne,
            Cmp::Ne => Cmp::Eq,
            Cmp::LtS => Cmp::GeS,
            Cmp::LeS => Cmp::GtS,
            Cmp::GtS => Cmp::LeS,
            Cmp::GeS => Cmp::LtS,
            Cmp::LtU => Cmp::GeU,
            Cmp::LeU => Cmp::GtU,
            Cmp::GtU => Cmp::LeU,
            Cmp::GeU => Cmp::LtU,
        }
    }
}

/// The fuel of the two blocks a conditional branch can enter: `taken` (its target) and `fall`
/// (the next instruction). [`BranchFuel::TABLE`] (either half `u16::MAX`) means: look the cost up
/// in the program's fuel table (blocks of 65 535 instructions or more).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BranchFuel {
    pub taken: u16,
    pub fall: u16,
}

impl BranchFuel {
    /// Both costs come from the fuel table.
    pub const TABLE: BranchFuel = BranchFuel {
        taken: u16::MAX,
        fall: u16::MAX,
    };

    /// Embeds the two costs where they fit.
    pub fn new(taken: u32, fall: u32) -> BranchFuel {
        let fit = |n: u32| u16::try_from(n).unwrap_or(u16::MAX);
        BranchFuel {
            taken: fit(taken),
            fall: fit(fall),
        }
    }

    /// Sets the costs of a fused compare-and-branch instruction; other instructions are left.
    pub fn embed(ins: &mut Instr, taken: u32, fall: u32) {
        let f = BranchFuel::new(taken, fall);
        match ins {
            Instr::BrCmpI32(_, _, _, _, x)
            | Instr::BrCmpI32Imm(_, _, _, _, x)
            | Instr::BrEqI32(_, _, _, x)
            | Instr::BrNeI32(_, _, _, x)
            | Instr::BrLtSI32(_, _, _, x)
            | Instr::BrLeSI32(_, _, _, x)
            | Instr::BrGtSI32(_, _, _, x)
            | Instr::BrGeSI32(_, _, _, x)
            | Instr::BrEqI32Imm(_, _, _, x)
            | Instr::BrNeI32Imm(_, _, _, x)
            | Instr::BrLtSI32Imm(_, _, _, x)
            | Instr::BrLeSI32Imm(_, _, _, x)
            | Instr::BrGtSI32Imm(_, _, _, x)
            | Instr::BrGeSI32Imm(_, _, _, x) => *x = f,
            _ => {}
        }
    }
}

/// One IR instruction. Operand order: destination first.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(missing_docs)]
pub enum Instr {
    /// Charge the fuel of the basic block that starts here.
    Fuel(u32),
    Mov(R, R),
    ConstI32(R, i32),
    /// Load 64-bit constant from the program's constant pool.
    ConstI64(R, u32),

    AddI32(R, R, R),
    SubI32(R, R, R),
    MulI32(R, R, R),
    DivSI32(R, R, R),
    DivUI32(R, R, R),
    RemSI32(R, R, R),
    RemUI32(R, R, R),
    AndI32(R, R, R),
    OrI32(R, R, R),
    XorI32(R, R, R),
    ShlI32(R, R, R),
    ShrSI32(R, R, R),
    ShrUI32(R, R, R),
    AddI32Imm(R, R, i32),
    /// dst = imm − src.
    RSubI32Imm(R, R, i32),
    /// Division and remainder by a constant that is neither 0 nor −1 (never trap).
    DivSI32Imm(R, R, i32),
    DivUI32Imm(R, R, i32),
    RemSI32Imm(R, R, i32),
    RemUI32Imm(R, R, i32),
    MulI32Imm(R, R, i32),
    AndI32Imm(R, R, i32),
    OrI32Imm(R, R, i32),
    XorI32Imm(R, R, i32),
    ShlI32Imm(R, R, i32),
    ShrSI32Imm(R, R, i32),
    ShrUI32Imm(R, R, i32),
    CmpI32(Cmp, R, R, R),
    CmpI32Imm(Cmp, R, R, i32),
    NegI32(R, R),
    NotI32(R, R),

    AddI64(R, R, R),
    SubI64(R, R, R),
    MulI64(R, R, R),
    DivSI64(R, R, R),
    DivUI64(R, R, R),
    RemSI64(R, R, R),
    RemUI64(R, R, R),
    AndI64(R, R, R),
    OrI64(R, R, R),
    XorI64(R, R, R),
    ShlI64(R, R, R),
    ShrSI64(R, R, R),
    ShrUI64(R, R, R),
    AddI64Imm(R, R, i32),
    /// dst = imm (sign-extended) − src.
    RSubI64Imm(R, R, i32),
    ShlI64Imm(R, R, i32),
    ShrSI64Imm(R, R, i32),
    ShrUI64Imm(R, R, i32),
    MulI64Imm(R, R, i32),
    CmpI64(Cmp, R, R, R),
    NegI64(R, R),
    NotI64(R, R),

    AddF32(R, R, R),
    SubF32(R, R, R),
    MulF32(R, R, R),
    DivF32(R, R, R),
    NegF32(R, R),
    CmpF32(Cmp, R, R, R),
    AddF64(R, R, R),
    SubF64(R, R, R),
    MulF64(R, R, R),
    DivF64(R, R, R),
    NegF64(R, R),
    CmpF64(Cmp, R, R, R),
    /// `sqrt` of an f64 (correctly rounded, like the intrinsic it replaces).
    SqrtF64(R, R),

    Sext8(R, R),
    Sext16(R, R),
    Zext8(R, R),
    Zext16(R, R),
    /// Truncate to the low 32 bits (i64 → i32 class).
    Wrap32(R, R),
    /// Sign-extend low 32 bits to 64.
    I32ToI64(R, R),
    Bool64(R, R),
    BoolF32(R, R),
    BoolF64(R, R),
    I32ToF32(R, R),
    U32ToF32(R, R),
    I64ToF32(R, R),
    U64ToF32(R, R),
    I32ToF64(R, R),
    U32ToF64(R, R),
    I64ToF64(R, R),
    U64ToF64(R, R),
    F32ToI32(R, R),
    F32ToU32(R, R),
    F32ToI64(R, R),
    F32ToU64(R, R),
    F64ToI32(R, R),
    F64ToU32(R, R),
    F64ToI64(R, R),
    F64ToU64(R, R),
    F32ToF64(R, R),
    F64ToF32(R, R),

    /// dst, address register (or NOREG/FPREG), offset
    Load8S(R, R, i32),
    Load8U(R, R, i32),
    Load16S(R, R, i32),
    Load16U(R, R, i32),
    Load32(R, R, i32),
    Load64(R, R, i32),
    /// value, address register (or NOREG/FPREG), offset
    Store8(R, R, i32),
    Store16(R, R, i32),
    Store32(R, R, i32),
    Store64(R, R, i32),
    /// Bounds-checked indexed access to an array of scalars (a subscript fused with its check):
    /// dst/value, index register (an `int`, sign-extended), base (register or NOREG/FPREG),
    /// length, offset; address = base + offset + index × access size; trap unless
    /// 0 <= index < length.
    LdIdx8S(R, R, R, u32, i32),
    LdIdx8U(R, R, R, u32, i32),
    LdIdx16S(R, R, R, u32, i32),
    LdIdx16U(R, R, R, u32, i32),
    LdIdx32(R, R, R, u32, i32),
    LdIdx64(R, R, R, u32, i32),
    StIdx8(R, R, R, u32, i32),
    StIdx16(R, R, R, u32, i32),
    StIdx32(R, R, R, u32, i32),
    StIdx64(R, R, R, u32, i32),
    /// Indexed access through a pointer (`p[i]` with `p` a pointer, `i` an `int`: the
    /// subscript's sign extension, scaling and addition fused into the access): dst/value, index
    /// register (sign-extended), base (register or NOREG/FPREG), offset; address = base + offset +
    /// index × access size, checked as every access is.
    LdPtr8S(R, R, R, i32),
    LdPtr8U(R, R, R, i32),
    LdPtr16S(R, R, R, i32),
    LdPtr16U(R, R, R, i32),
    LdPtr32(R, R, R, i32),
    LdPtr64(R, R, R, i32),
    StPtr8(R, R, R, i32),
    StPtr16(R, R, R, i32),
    StPtr32(R, R, R, i32),
    StPtr64(R, R, R, i32),
    /// `setjmp(env)`: the `jmp_buf` address in the register, the result (0, or `longjmp`'s value)
    /// into it. Ends its block, so that a `longjmp` lands on a block leader.
    SetJmp(R),
    /// `longjmp(env, val)`: the `jmp_buf` address in the register, the value in the next.
    LongJmp(R),
    /// dst = frame pointer + offset
    LocalAddr(R, u32),
    MemZero(R, u32),
    MemCopy(R, R, u32),
    /// Trap unless 0 <= idx < len.
    BoundsCheck(R, u32),
    /// dst = sign-extended 32-bit index src; trap unless 0 <= index < len.
    BoundsCheckI32(R, R, u32),

    Jmp(u32),
    BrIf(R, u32),
    BrIfNot(R, u32),
    /// Fused compare-and-branch forms carry the fuel of the two blocks they can enter (a
    /// [`BranchFuel`]), so metering them reads no table.
    BrCmpI32(Cmp, R, R, u32, BranchFuel),
    BrCmpI32Imm(Cmp, R, i32, u32, BranchFuel),
    /// Condition-specialised forms of `BrCmpI32` / `BrCmpI32Imm` (one dispatch, no second
    /// jump on the condition); built by [`Instr::br_cmp_i32`] / [`Instr::br_cmp_i32_imm`].
    BrEqI32(R, R, u32, BranchFuel),
    BrNeI32(R, R, u32, BranchFuel),
    BrLtSI32(R, R, u32, BranchFuel),
    BrLeSI32(R, R, u32, BranchFuel),
    BrGtSI32(R, R, u32, BranchFuel),
    BrGeSI32(R, R, u32, BranchFuel),
    BrEqI32Imm(R, i32, u32, BranchFuel),
    BrNeI32Imm(R, i32, u32, BranchFuel),
    BrLtSI32Imm(R, i32, u32, BranchFuel),
    BrLeSI32Imm(R, i32, u32, BranchFuel),
    BrGtSI32Imm(R, i32, u32, BranchFuel),
    BrGeSI32Imm(R, i32, u32, BranchFuel),
    /// Call function, arguments in `base..`; result lands in `base`.
    Call(u32, R),
    CallImport(u32, R),
    /// intrinsic id, base, argument count
    CallIntr(u16, R, u16),
    /// function-pointer register, base
    CallInd(R, R),
    Ret(R),
    RetVoid,
}

macro_rules! branch_targets {
    ($s:expr, $t:ident => $e:expr, $other:expr) => {
        match $s {
            Instr::Jmp($t)
            | Instr::BrIf(_, $t)
            | Instr::BrIfNot(_, $t)
            | Instr::BrCmpI32(_, _, _, $t, _)
            | Instr::BrCmpI32Imm(_, _, _, $t, _)
            | Instr::BrEqI32(_, _, $t, _)
            | Instr::BrNeI32(_, _, $t, _)
            | Instr::BrLtSI32(_, _, $t, _)
            | Instr::BrLeSI32(_, _, $t, _)
            | Instr::BrGtSI32(_, _, $t, _)
            | Instr::BrGeSI32(_, _, $t, _)
            | Instr::BrEqI32Imm(_, _, $t, _)
            | Instr::BrNeI32Imm(_, _, $t, _)
            | Instr::BrLtSI32Imm(_, _, $t, _)
            | Instr::BrLeSI32Imm(_, _, $t, _)
            | Instr::BrGtSI32Imm(_, _, $t, _)
            | Instr::BrGeSI32Imm(_, _, $t, _) => $e,
            _ => $other,
        }
    };
}

impl Instr {
    /// Branch to `t` if `cmp(a, b)` (specialised form where there is one).
    pub fn br_cmp_i32(c: Cmp, a: R, b: R, t: u32) -> Instr {
        match c {
            Cmp::Eq => Instr::BrEqI32(a, b, t, BranchFuel::TABLE),
            Cmp::Ne => Instr::BrNeI32(a, b, t, BranchFuel::TABLE),
            Cmp::LtS => Instr::BrLtSI32(a, b, t, BranchFuel::TABLE),
            Cmp::LeS => Instr::BrLeSI32(a, b, t, BranchFuel::TABLE),
            Cmp::GtS => Instr::BrGtSI32(a, b, t, BranchFuel::TABLE),
            Cmp::GeS => Instr::BrGeSI32(a, b, t, BranchFuel::TABLE),
            _ => Instr::BrCmpI32(c, a, b, t, BranchFuel::TABLE),
        }
    }
    /// Branch to `t` if `cmp(a, k)` (specialised form where there is one).
    pub fn br_cmp_i32_imm(c: Cmp, a: R, k: i32, t: u32) -> Instr {
        match c {
            Cmp::Eq => Instr::BrEqI32Imm(a, k, t, BranchFuel::TABLE),
            Cmp::Ne => Instr::BrNeI32Imm(a, k, t, BranchFuel::TABLE),
            Cmp::LtS => Instr::BrLtSI32Imm(a, k, t, BranchFuel::TABLE),
            Cmp::LeS => Instr::BrLeSI32Imm(a, k, t, BranchFuel::TABLE),
            Cmp::GtS => Instr::BrGtSI32Imm(a, k, t, BranchFuel::TABLE),
            Cmp::GeS => Instr::BrGeSI32Imm(a, k, t, BranchFuel::TABLE),
            _ => Instr::BrCmpI32Imm(c, a, k, t, BranchFuel::TABLE),
        }
    }
    /// Jump target, if this is a branch.
    pub fn target(&self) -> Option<u32> {
        branch_targets!(*self, t => Some(t), None)
    }
    /// Rewrites the jump target.
    pub fn set_target(&mut self, nt: u32) {
        branch_targets!(self, t => *t = nt, {})
    }
    /// Ends a basic block (control may not fall through to the next instruction unconditionally).
    pub fn ends_block(&self) -> bool {
        // After `SetJmp` a `longjmp` can land: the next instruction leads its own block.
        self.target().is_some()
            || matches!(
                self,
                Instr::Ret(_) | Instr::RetVoid | Instr::SetJmp(_) | Instr::LongJmp(_)
            )
    }
}
