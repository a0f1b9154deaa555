//! Lvalues: where an assignable expression lives (register, memory, a checked array element,
//! a bit-field) and the loads and stores that read and write it.

use super::FnGen;
use super::expr::mov_into;
use crate::front::typed::{TExpr, TK};
use crate::front::types::{Class, Type};
use crate::vm::ir::{FPREG, Instr, NOREG, R};

/// Where an lvalue lives.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Lv {
    Reg(R),
    Mem(R, i32),
    /// Element `idx` (an `int` register) of scalars at address operand `base` + `off`: a
    /// subscript fused with its access; of an array checked against its length `Some(len)`, or
    /// through a pointer (`None`: only the access itself is checked).
    Idx {
        base: R,
        off: i32,
        idx: R,
        len: Option<u32>,
    },
    /// Bits `shift..shift + width` of the storage unit at address operand + offset.
    Bits {
        a: R,
        off: i32,
        shift: u8,
        width: u8,
    },
}

impl FnGen<'_> {
    pub(crate) fn load_op(&self, ty: &Type, d: R, a: R, off: i32) -> Instr {
        match ty {
            Type::Bool | Type::U8 => Instr::Load8U(d, a, off),
            Type::I8 => Instr::Load8S(d, a, off),
            Type::I16 => Instr::Load16S(d, a, off),
            Type::U16 => Instr::Load16U(d, a, off),
            Type::I32 | Type::U32 | Type::F32 => Instr::Load32(d, a, off),
            _ => Instr::Load64(d, a, off),
        }
    }

    pub(crate) fn store_op(&self, ty: &Type, v: R, a: R, off: i32) -> Instr {
        match ty.size(self.tt) {
            Some(1) => Instr::Store8(v, a, off),
            Some(2) => Instr::Store16(v, a, off),
            Some(4) => Instr::Store32(v, a, off),
            _ => Instr::Store64(v, a, off),
        }
    }

    /// Address operand (register or sentinel, offset) of pointer expression `p`.
    pub(crate) fn addr(&mut self, p: &TExpr) -> (R, i32) {
        match &p.kind {
            TK::Const(a) if *a <= i32::MAX as u64 => (NOREG, *a as i32),
            TK::AddrOf(inner) => {
                if let TK::Local(id) = inner.kind
                    && let Some(off) = self.local_off.get(id as usize).copied().flatten()
                {
                    return (FPREG, off as i32);
                }
                (self.expr(p, None), 0)
            }
            TK::Cast(inner) if inner.ty.is_ptr() && p.ty.is_ptr() => self.addr(inner),
            TK::PtrAdd(base, idx, scale) => {
                if let TK::Const(i) = idx.kind {
                    let off = (i as i64).checked_mul(i64::from(*scale));
                    if let Some(off) = off {
                        let (r, o) = self.addr(base);
                        if let Some(total) = i64::from(o).checked_add(off)
                            && let Ok(t) = i32::try_from(total)
                        {
                            return (r, t);
                        }
                        let r = self.expr(p, None);
                        return (r, 0);
                    }
                }
                // Constant base (a global array): the scaled index is the address register.
                if let TK::Const(a) = base.kind
                    && a <= i32::MAX as u64
                    && *scale <= i32::MAX as u32
                {
                    let ri = self.expr(idx, None);
                    if *scale == 1 {
                        return (ri, a as i32);
                    }
                    let t = self.tmp();
                    self.emit(Instr::MulI64Imm(t, ri, *scale as i32));
                    return (t, a as i32);
                }
                (self.expr(p, None), 0)
            }
            _ => (self.expr(p, None), 0),
        }
    }

    pub(crate) fn lvalue(&mut self, lv: &TExpr) -> Lv {
        match &lv.kind {
            TK::Local(id) => match self.local_off.get(*id as usize).copied().flatten() {
                Some(off) => Lv::Mem(FPREG, off as i32),
                None => Lv::Reg(self.local_reg.get(*id as usize).copied().unwrap_or(0)),
            },
            TK::Deref(p) => {
                if let Some(lv) = self.subscript(p, &lv.ty) {
                    return lv;
                }
                let (a, o) = self.addr(p);
                Lv::Mem(a, o)
            }
            TK::BitField { unit, shift, width } => {
                let (a, off) = match &unit.kind {
                    TK::Deref(p) => self.addr(p),
                    _ => (self.expr(unit, None), 0),
                };
                Lv::Bits {
                    a,
                    off,
                    shift: *shift,
                    width: *width,
                }
            }
            _ => Lv::Reg(self.expr(lv, None)),
        }
    }

    /// `base[i]` with `i` an `int` and an element as large as the access: of an array, checked
    /// against its length; or through a pointer. The fused form, else `None`.
    fn subscript(&mut self, p: &TExpr, ty: &Type) -> Option<Lv> {
        let TK::PtrAdd(base, idx, scale) = &p.kind else {
            return None;
        };
        let (i, len) = match &idx.kind {
            TK::Checked(i, len) => (&**i, Some(*len)),
            _ => (&**idx, None),
        };
        let TK::Cast(a) = &i.kind else {
            return None;
        };
        if !matches!(a.ty, Type::I8 | Type::I16 | Type::I32)
            || i.ty != Type::I64
            || !ty.is_scalar()
            || ty.size(self.tt) != Some(*scale)
        {
            return None;
        }
        let (b, off) = self.addr(base);
        let ri = self.expr(a, None);
        // The bounds check traps at the subscript.
        self.set_pos(idx.pos);
        Some(Lv::Idx {
            base: b,
            off,
            idx: ri,
            len,
        })
    }

    pub(crate) fn read_lv(&mut self, lv: Lv, ty: &Type, dst: Option<R>) -> R {
        match lv {
            Lv::Idx {
                base,
                off,
                idx,
                len,
            } => {
                let d = dst.unwrap_or_else(|| self.tmp());
                self.emit(match (ty, len) {
                    (Type::Bool | Type::U8, Some(n)) => Instr::LdIdx8U(d, idx, base, n, off),
                    (Type::I8, Some(n)) => Instr::LdIdx8S(d, idx, base, n, off),
                    (Type::I16, Some(n)) => Instr::LdIdx16S(d, idx, base, n, off),
                    (Type::U16, Some(n)) => Instr::LdIdx16U(d, idx, base, n, off),
                    (Type::I32 | Type::U32 | Type::F32, Some(n)) => {
                        Instr::LdIdx32(d, idx, base, n, off)
                    }
                    (_, Some(n)) => Instr::LdIdx64(d, idx, base, n, off),
                    (Type::Bool | Type::U8, None) => Instr::LdPtr8U(d, idx, base, off),
                    (Type::I8, None) => Instr::LdPtr8S(d, idx, base, off),
                    (Type::I16, None) => Instr::LdPtr16S(d, idx, base, off),
                    (Type::U16, None) => Instr::LdPtr16U(d, idx, base, off),
                    (Type::I32 | Type::U32 | Type::F32, None) => Instr::LdPtr32(d, idx, base, off),
                    (_, None) => Instr::LdPtr64(d, idx, base, off),
                });
                d
            }
            Lv::Reg(r) => mov_into(self, r, dst),
            Lv::Bits {
                a,
                off,
                shift,
                width,
            } => {
                let d = dst.unwrap_or_else(|| self.tmp());
                let op = self.load_op(ty, d, a, off);
                self.emit(op);
                // Move the field to the top bits, then shift it down, arithmetically when
                // the declared type is signed.
                let (bits, signed) = (
                    if ty.class() == Class::I64 { 64 } else { 32 },
                    ty.is_signed(),
                );
                let up = i32::from(bits - shift - width);
                let down = i32::from(bits - width);
                match (ty.class(), signed) {
                    (Class::I64, true) => {
                        self.emit(Instr::ShlI64Imm(d, d, up));
                        self.emit(Instr::ShrSI64Imm(d, d, down));
                    }
                    (Class::I64, false) => {
                        self.emit(Instr::ShlI64Imm(d, d, up));
                        self.emit(Instr::ShrUI64Imm(d, d, down));
                    }
                    (_, true) => {
                        self.emit(Instr::ShlI32Imm(d, d, up));
                        self.emit(Instr::ShrSI32Imm(d, d, down));
                    }
                    _ => {
                        self.emit(Instr::ShlI32Imm(d, d, up));
                        self.emit(Instr::ShrUI32Imm(d, d, down));
                    }
                }
                // Sub-int units keep their register normalised (sign/zero-extended).
                if matches!(ty, Type::I8 | Type::U8 | Type::I16 | Type::U16) {
                    return self.conv(d, &Type::I32, ty, Some(d));
                }
                d
            }
            Lv::Mem(a, o) => {
                let d = dst.unwrap_or_else(|| self.tmp());
                let op = self.load_op(ty, d, a, o);
                self.emit(op);
                d
            }
        }
    }

    /// Stores `v` through `lv` and yields the value the lvalue now holds (for a bit-field,
    /// `v` truncated to its width).
    pub(crate) fn store_lv(&mut self, lv: Lv, ty: &Type, v: R, dst: Option<R>) -> R {
        self.write_lv(lv, ty, v);
        match lv {
            Lv::Bits { .. } => self.read_lv(lv, ty, dst),
            _ => mov_into(self, v, dst),
        }
    }

    pub(crate) fn write_lv(&mut self, lv: Lv, ty: &Type, v: R) {
        match lv {
            Lv::Idx {
                base,
                off,
                idx,
                len,
            } => {
                self.emit(match (ty.size(self.tt), len) {
                    (Some(1), Some(n)) => Instr::StIdx8(v, idx, base, n, off),
                    (Some(2), Some(n)) => Instr::StIdx16(v, idx, base, n, off),
                    (Some(4), Some(n)) => Instr::StIdx32(v, idx, base, n, off),
                    (_, Some(n)) => Instr::StIdx64(v, idx, base, n, off),
                    (Some(1), None) => Instr::StPtr8(v, idx, base, off),
                    (Some(2), None) => Instr::StPtr16(v, idx, base, off),
                    (Some(4), None) => Instr::StPtr32(v, idx, base, off),
                    (_, None) => Instr::StPtr64(v, idx, base, off),
                });
            }
            Lv::Bits {
                a,
                off,
                shift,
                width,
            } => {
                // unit = (unit & ~mask) | ((v << shift) & mask)
                let mask: u64 = if width >= 64 {
                    u64::MAX
                } else {
                    ((1u64 << width) - 1) << shift
                };
                let u = self.tmp();
                let op = self.load_op(ty, u, a, off);
                self.emit(op);
                let t = self.tmp();
                if ty.class() == Class::I64 {
                    let m = self.tmp();
                    let k = self.konst64(!mask);
                    self.emit(Instr::ConstI64(m, k));
                    self.emit(Instr::AndI64(u, u, m));
                    self.emit(Instr::ShlI64Imm(t, v, i32::from(shift)));
                    let k = self.konst64(mask);
                    self.emit(Instr::ConstI64(m, k));
                    self.emit(Instr::AndI64(t, t, m));
                    self.emit(Instr::OrI64(u, u, t));
                } else {
                    self.emit(Instr::AndI32Imm(u, u, !(mask as u32) as i32));
                    self.emit(Instr::ShlI32Imm(t, v, i32::from(shift)));
                    self.emit(Instr::AndI32Imm(t, t, mask as u32 as i32));
                    self.emit(Instr::OrI32(u, u, t));
                }
                let op = self.store_op(ty, u, a, off);
                self.emit(op);
            }
            Lv::Reg(r) => {
                if r != v {
                    self.emit(Instr::Mov(r, v));
                }
            }
            Lv::Mem(a, o) => {
                let op = self.store_op(ty, v, a, o);
                self.emit(op);
            }
        }
    }
}
