//! Expression lowering: values into registers, lvalues, conversions, branches.

use super::lvalue::Lv;
use super::{FnGen, Target};
use crate::front::intrinsic_sigs::INTRINSICS;
use crate::front::source::Pos;
use crate::front::typed::{TBin, TExpr, TK, TUn};
use crate::front::types::{Class, Type};
use crate::vm::ir::{Cmp, Instr, R};

pub(super) fn mov_into(g: &mut FnGen<'_>, r: R, dst: Option<R>) -> R {
    match dst {
        Some(d) if d != r => {
            g.emit(Instr::Mov(d, r));
            d
        }
        _ => r,
    }
}

fn cmp_of(op: TBin, signed: bool) -> Cmp {
    match (op, signed) {
        (TBin::Eq, _) => Cmp::Eq,
        (TBin::Ne, _) => Cmp::Ne,
        (TBin::Lt, true) => Cmp::LtS,
        (TBin::Le, true) => Cmp::LeS,
        (TBin::Gt, true) => Cmp::GtS,
        (TBin::Ge, true) => Cmp::GeS,
        (TBin::Lt, false) => Cmp::LtU,
        (TBin::Le, false) => Cmp::LeU,
        (TBin::Gt, false) => Cmp::GtU,
        _ => Cmp::GeU,
    }
}

impl FnGen<'_> {
    fn const_into(&mut self, ty: &Type, v: u64, dst: Option<R>) -> R {
        let d = dst.unwrap_or_else(|| self.tmp());
        match ty.class() {
            Class::I32 => self.emit(Instr::ConstI32(d, v as u32 as i32)),
            Class::F32 => self.emit(Instr::ConstI32(
                d,
                (f64::from_bits(v) as f32).to_bits() as i32,
            )),
            Class::I64 | Class::F64 => {
                let k = self.konst64(v);
                self.emit(Instr::ConstI64(d, k));
            }
        }
        d
    }

    /// Emits code converting register `r` from `from` to `to`.
    pub(crate) fn conv(&mut self, r: R, from: &Type, to: &Type, dst: Option<R>) -> R {
        use Type::*;
        if from == to || *to == Void {
            return mov_into(self, r, dst);
        }
        let fc = from.class();
        let tc = to.class();
        let i32_signed = matches!(from, I8 | I16 | I32);
        // Conversions that leave the register bits unchanged need no instruction.
        let noop = *to != Bool
            && match (fc, tc) {
                (Class::I32, Class::I32) => !matches!(to, I8 | U8 | I16 | U16),
                (Class::I32, Class::I64) => !i32_signed,
                (Class::I64, Class::I64) | (Class::F32, Class::F32) | (Class::F64, Class::F64) => {
                    true
                }
                _ => false,
            };
        if noop {
            return mov_into(self, r, dst);
        }
        let d = dst.unwrap_or_else(|| self.tmp());
        let ins = match (fc, tc) {
            (_, _) if *to == Bool => match fc {
                Class::I32 => Instr::CmpI32Imm(Cmp::Ne, d, r, 0),
                Class::I64 => Instr::Bool64(d, r),
                Class::F32 => Instr::BoolF32(d, r),
                Class::F64 => Instr::BoolF64(d, r),
            },
            (Class::I32, Class::I32) | (Class::I64, Class::I32) => {
                let narrow = match to {
                    I8 => Some(Instr::Sext8(d, r)),
                    U8 => Some(Instr::Zext8(d, r)),
                    I16 => Some(Instr::Sext16(d, r)),
                    U16 => Some(Instr::Zext16(d, r)),
                    _ => None,
                };
                match (narrow, fc) {
                    (Some(n), _) => n,
                    (None, Class::I64) => Instr::Wrap32(d, r),
                    (None, _) => return mov_into(self, r, Some(d)),
                }
            }
            (Class::I32, Class::I64) => {
                if i32_signed {
                    Instr::I32ToI64(d, r)
                } else {
                    return mov_into(self, r, Some(d));
                }
            }
            (Class::I64, Class::I64) => return mov_into(self, r, Some(d)),
            (Class::I32, Class::F32) => {
                if i32_signed {
                    Instr::I32ToF32(d, r)
                } else {
                    Instr::U32ToF32(d, r)
                }
            }
            (Class::I32, Class::F64) => {
                if i32_signed {
                    Instr::I32ToF64(d, r)
                } else {
                    Instr::U32ToF64(d, r)
                }
            }
            (Class::I64, Class::F32) => {
                if *from == I64 {
                    Instr::I64ToF32(d, r)
                } else {
                    Instr::U64ToF32(d, r)
                }
            }
            (Class::I64, Class::F64) => {
                if *from == I64 {
                    Instr::I64ToF64(d, r)
                } else {
                    Instr::U64ToF64(d, r)
                }
            }
            (Class::F32, Class::F64) => Instr::F32ToF64(d, r),
            (Class::F64, Class::F32) => Instr::F64ToF32(d, r),
            (Class::F32 | Class::F64, Class::I64) => match (fc, to) {
                (Class::F32, I64) => Instr::F32ToI64(d, r),
                (Class::F32, _) => Instr::F32ToU64(d, r),
                (_, I64) => Instr::F64ToI64(d, r),
                _ => Instr::F64ToU64(d, r),
            },
            (Class::F32 | Class::F64, Class::I32) => {
                let first = match (fc, to) {
                    (Class::F32, U32) => Instr::F32ToU32(d, r),
                    (Class::F32, _) => Instr::F32ToI32(d, r),
                    (_, U32) => Instr::F64ToU32(d, r),
                    _ => Instr::F64ToI32(d, r),
                };
                self.emit(first);
                return match to {
                    I8 | U8 | I16 | U16 => self.conv(d, &I32, to, Some(d)),
                    _ => d,
                };
            }
            (Class::F32, Class::F32) | (Class::F64, Class::F64) => {
                return mov_into(self, r, Some(d));
            }
        };
        self.emit(ins);
        d
    }

    /// A variable length array's allocation or freeing (`front::check::vla`): the call of the
    /// intrinsic `name` on `arg`'s value.
    fn vla_call(&mut self, name: &str, arg: &TExpr, pos: Pos, dst: Option<R>) -> R {
        let r = self.tmp();
        self.expr(arg, Some(r));
        self.set_pos(pos);
        if let Some((id, _)) = crate::front::intrinsic_sigs::lookup(name) {
            self.emit(Instr::CallIntr(id, r, 1));
        }
        match dst {
            Some(d) if d != r => {
                self.emit(Instr::Mov(d, r));
                d
            }
            _ => r,
        }
    }

    /// Lowers `e`; the value ends up in the returned register (`dst` if given).
    pub(crate) fn expr(&mut self, e: &TExpr, dst: Option<R>) -> R {
        let saved = self.cur;
        self.set_pos(e.pos);
        let r = self.expr_inner(e, dst);
        self.cur = saved;
        r
    }

    fn expr_inner(&mut self, e: &TExpr, dst: Option<R>) -> R {
        match &e.kind {
            TK::Const(v) => self.const_into(&e.ty, *v, dst),
            TK::Local(_) | TK::Deref(_) => {
                if !e.ty.is_scalar() {
                    // Aggregate used as a value (e.g. discarded): yield its address.
                    let p = TExpr {
                        kind: TK::AddrOf(Box::new(e.clone())),
                        ty: Type::ptr(e.ty.clone()),
                        pos: e.pos,
                    };
                    return self.expr(&p, dst);
                }
                let lv = self.lvalue(e);
                self.read_lv(lv, &e.ty, dst)
            }
            TK::BitField { .. } => {
                let lv = self.lvalue(e);
                self.read_lv(lv, &e.ty, dst)
            }
            TK::FuncRef(id) => {
                let d = dst.unwrap_or_else(|| self.tmp());
                let v = match self.targets.get(*id as usize).copied().flatten() {
                    Some(Target::Func(f)) => u64::from(f) + 1,
                    _ => {
                        let name = self
                            .funcs
                            .get(*id as usize)
                            .map(|f| f.name.to_string())
                            .unwrap_or_default();
                        self.diags.error(
                            e.pos,
                            format!(
                                "cannot take the address of host function `{name}` (a prototype without a definition is an import of the host)"
                            ),
                        );
                        0
                    }
                };
                let k = self.konst64(v);
                self.emit(Instr::ConstI64(d, k));
                d
            }
            TK::AddrOf(inner) => match &inner.kind {
                TK::Local(id) => {
                    let d = dst.unwrap_or_else(|| self.tmp());
                    let off = self
                        .local_off
                        .get(*id as usize)
                        .copied()
                        .flatten()
                        .unwrap_or(0);
                    self.emit(Instr::LocalAddr(d, off));
                    d
                }
                TK::Deref(p) => self.expr(p, dst),
                _ => self.expr(inner, dst),
            },
            TK::Unary(op, a) => {
                let ra = self.expr(a, None);
                let d = dst.unwrap_or_else(|| self.tmp());
                let ins = match (op, a.ty.class()) {
                    (TUn::Neg, Class::I32) => Instr::NegI32(d, ra),
                    (TUn::Neg, Class::I64) => Instr::NegI64(d, ra),
                    (TUn::Neg, Class::F32) => Instr::NegF32(d, ra),
                    (TUn::Neg, Class::F64) => Instr::NegF64(d, ra),
                    (TUn::BitNot, Class::I64) => Instr::NotI64(d, ra),
                    (TUn::BitNot, _) => Instr::NotI32(d, ra),
                    (TUn::LNot, c) => {
                        let b = self.conv(ra, &a.ty, &Type::Bool, None);
                        let _ = c;
                        Instr::XorI32Imm(d, b, 1)
                    }
                };
                self.emit(ins);
                d
            }
            TK::Bin(op, a, b) => self.binop(*op, a, b, dst),
            TK::PtrAdd(p, i, scale) => {
                let rp = self.expr(p, None);
                let d = dst.unwrap_or_else(|| self.tmp());
                if let TK::Const(iv) = i.kind
                    && let Some(off) = (iv as i64).checked_mul(i64::from(*scale))
                    && let Ok(off) = i32::try_from(off)
                {
                    self.emit(Instr::AddI64Imm(d, rp, off));
                    return d;
                }
                let ri = self.expr(i, None);
                let t = self.tmp();
                if *scale == 1 {
                    self.emit(Instr::AddI64(d, rp, ri));
                } else {
                    self.emit(Instr::MulI64Imm(t, ri, *scale as i32));
                    self.emit(Instr::AddI64(d, rp, t));
                }
                d
            }
            TK::PtrDiff(a, b, scale) => {
                let ra = self.expr(a, None);
                let rb = self.expr(b, None);
                let d = dst.unwrap_or_else(|| self.tmp());
                self.emit(Instr::SubI64(d, ra, rb));
                if *scale > 1 {
                    let k = self.konst64(u64::from(*scale));
                    let t = self.tmp();
                    self.emit(Instr::ConstI64(t, k));
                    self.emit(Instr::DivSI64(d, d, t));
                }
                d
            }
            TK::LogAnd(..) | TK::LogOr(..) => {
                let d = dst.unwrap_or_else(|| self.tmp());
                let f = self.new_label();
                let end = self.new_label();
                self.branch(e, false, f);
                self.emit(Instr::ConstI32(d, 1));
                self.emit(Instr::Jmp(end));
                self.place(f);
                self.emit(Instr::ConstI32(d, 0));
                self.place(end);
                d
            }
            TK::Cond(c, a, b) => {
                let d = dst.unwrap_or_else(|| self.tmp());
                let els = self.new_label();
                let end = self.new_label();
                self.branch(c, false, els);
                self.expr(a, Some(d));
                self.emit(Instr::Jmp(end));
                self.place(els);
                self.expr(b, Some(d));
                self.place(end);
                d
            }
            TK::Comma(a, b) => {
                self.expr(a, None);
                self.expr(b, dst)
            }
            TK::Assign(lv, rv) => {
                let l = self.lvalue(lv);
                match l {
                    Lv::Reg(r) => {
                        self.expr(rv, Some(r));
                        mov_into(self, r, dst)
                    }
                    Lv::Mem(..) | Lv::Idx { .. } => {
                        let v = self.expr(rv, dst);
                        self.write_lv(l, &lv.ty, v);
                        v
                    }
                    Lv::Bits { .. } => {
                        let v = self.expr(rv, None);
                        self.store_lv(l, &lv.ty, v, dst)
                    }
                }
            }
            TK::CompoundAssign { op, lv, rhs, opty } => {
                let l = self.lvalue(lv);
                let old = self.read_lv(l, &lv.ty, None);
                let wide = self.conv(old, &lv.ty, opty, None);
                let fake_a = TExpr {
                    kind: TK::Const(0),
                    ty: opty.clone(),
                    pos: e.pos,
                };
                // Same operand and variable type in a register: compute straight into it.
                let into = match l {
                    Lv::Reg(reg) if *opty == lv.ty && lv.ty.is_scalar() => Some(reg),
                    _ => None,
                };
                let r = self.binop_regs(*op, &fake_a, wide, rhs, into);
                let out = match l {
                    Lv::Reg(reg) => self.conv(r, opty, &lv.ty, Some(reg)),
                    Lv::Mem(..) | Lv::Idx { .. } | Lv::Bits { .. } => {
                        let v = self.conv(r, opty, &lv.ty, None);
                        self.store_lv(l, &lv.ty, v, None)
                    }
                };
                mov_into(self, out, dst)
            }
            TK::IncDec { lv, pre, delta } => {
                let l = self.lvalue(lv);
                // In-place update of a register local of a full-width integer or pointer type.
                if let Lv::Reg(reg) = l
                    && matches!(
                        lv.ty,
                        Type::I32 | Type::U32 | Type::I64 | Type::U64 | Type::Ptr(_)
                    )
                {
                    let old = if *pre {
                        reg
                    } else {
                        let t = self.tmp();
                        self.emit(Instr::Mov(t, reg));
                        t
                    };
                    self.emit(if lv.ty.class() == Class::I32 {
                        Instr::AddI32Imm(reg, reg, *delta as i32)
                    } else {
                        Instr::AddI64Imm(reg, reg, *delta as i32)
                    });
                    return mov_into(self, old, dst);
                }
                let cur = self.read_lv(l, &lv.ty, None);
                let old = if *pre {
                    cur
                } else {
                    let t = self.tmp();
                    self.emit(Instr::Mov(t, cur));
                    t
                };
                let pt = if lv.ty.is_ptr() {
                    Type::I64
                } else {
                    lv.ty.promote()
                };
                let w = self.conv(cur, &lv.ty, &pt, None);
                let n = self.tmp();
                match pt.class() {
                    Class::I32 => self.emit(Instr::AddI32Imm(n, w, *delta as i32)),
                    Class::I64 => self.emit(Instr::AddI64Imm(n, w, *delta as i32)),
                    Class::F32 => {
                        let k = self.tmp();
                        self.emit(Instr::ConstI32(k, (*delta as f32).to_bits() as i32));
                        self.emit(Instr::AddF32(n, w, k));
                    }
                    Class::F64 => {
                        let k = self.tmp();
                        let c = self.konst64((*delta as f64).to_bits());
                        self.emit(Instr::ConstI64(k, c));
                        self.emit(Instr::AddF64(n, w, k));
                    }
                }
                let newv = match l {
                    Lv::Reg(reg) => self.conv(n, &pt, &lv.ty, Some(reg)),
                    Lv::Mem(..) | Lv::Idx { .. } | Lv::Bits { .. } => {
                        let v = self.conv(n, &pt, &lv.ty, None);
                        self.store_lv(l, &lv.ty, v, None)
                    }
                };
                mov_into(self, if *pre { newv } else { old }, dst)
            }
            TK::Call(id, args) => self.call(*id, args, e, dst),
            TK::CallPtr(f, args, _) => {
                let rf = self.expr(f, None);
                let base = self.args(args);
                self.set_pos(e.pos);
                self.emit(Instr::CallInd(rf, base));
                self.next = u32::from(base) + 1;
                mov_into(self, base, dst)
            }
            TK::Cast(a) => {
                // `(unsigned char)c` of a `char` in memory (and the like): load it as the
                // target type instead of loading and converting.
                if matches!(
                    (&a.ty, &e.ty),
                    (Type::I8, Type::U8)
                        | (Type::U8, Type::I8)
                        | (Type::I16, Type::U16)
                        | (Type::U16, Type::I16)
                ) && matches!(a.kind, TK::Local(_) | TK::Deref(_))
                {
                    let lv = self.lvalue(a);
                    if let Lv::Mem(..) | Lv::Idx { .. } = lv {
                        return self.read_lv(lv, &e.ty, dst);
                    }
                    let r = self.read_lv(lv, &a.ty, None);
                    return self.conv(r, &a.ty, &e.ty, dst);
                }
                let r = self.expr(a, None);
                if e.ty == Type::Void {
                    return r;
                }
                self.conv(r, &a.ty, &e.ty, dst)
            }
            TK::VlaAlloc(a) => self.vla_call("__psaltria_vla_alloc", a, e.pos, dst),
            TK::VlaFree(a) => self.vla_call("__psaltria_vla_free", a, e.pos, dst),
            TK::Checked(i, len) => {
                // A sign-extended 32-bit index: extend and check in one instruction.
                if let TK::Cast(a) = &i.kind
                    && matches!(a.ty, Type::I8 | Type::I16 | Type::I32)
                    && i.ty == Type::I64
                {
                    let ra = self.expr(a, None);
                    let d = dst.unwrap_or_else(|| self.tmp());
                    self.set_pos(e.pos);
                    self.emit(Instr::BoundsCheckI32(d, ra, *len));
                    return d;
                }
                let r = self.expr(i, dst);
                self.set_pos(e.pos);
                self.emit(Instr::BoundsCheck(r, *len));
                r
            }
            TK::Copy(d, s) => {
                let rd = self.expr(d, dst);
                let rs = self.expr(s, None);
                let size = e.ty.size(self.tt).unwrap_or(0);
                self.emit(Instr::MemCopy(rd, rs, size));
                rd
            }
        }
    }

    fn args(&mut self, args: &[TExpr]) -> R {
        let base = self.tmp();
        self.next = u32::from(base);
        for (k, a) in args.iter().enumerate() {
            let slot = u32::from(base) + k as u32;
            self.next = slot + 1;
            if self.next > self.max_reg {
                self.max_reg = self.next;
            }
            if slot >= u32::from(u16::MAX) - 2 {
                self.overflow = true;
                return base;
            }
            self.expr(a, Some(slot as R));
        }
        if args.is_empty() {
            self.next = u32::from(base) + 1;
        }
        base
    }

    fn call(&mut self, id: u32, args: &[TExpr], e: &TExpr, dst: Option<R>) -> R {
        let base = self.args(args);
        self.set_pos(e.pos);
        match self.targets.get(id as usize).copied().flatten() {
            Some(Target::Func(f)) => self.emit(Instr::Call(f, base)),
            Some(Target::Import(i)) => self.emit(Instr::CallImport(i, base)),
            // Intrinsic 10 is `double sqrt(double)`: one instruction without the call.
            Some(Target::Intrinsic(10)) if args.len() == 1 => self.emit(Instr::SqrtF64(base, base)),
            Some(Target::Intrinsic(i)) => match INTRINSICS.get(usize::from(i)).map(|t| t.0) {
                Some("setjmp") => self.emit(Instr::SetJmp(base)),
                Some("longjmp") => self.emit(Instr::LongJmp(base)),
                _ => self.emit(Instr::CallIntr(i, base, args.len() as u16)),
            },
            // Rejected host functions were reported at their declaration.
            None if self.diags.has_errors() => {}
            None => {
                let name = self
                    .funcs
                    .get(id as usize)
                    .map(|f| f.name.to_string())
                    .unwrap_or_default();
                self.diags
                    .error(e.pos, format!("function `{name}` cannot be called"));
            }
        }
        self.next = u32::from(base) + 1;
        if self.next > self.max_reg {
            self.max_reg = self.next;
        }
        if e.ty == Type::Void {
            return base;
        }
        mov_into(self, base, dst)
    }

    fn binop(&mut self, op: TBin, a: &TExpr, b: &TExpr, dst: Option<R>) -> R {
        // `k - x`: one reverse-subtract-immediate instead of a constant load and a subtract.
        if let TK::Const(v) = a.kind
            && op == TBin::Sub
            && !matches!(b.kind, TK::Const(_))
            && a.ty == b.ty
        {
            let imm = match a.ty.class() {
                Class::I32 => Some((v as u32 as i32, true)),
                Class::I64 => i32::try_from(v as i64).ok().map(|k| (k, false)),
                _ => None,
            };
            if let Some((k, is32)) = imm {
                let rb = self.expr(b, None);
                let d = dst.unwrap_or_else(|| self.tmp());
                self.emit(if is32 {
                    Instr::RSubI32Imm(d, rb, k)
                } else {
                    Instr::RSubI64Imm(d, rb, k)
                });
                return d;
            }
        }
        // `k op x` with a commutative integer op: use the immediate form `x op k`.
        if matches!(a.kind, TK::Const(_))
            && !matches!(b.kind, TK::Const(_))
            && matches!(op, TBin::Add | TBin::Mul | TBin::And | TBin::Or | TBin::Xor)
            && matches!(a.ty.class(), Class::I32 | Class::I64)
            && a.ty == b.ty
        {
            let rb = self.expr(b, None);
            return self.binop_regs(op, b, rb, a, dst);
        }
        let ra = self.expr(a, None);
        self.binop_regs(op, a, ra, b, dst)
    }

    /// `ra op b`, where `a` gives the operand type (its value is already in `ra`).
    fn binop_regs(&mut self, op: TBin, a: &TExpr, ra: R, b: &TExpr, dst: Option<R>) -> R {
        let t = &a.ty;
        let signed = t.is_signed();
        let class = t.class();
        // Immediate forms.
        if let TK::Const(v) = b.kind {
            let imm32 = match class {
                Class::I32 => Some(v as u32 as i32),
                Class::I64 => i32::try_from(v as i64).ok(),
                _ => None,
            };
            if let Some(k) = imm32 {
                let ins = |d: R| -> Option<Instr> {
                    Some(match (class, op) {
                        (Class::I32, TBin::Add) => Instr::AddI32Imm(d, ra, k),
                        (Class::I32, TBin::Sub) => Instr::AddI32Imm(d, ra, k.wrapping_neg()),
                        (Class::I32, TBin::Mul) => Instr::MulI32Imm(d, ra, k),
                        (Class::I32, TBin::And) => Instr::AndI32Imm(d, ra, k),
                        (Class::I32, TBin::Or) => Instr::OrI32Imm(d, ra, k),
                        (Class::I32, TBin::Xor) => Instr::XorI32Imm(d, ra, k),
                        (Class::I32, TBin::Shl) => Instr::ShlI32Imm(d, ra, k),
                        (Class::I32, TBin::Shr) if signed => Instr::ShrSI32Imm(d, ra, k),
                        (Class::I32, TBin::Shr) => Instr::ShrUI32Imm(d, ra, k),
                        // Division by a constant other than 0 and -1 cannot trap.
                        (Class::I32, TBin::Div) if signed && k != 0 && k != -1 => {
                            Instr::DivSI32Imm(d, ra, k)
                        }
                        (Class::I32, TBin::Rem) if signed && k != 0 && k != -1 => {
                            Instr::RemSI32Imm(d, ra, k)
                        }
                        (Class::I32, TBin::Div) if !signed && k != 0 => Instr::DivUI32Imm(d, ra, k),
                        (Class::I32, TBin::Rem) if !signed && k != 0 => Instr::RemUI32Imm(d, ra, k),
                        (Class::I32, o) if o.is_cmp() => {
                            Instr::CmpI32Imm(cmp_of(o, signed), d, ra, k)
                        }
                        (Class::I64, TBin::Add) => Instr::AddI64Imm(d, ra, k),
                        (Class::I64, TBin::Sub) if k != i32::MIN => Instr::AddI64Imm(d, ra, -k),
                        (Class::I64, TBin::Mul) => Instr::MulI64Imm(d, ra, k),
                        _ => return None,
                    })
                };
                let d = dst.unwrap_or(u16::MAX);
                if ins(d).is_some() {
                    let d = dst.unwrap_or_else(|| self.tmp());
                    if let Some(i) = ins(d) {
                        self.emit(i);
                    }
                    return d;
                }
            }
        }
        let rb = self.expr(b, None);
        let d = dst.unwrap_or_else(|| self.tmp());
        let saved = self.cur;
        // Traps (division) are reported at the operator.
        let ins = match class {
            Class::I32 => match op {
                TBin::Add => Instr::AddI32(d, ra, rb),
                TBin::Sub => Instr::SubI32(d, ra, rb),
                TBin::Mul => Instr::MulI32(d, ra, rb),
                TBin::Div if signed => Instr::DivSI32(d, ra, rb),
                TBin::Div => Instr::DivUI32(d, ra, rb),
                TBin::Rem if signed => Instr::RemSI32(d, ra, rb),
                TBin::Rem => Instr::RemUI32(d, ra, rb),
                TBin::Shl => Instr::ShlI32(d, ra, rb),
                TBin::Shr if signed => Instr::ShrSI32(d, ra, rb),
                TBin::Shr => Instr::ShrUI32(d, ra, rb),
                TBin::And => Instr::AndI32(d, ra, rb),
                TBin::Or => Instr::OrI32(d, ra, rb),
                TBin::Xor => Instr::XorI32(d, ra, rb),
                o => Instr::CmpI32(cmp_of(o, signed), d, ra, rb),
            },
            Class::I64 => match op {
                TBin::Add => Instr::AddI64(d, ra, rb),
                TBin::Sub => Instr::SubI64(d, ra, rb),
                TBin::Mul => Instr::MulI64(d, ra, rb),
                TBin::Div if signed => Instr::DivSI64(d, ra, rb),
                TBin::Div => Instr::DivUI64(d, ra, rb),
                TBin::Rem if signed => Instr::RemSI64(d, ra, rb),
                TBin::Rem => Instr::RemUI64(d, ra, rb),
                TBin::Shl => Instr::ShlI64(d, ra, rb),
                TBin::Shr if signed => Instr::ShrSI64(d, ra, rb),
                TBin::Shr => Instr::ShrUI64(d, ra, rb),
                TBin::And => Instr::AndI64(d, ra, rb),
                TBin::Or => Instr::OrI64(d, ra, rb),
                TBin::Xor => Instr::XorI64(d, ra, rb),
                o => Instr::CmpI64(cmp_of(o, signed), d, ra, rb),
            },
            Class::F32 => match op {
                TBin::Add => Instr::AddF32(d, ra, rb),
                TBin::Sub => Instr::SubF32(d, ra, rb),
                TBin::Mul => Instr::MulF32(d, ra, rb),
                TBin::Div => Instr::DivF32(d, ra, rb),
                o => Instr::CmpF32(cmp_of(o, true), d, ra, rb),
            },
            Class::F64 => match op {
                TBin::Add => Instr::AddF64(d, ra, rb),
                TBin::Sub => Instr::SubF64(d, ra, rb),
                TBin::Mul => Instr::MulF64(d, ra, rb),
                TBin::Div => Instr::DivF64(d, ra, rb),
                o => Instr::CmpF64(cmp_of(o, true), d, ra, rb),
            },
        };
        self.cur = saved;
        self.emit(ins);
        d
    }

    /// Jumps to `label` when `e`'s truth equals `when`.
    pub(crate) fn branch(&mut self, e: &TExpr, when: bool, label: u32) {
        self.set_pos(e.pos);
        match &e.kind {
            TK::Const(v) => {
                let truth = !crate::front::check::fold::is_zero(&e.ty, *v);
                if truth == when {
                    self.emit(Instr::Jmp(label));
                }
            }
            TK::Unary(TUn::LNot, a) => self.branch(a, !when, label),
            TK::LogAnd(a, b) | TK::LogOr(a, b) => {
                let is_and = matches!(e.kind, TK::LogAnd(..));
                if is_and != when {
                    // and/false: jump if either false; or/true: jump if either true
                    self.branch(a, when, label);
                    self.branch(b, when, label);
                } else {
                    let skip = self.new_label();
                    self.branch(a, !when, skip);
                    self.branch(b, when, label);
                    self.place(skip);
                }
            }
            TK::Bin(op, a, b) if op.is_cmp() && a.ty.class() == Class::I32 => {
                let c = cmp_of(*op, a.ty.is_signed());
                let c = if when { c } else { c.negate() };
                let ra = self.expr(a, None);
                if let TK::Const(v) = b.kind {
                    self.emit(Instr::br_cmp_i32_imm(c, ra, v as u32 as i32, label));
                } else {
                    let rb = self.expr(b, None);
                    self.emit(Instr::br_cmp_i32(c, ra, rb, label));
                }
            }
            _ => {
                let r = self.expr(e, None);
                let r = match e.ty.class() {
                    Class::I32 => r,
                    _ => self.conv(r, &e.ty, &Type::Bool, None),
                };
                self.emit(if when {
                    Instr::BrIf(r, label)
                } else {
                    Instr::BrIfNot(r, label)
                });
            }
        }
    }
}
