//! Expression checking: typing, conversions, constant folding, lvalues.

use super::fold;
use super::{CResult, Checker, GSym, LSym};
use crate::front::ast::{BinOp, Expr, ExprKind, UnOp};
use crate::front::source::Pos;
use crate::front::typed::{TBin, TExpr, TK, TUn};
use crate::front::types::Type;
use std::rc::Rc;

pub(super) fn mk(kind: TK, ty: Type, pos: Pos) -> TExpr {
    TExpr { kind, ty, pos }
}
pub(super) fn konst(v: u64, ty: Type, pos: Pos) -> TExpr {
    TExpr {
        kind: TK::Const(v),
        ty,
        pos,
    }
}
pub(super) fn b(e: TExpr) -> Box<TExpr> {
    Box::new(e)
}
/// A function call's struct result, or a `.` member of one: an rvalue in C even
/// though it is lowered to an object in a temporary.
pub(super) fn call_result(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Call(..) => true,
        ExprKind::Member(base, _, false) => call_result(base),
        _ => false,
    }
}

impl Checker<'_> {
    /// Array → pointer and function → pointer decay.
    pub(super) fn rvalue(&mut self, e: TExpr) -> TExpr {
        // A bit-field whose values all fit in `int` is promoted to `int` (C89 3.2.1.1).
        if let TK::BitField { width, .. } = e.kind
            && matches!(e.ty, Type::U32 | Type::U64 | Type::I64)
            && width < 32
        {
            let pos = e.pos;
            return mk(TK::Cast(b(e)), Type::I32, pos);
        }
        match &e.ty {
            Type::Array(el, _) => {
                let t = Type::Ptr(el.clone());
                let pos = e.pos;
                self.addr_of_lvalue(e, t, pos)
            }
            Type::Func(_) => {
                let t = Type::ptr(e.ty.clone());
                TExpr { ty: t, ..e }
            }
            _ => e,
        }
    }

    pub(super) fn addr_of_lvalue(&mut self, e: TExpr, ptr_ty: Type, pos: Pos) -> TExpr {
        match e.kind {
            TK::Deref(p) => {
                let p = *p;
                if p.ty == ptr_ty {
                    p
                } else {
                    self.retype_ptr(p, ptr_ty)
                }
            }
            TK::Local(id) => {
                if let Some(l) = self.f.as_mut().and_then(|f| f.locals.get_mut(id as usize)) {
                    l.in_mem = true;
                }
                mk(
                    TK::AddrOf(b(TExpr {
                        kind: TK::Local(id),
                        ..e
                    })),
                    ptr_ty,
                    pos,
                )
            }
            kind => mk(TK::AddrOf(b(TExpr { kind, ..e })), ptr_ty, pos),
        }
    }

    pub(super) fn retype_ptr(&self, p: TExpr, t: Type) -> TExpr {
        match p.kind {
            TK::Const(v) => konst(v, t, p.pos),
            _ => {
                let pos = p.pos;
                mk(TK::Cast(b(p)), t, pos)
            }
        }
    }

    /// Converts `e` to `to` (no validity check), folding constants.
    pub(super) fn convert(&mut self, e: TExpr, to: &Type) -> TExpr {
        let e = self.rvalue(e);
        if e.ty == *to {
            return e;
        }
        if let TK::Const(v) = e.kind
            && e.ty.is_scalar()
            && to.is_scalar()
        {
            let from = if e.ty.is_ptr() {
                Type::U64
            } else {
                e.ty.clone()
            };
            let t2 = if to.is_ptr() { Type::U64 } else { to.clone() };
            return konst(fold::cast(&from, &t2, v), to.clone(), e.pos);
        }
        let pos = e.pos;
        mk(TK::Cast(b(e)), to.clone(), pos)
    }

    /// Assignment conversion with C's constraints.
    pub(super) fn assign_conv(&mut self, e: TExpr, to: &Type, what: &str) -> CResult<TExpr> {
        let e = self.rvalue(e);
        let from = e.ty.clone();
        let ok = match (to, &from) {
            (t, f) if t.is_arith() && f.is_arith() => true,
            (Type::Bool, f) if f.is_ptr() => true,
            (Type::Ptr(_), Type::Ptr(_)) => true,
            (Type::Ptr(_), f) if f.is_integer() => matches!(e.kind, TK::Const(0)),
            (Type::Struct(a), Type::Struct(c)) => a == c,
            _ => false,
        };
        if !ok {
            let msg = if to.is_ptr() && from.is_integer() {
                format!("{what} makes pointer from integer without a cast")
            } else if to.is_integer() && from.is_ptr() {
                format!("{what} makes integer from pointer without a cast")
            } else {
                format!(
                    "incompatible types in {what}: expected `{}`, found `{}`",
                    self.tname(to),
                    self.tname(&from)
                )
            };
            return self.err(e.pos, msg);
        }
        Ok(self.convert(e, to))
    }

    /// Checks that `e` is a modifiable lvalue; errors point at the operator
    /// (`op_pos`), as gcc and clang do.
    pub(super) fn check_lvalue(&mut self, e: &TExpr, what: &str, op_pos: Pos) -> CResult<()> {
        match (&e.kind, &e.ty) {
            (_, Type::Array(..)) => self.err(op_pos, format!("cannot {what} an array")),
            (_, Type::Func(_)) => self.err(op_pos, format!("cannot {what} a function")),
            (TK::Local(_) | TK::Deref(_) | TK::BitField { .. }, _) => Ok(()),
            _ => self.err(
                op_pos,
                format!("expression is not assignable (cannot {what} an rvalue)"),
            ),
        }
    }

    pub(super) fn scalar_rvalue(&mut self, e: &Expr) -> CResult<TExpr> {
        let t = self.expr(e)?;
        let t = self.rvalue(t);
        if !t.ty.is_scalar() {
            return self.err(
                e.pos,
                format!(
                    "operand of type `{}` where a scalar is required",
                    self.tname(&t.ty)
                ),
            );
        }
        Ok(t)
    }

    /// `(T){...}` (C99 6.5.2.5): in a function, a hidden local of type `T` (an unsized array
    /// completed by the list), zeroed and initialised where the literal is evaluated, as an lvalue:
    /// `*(zero(&t), t.m = v, ..., &t)`; at file scope, a static object of the data image.
    fn compound_literal(
        &mut self,
        ty: &Type,
        init: &crate::front::ast::Init,
        pos: Pos,
    ) -> CResult<TExpr> {
        let ty = self.complete_type(ty, Some(init), pos)?;
        let Some(size) = ty.size(&self.tt) else {
            return self.err(
                pos,
                format!("compound literal of incomplete type `{}`", self.tname(&ty)),
            );
        };
        if self.f.is_none() {
            // At file scope the literal has static storage: an object of the data image.
            let addr = self.alloc_data(size.max(1), ty.align(&self.tt), pos)?;
            let items = self.flatten_init(&ty, init)?;
            self.store_static(addr, items)?;
            return Ok(self.global_lvalue(addr, ty, pos));
        }
        let items = self.flatten_init(&ty, init)?;
        let tmp = self.hidden_local(&ty, pos)?;
        let pt = Type::ptr(ty.clone());
        let base = || {
            mk(
                TK::AddrOf(b(mk(TK::Local(tmp), ty.clone(), pos))),
                pt.clone(),
                pos,
            )
        };
        // Zeroed from a zero object of the data image, then each item stored at its offset.
        let zero = self.alloc_data(size.max(1), ty.align(&self.tt), pos)?;
        let zero = mk(TK::Const(u64::from(zero)), pt.clone(), pos);
        let mut seq = mk(TK::Copy(b(base()), b(zero)), ty.clone(), pos);
        for (off, e) in items {
            let ety = e.ty.clone();
            let bytes = mk(TK::Cast(b(base())), Type::U64, pos);
            let at = mk(
                TK::Bin(
                    TBin::Add,
                    b(bytes),
                    b(konst(u64::from(off), Type::U64, pos)),
                ),
                Type::U64,
                pos,
            );
            let addr = mk(TK::Cast(b(at)), Type::ptr(ety.clone()), pos);
            let store = if ety.is_scalar() {
                let place = mk(TK::Deref(b(addr)), ety.clone(), pos);
                mk(TK::Assign(b(place), b(e)), ety.clone(), pos)
            } else {
                let src = self.struct_source(e)?;
                mk(TK::Copy(b(addr), b(src)), ety.clone(), pos)
            };
            seq = mk(TK::Comma(b(seq), b(store)), ety, pos);
        }
        let at = mk(TK::Comma(b(seq), b(base())), pt, pos);
        Ok(mk(TK::Deref(b(at)), ty, pos))
    }

    /// `__func__`: the enclosing function's name as one `char` array per function (C99 6.4.2.2).
    fn func_name(&mut self, pos: Pos) -> CResult<TExpr> {
        let (name, known) = match &self.f {
            Some(f) => (f.name.clone(), f.func_name),
            None => return Err(super::Fail),
        };
        let n = name.len() as u32 + 1;
        let addr = match known {
            Some(addr) => addr,
            None => {
                let addr = self.alloc_data(n, 1, pos)?;
                if let Some(dst) = self.data.get_mut(addr as usize..addr as usize + name.len()) {
                    dst.copy_from_slice(name.as_bytes());
                }
                if let Some(f) = self.f.as_mut() {
                    f.func_name = Some(addr);
                }
                addr
            }
        };
        let ty = Type::Array(Rc::new(Type::I8), Some(n));
        Ok(self.global_lvalue(addr, ty, pos))
    }

    pub(super) fn string_lit(&mut self, bytes: &[u8], pos: Pos) -> CResult<TExpr> {
        let n = bytes.len() as u32 + 1;
        let addr = self.alloc_data(n, 1, pos)?;
        if let Some(dst) = self
            .data
            .get_mut(addr as usize..addr as usize + bytes.len())
        {
            dst.copy_from_slice(bytes);
        }
        let ty = Type::Array(Rc::new(Type::I8), Some(n));
        Ok(self.global_lvalue(addr, ty, pos))
    }

    /// Checks an expression (no decay: arrays stay arrays, lvalues stay lvalues).
    pub(super) fn expr(&mut self, e: &Expr) -> CResult<TExpr> {
        let pos = e.pos;
        Ok(match &e.kind {
            ExprKind::Int(v, t) => konst(fold::norm(t, *v), t.clone(), pos),
            ExprKind::Float(v, t) => {
                let v = if *t == Type::F32 {
                    f64::from(*v as f32)
                } else {
                    *v
                };
                konst(v.to_bits(), t.clone(), pos)
            }
            ExprKind::Str(bytes) => self.string_lit(bytes, pos)?,
            ExprKind::CompoundLit(t, init) => self.compound_literal(t, init, pos)?,
            ExprKind::Ident(name) => match self.lookup_local(name) {
                Some(LSym::Local(id)) => {
                    let ty = self
                        .f
                        .as_ref()
                        .and_then(|f| f.locals.get(id as usize))
                        .map(|l| l.ty.clone())
                        .ok_or(super::Fail)?;
                    mk(TK::Local(id), ty, pos)
                }
                Some(LSym::ByRef(id)) => {
                    let pty = self
                        .f
                        .as_ref()
                        .and_then(|f| f.locals.get(id as usize))
                        .map(|l| l.ty.clone())
                        .ok_or(super::Fail)?;
                    let ty = pty.pointee().cloned().ok_or(super::Fail)?;
                    mk(TK::Deref(b(mk(TK::Local(id), pty, pos))), ty, pos)
                }
                Some(LSym::Global(a, t)) => self.global_lvalue(a, t, pos),
                // A variable length array: its address (an array's name decays to it).
                Some(LSym::Vla { ptr, .. }) => {
                    let ty = self
                        .f
                        .as_ref()
                        .and_then(|f| f.locals.get(ptr as usize))
                        .map(|l| l.ty.clone())
                        .ok_or(super::Fail)?;
                    mk(TK::Cast(b(mk(TK::Local(ptr), ty.clone(), pos))), ty, pos)
                }
                None => match self.globals.get(name).cloned() {
                    Some(GSym::Var(a, t)) => self.global_lvalue(a, t, pos),
                    Some(GSym::Func(id)) => {
                        let direct = std::mem::take(&mut self.direct_callee);
                        self.funcs[id as usize].used = true;
                        let sig = self.funcs[id as usize].sig.clone();
                        // A library function used as a value: its wrapper, a Carmina function of
                        // the same type (`crate::front::wrappers`), once the unit has it.
                        let wrapper = (!direct && self.funcs[id as usize].intrinsic.is_some())
                            .then(|| crate::front::wrappers::name(name))
                            .map(|w| (self.globals.get(w.as_str()).cloned(), w));
                        match wrapper {
                            Some((Some(GSym::Func(w)), _)) => {
                                self.funcs[w as usize].used = true;
                                mk(TK::FuncRef(w), Type::Func(sig), pos)
                            }
                            Some((_, _)) => {
                                self.addressed.insert(name.clone());
                                mk(TK::FuncRef(id), Type::Func(sig), pos)
                            }
                            None => mk(TK::FuncRef(id), Type::Func(sig), pos),
                        }
                    }
                    None if &**name == "__func__" && self.f.is_some() => self.func_name(pos)?,
                    None => return self.err(pos, format!("use of undeclared identifier `{name}`")),
                },
            },
            ExprKind::Call(callee, args) => self.call(callee, args, pos)?,
            ExprKind::Unary(op, a) => self.unary(*op, a, pos)?,
            ExprKind::IncDec { pre, inc, e: inner } => {
                let lv = self.expr(inner)?;
                let what = if *inc { "increment" } else { "decrement" };
                if call_result(inner) {
                    return self.err(
                        pos,
                        format!("expression is not assignable (cannot {what} an rvalue)"),
                    );
                }
                self.check_lvalue(&lv, what, pos)?;
                let sign = if *inc { 1 } else { -1 };
                let delta = match &lv.ty {
                    Type::Ptr(t) => match t.size(&self.tt) {
                        Some(s) => sign * i64::from(s),
                        None => {
                            return self.err(pos, "arithmetic on a pointer to an incomplete type");
                        }
                    },
                    t if t.is_arith() => sign,
                    t => {
                        return self.err(
                            pos,
                            format!("cannot increment a value of type `{}`", self.tname(t)),
                        );
                    }
                };
                let ty = lv.ty.clone();
                mk(
                    TK::IncDec {
                        lv: b(lv),
                        pre: *pre,
                        delta,
                    },
                    ty,
                    pos,
                )
            }
            ExprKind::Binary(op, l, r) => self.binary(*op, l, r, pos)?,
            ExprKind::Assign(op, l, r) => {
                let lv = self.expr(l)?;
                if call_result(l) {
                    return self.err(
                        pos,
                        "expression is not assignable (cannot assign to an rvalue)",
                    );
                }
                self.check_lvalue(&lv, "assign to", pos)?;
                let rv = self.expr(r)?;
                match op {
                    None => {
                        if let Type::Struct(_) = lv.ty {
                            let rv = self.rvalue(rv);
                            if rv.ty != lv.ty {
                                return self.err(pos, format!("incompatible types in assignment: expected `{}`, found `{}`", self.tname(&lv.ty), self.tname(&rv.ty)));
                            }
                            let ty = lv.ty.clone();
                            let pt = Type::ptr(ty.clone());
                            let s = self.struct_source(rv)?;
                            let d = self.addr_of_lvalue(lv, pt, pos);
                            return Ok(mk(TK::Copy(b(d), b(s)), ty, pos));
                        }
                        let ty = lv.ty.clone();
                        let rv = self.assign_conv(rv, &ty, "assignment")?;
                        mk(TK::Assign(b(lv), b(rv)), ty, pos)
                    }
                    Some(op) => self.compound(*op, lv, rv, pos)?,
                }
            }
            ExprKind::Cond(c, a, x) => {
                let c = self.scalar_rvalue(c)?;
                let a = self.expr(a)?;
                let a = self.rvalue(a);
                let x = self.expr(x)?;
                let x = self.rvalue(x);
                let ty = if a.ty.is_arith() && x.ty.is_arith() {
                    Type::usual(&a.ty, &x.ty)
                } else if a.ty == x.ty
                    || (a.ty.is_ptr() && (x.ty.is_ptr() || matches!(x.kind, TK::Const(0))))
                {
                    a.ty.clone()
                } else if x.ty.is_ptr() && matches!(a.kind, TK::Const(0)) {
                    x.ty.clone()
                } else {
                    return self.err(
                        pos,
                        format!(
                            "type mismatch in conditional expression (`{}` and `{}`)",
                            self.tname(&a.ty),
                            self.tname(&x.ty)
                        ),
                    );
                };
                let a = self.convert(a, &ty);
                let x = self.convert(x, &ty);
                if let TK::Const(v) = c.kind {
                    return Ok(if fold::is_zero(&c.ty, v) { x } else { a });
                }
                mk(TK::Cond(b(c), b(a), b(x)), ty, pos)
            }
            ExprKind::Comma(a, x) => {
                let a = self.expr(a)?;
                let x = self.expr(x)?;
                let x = self.rvalue(x);
                let ty = x.ty.clone();
                mk(TK::Comma(b(a), b(x)), ty, pos)
            }
            ExprKind::Index(a, i) => {
                let a = self.expr(a)?;
                let i = self.expr(i)?;
                let (base, idx) = if a.ty.is_integer() { (i, a) } else { (a, i) };
                let idx = self.rvalue(idx);
                if !idx.ty.is_integer() {
                    return self.err(pos, "array subscript is not an integer");
                }
                let len = match &base.ty {
                    Type::Array(_, Some(n)) => Some(*n),
                    _ => None,
                };
                let base = self.rvalue(base);
                let Type::Ptr(elem) = base.ty.clone() else {
                    return self.err(
                        pos,
                        format!(
                            "subscripted value of type `{}` is neither array nor pointer",
                            self.tname(&base.ty)
                        ),
                    );
                };
                let Some(es) = elem.size(&self.tt) else {
                    return self.err(pos, "subscript of pointer to incomplete type");
                };
                let mut idx = self.convert(idx, &Type::I64);
                if let Some(n) = len {
                    let in_range = matches!(idx.kind, TK::Const(v) if v < u64::from(n));
                    if !in_range {
                        idx = mk(TK::Checked(b(idx), n), Type::I64, pos);
                    }
                }
                let p = self.ptr_add(base, idx, es, pos);
                mk(TK::Deref(b(p)), (*elem).clone(), pos)
            }
            ExprKind::Member(base, name, arrow) => self.member(base, name, *arrow, pos)?,
            ExprKind::Cast(t, a) => {
                let a = self.expr(a)?;
                let a = self.rvalue(a);
                if *t == Type::Void {
                    return Ok(mk(TK::Cast(b(a)), Type::Void, pos));
                }
                if !t.is_scalar() || !a.ty.is_scalar() {
                    return self.err(
                        pos,
                        format!(
                            "invalid cast from `{}` to `{}`",
                            self.tname(&a.ty),
                            self.tname(t)
                        ),
                    );
                }
                if (t.is_ptr() && a.ty.is_float()) || (t.is_float() && a.ty.is_ptr()) {
                    return self.err(pos, "cannot cast between pointer and floating type");
                }
                self.convert(a, t)
            }
            ExprKind::SizeofExpr(a) => {
                // The size a variable length array was given.
                if let ExprKind::Ident(name) = &a.kind
                    && let Some(LSym::Vla { bytes, .. }) = self.lookup_local(name)
                {
                    return Ok(mk(TK::Local(bytes), Type::U64, pos));
                }
                let a = self.expr(a)?;
                if let TK::BitField { .. } = a.kind {
                    return self.err(pos, "invalid application of sizeof to a bit-field");
                }
                match a.ty.size(&self.tt) {
                    Some(s) => konst(u64::from(s), Type::U64, pos),
                    None => {
                        return self.err(
                            pos,
                            format!("invalid application of sizeof to `{}`", self.tname(&a.ty)),
                        );
                    }
                }
            }
            ExprKind::SizeofType(t) => match t.size(&self.tt) {
                Some(s) => konst(u64::from(s), Type::U64, pos),
                None => {
                    return self.err(
                        pos,
                        format!("invalid application of sizeof to `{}`", self.tname(t)),
                    );
                }
            },
        })
    }

    pub(super) fn ptr_add(&mut self, p: TExpr, idx: TExpr, scale: u32, pos: Pos) -> TExpr {
        if let (TK::Const(a), TK::Const(i)) = (&p.kind, &idx.kind) {
            return konst(
                a.wrapping_add(i.wrapping_mul(u64::from(scale))),
                p.ty.clone(),
                pos,
            );
        }
        if let TK::Const(0) = idx.kind {
            return p;
        }
        let ty = p.ty.clone();
        mk(TK::PtrAdd(b(p), b(idx), scale), ty, pos)
    }

    fn unary(&mut self, op: UnOp, a: &Expr, pos: Pos) -> CResult<TExpr> {
        match op {
            UnOp::Neg | UnOp::Plus | UnOp::BitNot => {
                let x = self.expr(a)?;
                let x = self.rvalue(x);
                let okt = if op == UnOp::BitNot {
                    x.ty.is_integer()
                } else {
                    x.ty.is_arith()
                };
                if !okt {
                    return self.err(
                        pos,
                        format!(
                            "invalid operand of type `{}` to unary operator",
                            self.tname(&x.ty)
                        ),
                    );
                }
                let t = x.ty.promote();
                let x = self.convert(x, &t);
                if op == UnOp::Plus {
                    return Ok(x);
                }
                if let TK::Const(v) = x.kind {
                    let r = match (op, t.is_float()) {
                        (UnOp::Neg, true) => (-f64::from_bits(v)).to_bits(),
                        (UnOp::Neg, false) => fold::norm(&t, v.wrapping_neg()),
                        _ => fold::norm(&t, !v),
                    };
                    return Ok(konst(r, t, pos));
                }
                let top = if op == UnOp::Neg {
                    TUn::Neg
                } else {
                    TUn::BitNot
                };
                Ok(mk(TK::Unary(top, b(x)), t, pos))
            }
            UnOp::Not => {
                let x = self.scalar_rvalue(a)?;
                if let TK::Const(v) = x.kind {
                    return Ok(konst(u64::from(fold::is_zero(&x.ty, v)), Type::I32, pos));
                }
                Ok(mk(TK::Unary(TUn::LNot, b(x)), Type::I32, pos))
            }
            UnOp::Deref => {
                let x = self.expr(a)?;
                let x = self.rvalue(x);
                match x.ty.pointee().cloned() {
                    Some(Type::Void) => self.err(pos, "dereferencing a `void*` pointer"),
                    Some(Type::Func(_)) => Ok(x),
                    Some(t) => Ok(mk(TK::Deref(b(x)), t, pos)),
                    None => self.err(
                        pos,
                        format!(
                            "indirection requires a pointer operand (`{}` invalid)",
                            self.tname(&x.ty)
                        ),
                    ),
                }
            }
            UnOp::AddrOf => {
                // A variable length array's address is its first element's (typed so: Psaltria
                // has no pointer-to-VLA type).
                if let ExprKind::Ident(name) = &a.kind
                    && let Some(LSym::Vla { .. }) = self.lookup_local(name)
                {
                    return self.expr(a);
                }
                let x = self.expr(a)?;
                if call_result(a) {
                    return self.err(pos, "cannot take the address of an rvalue");
                }
                match &x.kind {
                    TK::FuncRef(_) => {
                        let t = Type::ptr(x.ty.clone());
                        Ok(TExpr { ty: t, ..x })
                    }
                    TK::Local(_) | TK::Deref(_) => {
                        let t = Type::ptr(x.ty.clone());
                        Ok(self.addr_of_lvalue(x, t, pos))
                    }
                    TK::BitField { .. } => self.err(pos, "cannot take the address of a bit-field"),
                    _ => self.err(pos, "cannot take the address of an rvalue"),
                }
            }
        }
    }

    fn tbin(op: BinOp) -> TBin {
        match op {
            BinOp::Add => TBin::Add,
            BinOp::Sub => TBin::Sub,
            BinOp::Mul => TBin::Mul,
            BinOp::Div => TBin::Div,
            BinOp::Rem => TBin::Rem,
            BinOp::Shl => TBin::Shl,
            BinOp::Shr => TBin::Shr,
            BinOp::Lt => TBin::Lt,
            BinOp::Gt => TBin::Gt,
            BinOp::Le => TBin::Le,
            BinOp::Ge => TBin::Ge,
            BinOp::Eq => TBin::Eq,
            BinOp::Ne => TBin::Ne,
            BinOp::BitAnd => TBin::And,
            BinOp::BitXor => TBin::Xor,
            BinOp::BitOr | BinOp::LogAnd | BinOp::LogOr => TBin::Or,
        }
    }

    /// Builds `a op b` in operand type `t` (both already converted), folding constants.
    fn bin_node(&mut self, op: TBin, a: TExpr, c: TExpr, t: &Type, pos: Pos) -> TExpr {
        let rt = if op.is_cmp() { Type::I32 } else { t.clone() };
        if let (TK::Const(x), TK::Const(y)) = (&a.kind, &c.kind) {
            let ft = if t.is_ptr() { Type::U64 } else { t.clone() };
            if let Some(v) = fold::binary(op, &ft, *x, *y) {
                return konst(v, rt, pos);
            }
        }
        mk(TK::Bin(op, b(a), b(c)), rt, pos)
    }

    fn binary(&mut self, op: BinOp, l: &Expr, r: &Expr, pos: Pos) -> CResult<TExpr> {
        if matches!(op, BinOp::LogAnd | BinOp::LogOr) {
            let a = self.scalar_rvalue(l)?;
            let c = self.scalar_rvalue(r)?;
            if let TK::Const(v) = a.kind {
                let truth = !fold::is_zero(&a.ty, v);
                if truth == (op == BinOp::LogOr) {
                    return Ok(konst(u64::from(truth), Type::I32, pos));
                }
                let ct = if c.ty.is_ptr() {
                    Type::U64
                } else {
                    c.ty.clone()
                };
                let c = self.convert(c, &ct);
                let z = konst(0, ct.clone(), pos);
                return Ok(self.bin_node(TBin::Ne, c, z, &ct, pos));
            }
            let k = if op == BinOp::LogAnd {
                TK::LogAnd(b(a), b(c))
            } else {
                TK::LogOr(b(a), b(c))
            };
            return Ok(mk(k, Type::I32, pos));
        }
        let a = self.expr(l)?;
        let a = self.rvalue(a);
        let c = self.expr(r)?;
        let c = self.rvalue(c);
        let top = Self::tbin(op);
        let (at, ct) = (a.ty.clone(), c.ty.clone());
        // Pointer arithmetic.
        if matches!(op, BinOp::Add | BinOp::Sub) && (at.is_ptr() || ct.is_ptr()) {
            if at.is_ptr() && ct.is_ptr() && op == BinOp::Sub {
                let es = at
                    .pointee()
                    .and_then(|t| t.size(&self.tt))
                    .unwrap_or(1)
                    .max(1);
                return Ok(mk(TK::PtrDiff(b(a), b(c), es), Type::I64, pos));
            }
            let (p, i) = if at.is_ptr() { (a, c) } else { (c, a) };
            if !i.ty.is_integer() || (op == BinOp::Sub && !at.is_ptr()) {
                return self.err(
                    pos,
                    format!(
                        "invalid operands to binary `{}` (`{}` and `{}`)",
                        bin_name(op),
                        self.tname(&at),
                        self.tname(&ct)
                    ),
                );
            }
            let Some(es) = p.ty.pointee().and_then(|t| t.size(&self.tt)) else {
                return self.err(pos, "arithmetic on a pointer to an incomplete type");
            };
            let mut i = self.convert(i, &Type::I64);
            if op == BinOp::Sub {
                let z = konst(0, Type::I64, pos);
                i = self.bin_node(TBin::Sub, z, i, &Type::I64, pos);
            }
            return Ok(self.ptr_add(p, i, es, pos));
        }
        if top.is_cmp() && (at.is_ptr() || ct.is_ptr()) {
            let null_ok = |e: &TExpr| e.ty.is_ptr() || matches!(e.kind, TK::Const(0));
            if !(null_ok(&a) && null_ok(&c)) {
                return self.err(pos, "comparison between pointer and integer");
            }
            let a = self.convert(a, &Type::U64);
            let c = self.convert(c, &Type::U64);
            return Ok(self.bin_node(top, a, c, &Type::U64, pos));
        }
        let int_only = matches!(
            op,
            BinOp::Rem | BinOp::Shl | BinOp::Shr | BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor
        );
        let valid = if int_only {
            at.is_integer() && ct.is_integer()
        } else {
            at.is_arith() && ct.is_arith()
        };
        if !valid {
            return self.err(
                pos,
                format!(
                    "invalid operands to binary `{}` (`{}` and `{}`)",
                    bin_name(op),
                    self.tname(&at),
                    self.tname(&ct)
                ),
            );
        }
        if matches!(op, BinOp::Shl | BinOp::Shr) {
            let t = at.promote();
            let a = self.convert(a, &t);
            let c = self.convert(c, &t);
            return Ok(self.bin_node(top, a, c, &t, pos));
        }
        let t = Type::usual(&at, &ct);
        let a = self.convert(a, &t);
        let c = self.convert(c, &t);
        Ok(self.bin_node(top, a, c, &t, pos))
    }

    fn compound(&mut self, op: BinOp, lv: TExpr, rv: TExpr, pos: Pos) -> CResult<TExpr> {
        let rv = self.rvalue(rv);
        let lt = lv.ty.clone();
        let top = Self::tbin(op);
        if lt.is_ptr() && matches!(op, BinOp::Add | BinOp::Sub) {
            if !rv.ty.is_integer() {
                return self.err(pos, "invalid operands to pointer compound assignment");
            }
            let Some(es) = lt.pointee().and_then(|t| t.size(&self.tt)) else {
                return self.err(pos, "arithmetic on a pointer to an incomplete type");
            };
            let i = self.convert(rv, &Type::I64);
            let s = konst(u64::from(es), Type::I64, pos);
            let scaled = self.bin_node(TBin::Mul, i, s, &Type::I64, pos);
            return Ok(mk(
                TK::CompoundAssign {
                    op: top,
                    lv: b(lv),
                    rhs: b(scaled),
                    opty: Type::I64,
                },
                lt,
                pos,
            ));
        }
        let int_only = matches!(
            op,
            BinOp::Rem | BinOp::Shl | BinOp::Shr | BinOp::BitAnd | BinOp::BitOr | BinOp::BitXor
        );
        let valid = if int_only {
            lt.is_integer() && rv.ty.is_integer()
        } else {
            lt.is_arith() && rv.ty.is_arith()
        };
        if !valid {
            return self.err(
                pos,
                format!(
                    "invalid operands to `{}=` (`{}` and `{}`)",
                    bin_name(op),
                    self.tname(&lt),
                    self.tname(&rv.ty)
                ),
            );
        }
        let opty = if matches!(op, BinOp::Shl | BinOp::Shr) {
            lt.promote()
        } else {
            Type::usual(&lt, &rv.ty)
        };
        let rhs = self.convert(rv, &opty);
        Ok(mk(
            TK::CompoundAssign {
                op: top,
                lv: b(lv),
                rhs: b(rhs),
                opty,
            },
            lt,
            pos,
        ))
    }
}

fn bin_name(op: BinOp) -> &'static str {
    match op {
        BinOp::Add => "+",
        BinOp::Sub => "-",
        BinOp::Mul => "*",
        BinOp::Div => "/",
        BinOp::Rem => "%",
        BinOp::Shl => "<<",
        BinOp::Shr => ">>",
        BinOp::Lt => "<",
        BinOp::Gt => ">",
        BinOp::Le => "<=",
        BinOp::Ge => ">=",
        BinOp::Eq => "==",
        BinOp::Ne => "!=",
        BinOp::BitAnd => "&",
        BinOp::BitXor => "^",
        BinOp::BitOr => "|",
        BinOp::LogAnd => "&&",
        BinOp::LogOr => "||",
    }
}
