//! Function calls: argument conversion against the callee's prototype, intrinsics and host imports,
//! and structs by value (caller-side copies and hidden return slots).

use super::expr::{b, konst, mk};
use super::{CResult, Checker, GSym};
use crate::front::ast::{Expr, ExprKind};
use crate::front::intrinsic_sigs;
use crate::front::source::Pos;
use crate::front::typed::{TExpr, TK};
use crate::front::types::Type;
use std::rc::Rc;

impl Checker<'_> {
    pub(super) fn call(&mut self, callee: &Expr, args: &[Expr], pos: Pos) -> CResult<TExpr> {
        if let ExprKind::Ident(name) = &callee.kind
            && &**name == "__builtin_va_start"
            && self.lookup_local(name).is_none()
        {
            return self.va_start(args, pos);
        }
        // Implicitly available intrinsics.
        if let ExprKind::Ident(name) = &callee.kind
            && self.lookup_local(name).is_none()
            && !self.globals.contains_key(name)
        {
            if let Some((_, sig)) = intrinsic_sigs::lookup(name) {
                self.declare_func(name, &Rc::new(sig), callee.pos, false)?;
            } else {
                return self.err(callee.pos, format!("call to undeclared function `{name}`"));
            }
        }
        self.direct_callee = matches!(callee.kind, ExprKind::Ident(_));
        let f = self.expr(callee);
        self.direct_callee = false;
        let f = f?;
        let (target, sig, fname) = match f.kind {
            TK::FuncRef(id) => {
                let sig = self.funcs[id as usize].sig.clone();
                (None, sig, self.funcs[id as usize].name.to_string())
            }
            _ => {
                let f = self.rvalue(f);
                match f.ty.pointee() {
                    Some(Type::Func(sig)) => {
                        let sig = sig.clone();
                        (Some(f), sig, "function pointer".to_string())
                    }
                    _ => {
                        return self.err(
                            pos,
                            format!(
                                "called object of type `{}` is not a function",
                                self.tname(&f.ty)
                            ),
                        );
                    }
                }
            }
        };
        let fid = match &callee.kind {
            ExprKind::Ident(n) if target.is_none() => match self.globals.get(n) {
                Some(GSym::Func(id)) => Some(*id),
                _ => None,
            },
            _ => None,
        };
        if self.c89
            && let Some(id) = fid
            && let Some(f) = self.funcs.get(id as usize)
            && f.intrinsic.is_some()
            && intrinsic_sigs::C99_ONLY.contains(&&*f.name)
        {
            let msg = format!(
                "`{}` is a C99 library function: `--std c89` refuses it",
                f.name
            );
            self.diags.error(callee.pos, msg);
        }
        let np = sig.params.len();
        if !sig.unspecified && (args.len() < np || (args.len() > np && !sig.variadic)) {
            return self.err(
                pos,
                format!(
                    "too {} arguments to {} `{fname}` (expected {np}, have {})",
                    if args.len() < np { "few" } else { "many" },
                    if target.is_some() {
                        "call through"
                    } else {
                        "function"
                    },
                    args.len()
                ),
            );
        }
        let mut targs = Vec::with_capacity(args.len());
        let mut failed = false;
        for (k, a) in args.iter().enumerate() {
            let Ok(ta) = self.expr(a) else {
                failed = true;
                continue;
            };
            let r = if let Some(pt) = sig.params.get(k).filter(|_| !sig.unspecified) {
                self.assign_conv(ta, pt, &format!("argument {} of `{fname}`", k + 1))
            } else {
                let ta = self.rvalue(ta);
                if matches!(ta.ty, Type::Struct(_)) && !sig.unspecified {
                    // Copied into slots of the variable-argument block (below).
                    Ok(ta)
                } else if !ta.ty.is_scalar() {
                    self.err(
                        a.pos,
                        if sig.unspecified {
                            "struct arguments to a function without a prototype are not supported"
                        } else {
                            "struct arguments to `...` are not supported"
                        },
                    )
                } else {
                    let t = if ta.ty == Type::F32 {
                        Type::F64
                    } else {
                        ta.ty.promote()
                    };
                    Ok(self.convert(ta, &t))
                }
            };
            match r {
                Ok(t) => targs.push(t),
                Err(_) => failed = true,
            }
        }
        if failed {
            return Err(super::Fail);
        }
        // Variable arguments of a Carmina function (a library function called through a
        // pointer is its wrapper, a Carmina function): 8-byte slots in a block of the caller's
        // frame.
        let script =
            target.is_some() || fid.is_some_and(|id| self.funcs[id as usize].intrinsic.is_none());
        if sig.variadic && script && !sig.unspecified {
            let extras = targs.split_off(np.min(targs.len()));
            let block = self.va_block(extras, pos)?;
            targs.push(block);
        } else if let Some(x) = targs
            .iter()
            .skip(np)
            .find(|x| matches!(x.ty, Type::Struct(_)))
        {
            return self.err(
                x.pos,
                format!(
                    "struct arguments to the `...` of library function `{fname}` are not supported"
                ),
            );
        }
        // Struct arguments: pass the address of a copy in the caller's frame.
        for ta in &mut targs {
            if let Type::Struct(_) = ta.ty {
                let a = std::mem::replace(ta, konst(0, Type::I32, pos));
                *ta = self.struct_arg(a)?;
            }
        }
        let ret = sig.ret.clone();
        let mut call_ty = ret.clone();
        if let Type::Struct(_) = ret {
            // Hidden first argument: the address of a return slot in the caller's frame.
            let slot = self.hidden_local(&ret, pos)?;
            let pt = Type::ptr(ret.clone());
            let addr = mk(
                TK::AddrOf(b(mk(TK::Local(slot), ret.clone(), pos))),
                pt.clone(),
                pos,
            );
            targs.insert(0, addr);
            call_ty = pt;
        }
        let call = match (target, fid) {
            (None, Some(id)) => mk(TK::Call(id, targs), call_ty, pos),
            (Some(t), _) => mk(TK::CallPtr(b(t), targs, sig), call_ty, pos),
            (None, None) => return self.err(pos, "bad call"),
        };
        Ok(if let Type::Struct(_) = ret {
            // The call yields the slot's address; the value is the object there.
            mk(TK::Deref(b(call)), ret, pos)
        } else {
            call
        })
    }

    /// `__builtin_va_start(last)` (what `va_start` expands to): the address of the current
    /// variadic function's variable arguments.
    fn va_start(&mut self, args: &[Expr], pos: Pos) -> CResult<TExpr> {
        let Some(f) = self.f.as_ref() else {
            return self.err(pos, "`va_start` outside of a function");
        };
        let (Some(va), last) = (f.va, f.last_param.clone()) else {
            return self.err(pos, "`va_start` used in a function with fixed arguments");
        };
        let named = match args {
            [a] => match &a.kind {
                ExprKind::Ident(n) => Some(n.clone()),
                _ => None,
            },
            _ => None,
        };
        if named.is_none() || named != last {
            return self.err(
                pos,
                format!(
                    "the second argument of `va_start` must be the last named parameter{}",
                    last.map(|l| format!(" (`{l}`)")).unwrap_or_default()
                ),
            );
        }
        Ok(mk(TK::Local(va), Type::ptr(Type::I8), pos))
    }

    /// Stores the promoted variable arguments `extras` in 8-byte slots of a fresh block in
    /// the caller's frame (a struct in as many consecutive slots as its size needs, which is what
    /// `va_arg` steps over); yields the block's address (evaluating the stores first).
    fn va_block(&mut self, extras: Vec<TExpr>, pos: Pos) -> CResult<TExpr> {
        let mut first_slot = Vec::with_capacity(extras.len());
        let mut slots = 0u32;
        for x in &extras {
            first_slot.push(slots);
            let size = match x.ty {
                Type::Struct(_) => x.ty.size(&self.tt).ok_or(super::Fail)?,
                _ => 8,
            };
            slots = slots
                .checked_add(size.div_ceil(8).max(1))
                .ok_or(super::Fail)?;
        }
        let n = slots.max(1);
        let slot_ty = Type::U64;
        let block_ty = Type::Array(Rc::new(slot_ty.clone()), Some(n));
        let Some(f) = self.f.as_mut() else {
            return self.err(pos, "call outside of a function");
        };
        let id = f.locals.len() as u32;
        f.locals.push(crate::front::typed::LocalInfo {
            name: "<va block>".into(),
            ty: block_ty.clone(),
            in_mem: true,
        });
        let slot_ptr = Type::ptr(slot_ty);
        let base = mk(
            TK::AddrOf(b(mk(TK::Local(id), block_ty, pos))),
            slot_ptr.clone(),
            pos,
        );
        let mut out = base.clone();
        for (k, x) in extras.into_iter().enumerate().rev() {
            if !x.ty.is_scalar() && !matches!(x.ty, Type::Struct(_)) {
                return self.err(x.pos, "this argument cannot be passed to `...`");
            }
            let slot = u64::from(first_slot[k]);
            let at = mk(
                TK::PtrAdd(b(base.clone()), b(konst(slot, Type::I64, pos)), 8),
                slot_ptr.clone(),
                pos,
            );
            let typed = mk(TK::Cast(b(at)), Type::ptr(x.ty.clone()), pos);
            let store = if let Type::Struct(_) = x.ty {
                let ty = x.ty.clone();
                let src = self.struct_source(x)?;
                mk(TK::Copy(b(typed), b(src)), ty, pos)
            } else {
                mk(
                    TK::Assign(b(mk(TK::Deref(b(typed)), x.ty.clone(), pos)), b(x.clone())),
                    x.ty,
                    pos,
                )
            };
            out = mk(TK::Comma(b(store), b(out.clone())), slot_ptr.clone(), pos);
        }
        Ok(out)
    }

    /// A fresh memory local of struct type `ty` (argument copy or return slot).
    pub(super) fn hidden_local(&mut self, ty: &Type, pos: Pos) -> CResult<u32> {
        if ty.size(&self.tt).is_none() {
            return self.err(
                pos,
                format!("struct value of incomplete type `{}`", self.tname(ty)),
            );
        }
        let Some(f) = self.f.as_mut() else {
            return self.err(pos, "struct call outside of a function");
        };
        let id = f.locals.len() as u32;
        f.locals.push(crate::front::typed::LocalInfo {
            name: "<struct tmp>".into(),
            ty: ty.clone(),
            in_mem: true,
        });
        Ok(id)
    }

    /// The address of a struct value used as a source: an lvalue's own address, or — for the value
    /// of a struct assignment `(b = c)`, which is not an lvalue (C89 3.3.16) — the address of its
    /// left operand, kept in a hidden local so it is evaluated once: `(t = &b, *t = c, t)`.
    pub(super) fn struct_source(&mut self, v: TExpr) -> CResult<TExpr> {
        let pos = v.pos;
        let ty = v.ty.clone();
        let pt = Type::ptr(ty.clone());
        if matches!(v.kind, TK::Local(_) | TK::Deref(_)) {
            return Ok(self.addr_of_lvalue(v, pt, pos));
        }
        let (d, s) = match v.kind {
            TK::Copy(d, s) => (d, s),
            // `(e, s)`: e, then the address of s.
            TK::Comma(first, second) => {
                let addr = self.struct_source(*second)?;
                return Ok(mk(TK::Comma(first, b(addr)), pt, pos));
            }
            // `c ? s1 : s2`: the address of the one chosen.
            TK::Cond(c, x, y) => {
                let (x, y) = (self.struct_source(*x)?, self.struct_source(*y)?);
                return Ok(mk(TK::Cond(c, b(x), b(y)), pt, pos));
            }
            _ => return self.err(pos, "struct value must be an lvalue here"),
        };
        let t = self.hidden_local(&pt, pos)?;
        let local = || mk(TK::Local(t), pt.clone(), pos);
        let keep = mk(TK::Assign(b(local()), d), pt.clone(), pos);
        let copy = mk(TK::Copy(b(local()), s), ty, pos);
        Ok(mk(
            TK::Comma(
                b(keep),
                b(mk(TK::Comma(b(copy), b(local())), pt.clone(), pos)),
            ),
            pt,
            pos,
        ))
    }

    /// Lowers a struct-valued argument to a pointer to a private copy.
    pub(super) fn struct_arg(&mut self, a: TExpr) -> CResult<TExpr> {
        let pos = a.pos;
        let ty = a.ty.clone();
        let pt = Type::ptr(ty.clone());
        if let TK::Deref(p) = &a.kind
            && matches!(p.kind, TK::Call(..) | TK::CallPtr(..))
        {
            // Already a fresh temporary (the return slot of another call).
            return Ok(self.addr_of_lvalue(a, pt, pos));
        }
        let src = self.struct_source(a)?;
        let tmp = self.hidden_local(&ty, pos)?;
        let dst = mk(
            TK::AddrOf(b(mk(TK::Local(tmp), ty.clone(), pos))),
            pt.clone(),
            pos,
        );
        let copy = mk(TK::Copy(b(dst.clone()), b(src)), ty, pos);
        Ok(mk(TK::Comma(b(copy), b(dst)), pt, pos))
    }

    /// `return e;` in a struct-returning function: copy `e` into the caller's slot
    /// (local `sret` holds its address) and return that address.
    pub(super) fn struct_return(&mut self, e: TExpr, sret: u32, pos: Pos) -> CResult<TExpr> {
        let ty = e.ty.clone();
        let pt = Type::ptr(ty.clone());
        let src = self.struct_source(e)?;
        let dst = mk(TK::Local(sret), pt, pos);
        Ok(mk(TK::Copy(b(dst), b(src)), ty, pos))
    }
}
