//! C99 variable length arrays (6.7.5.2) declared as local variables: `T a[n]` with `n` not a
//! constant (the first dimension only; `T` complete).
//!
//! The declaration evaluates `n`, computes the size in bytes and allocates the array
//! (`TK::VlaAlloc`: a trap for a size below zero, or when it does not fit); the name denotes its
//! address (as an array's does, decayed), `sizeof a` the size it was given. The array is freed at
//! every return of the function (`TFunc::vla`, the compiler's returns), and when its declaration
//! is executed again (a loop, a backward `goto`: the array of the time before is dead by C's
//! lifetimes) before the new one is made, so a loop over variable length arrays runs in the
//! memory of one. It lives on the heap rather than the call's memory stack: the dispatch loop
//! then needs no instruction of its own for it (adding one shifts its code generation by 2-4 %
//! of the instructions of every kernel, measured with cachegrind). A `longjmp` out of the
//! function leaves its arrays allocated.

use super::expr::{b, konst, mk};
use super::{CResult, Checker, LSym, LocalInfo};
use crate::front::ast::{Decl, Expr, Storage};
use crate::front::typed::{TBin, TExpr, TK, TStmt};
use crate::front::types::Type;

impl Checker<'_> {
    /// The declaration of a variable length array `d` of size `size` (module doc).
    pub(super) fn vla_decl(&mut self, d: &Decl, size: &Expr) -> CResult<Option<TStmt>> {
        let pos = d.pos;
        match d.storage {
            Storage::None => {}
            Storage::Typedef => {
                return self.err(pos, "a variable length array cannot be a typedef here");
            }
            Storage::Static | Storage::Extern => {
                return self.err(
                    pos,
                    format!(
                        "variable length array `{}` cannot be static or extern",
                        d.name
                    ),
                );
            }
        }
        if d.init.is_some() {
            return self.err(pos, "a variable length array cannot be initialized");
        }
        let Type::Array(elem, None) = &d.ty else {
            return self.err(pos, "the array size is not a constant");
        };
        let elem = (**elem).clone();
        let Some(elem_size) = elem.size(&self.tt) else {
            return self.err(
                pos,
                format!(
                    "variable length array `{}` of incomplete type `{}`",
                    d.name,
                    self.tname(&elem)
                ),
            );
        };
        let n = self.expr(size)?;
        if !n.ty.is_integer() {
            return self.err(
                size.pos,
                format!(
                    "the size of variable length array `{}` has type `{}`, not an integer type",
                    d.name,
                    self.tname(&n.ty)
                ),
            );
        }
        // Sign-extended first: a negative count stays negative for the allocation's check.
        let n = self.convert(n, &Type::I64);
        let n = self.convert(n, &Type::U64);
        let ptr_ty = Type::ptr(elem);
        let hidden = |c: &mut Checker<'_>, what: &str, ty: Type| -> CResult<u32> {
            let f = c.ctx()?;
            let id = f.locals.len() as u32;
            f.locals.push(LocalInfo {
                name: format!("<vla {what} of {}>", d.name).into(),
                ty,
                in_mem: false,
            });
            Ok(id)
        };
        let ptr = hidden(self, "address", ptr_ty.clone())?;
        let bytes = hidden(self, "size", Type::U64)?;
        self.ctx()?.vla.push(ptr);
        let local = |id: u32, ty: &Type| mk(TK::Local(id), ty.clone(), pos);
        let set = |id: u32, ty: &Type, v: TExpr| {
            TStmt::Expr(mk(TK::Assign(b(local(id, ty)), b(v)), ty.clone(), pos))
        };
        let size_bytes = mk(
            TK::Bin(
                TBin::Mul,
                b(n),
                b(konst(u64::from(elem_size), Type::U64, pos)),
            ),
            Type::U64,
            pos,
        );
        let code = vec![
            set(bytes, &Type::U64, size_bytes),
            // The array this declaration made the time before, if any.
            TStmt::Expr(mk(TK::VlaFree(b(local(ptr, &ptr_ty))), Type::Void, pos)),
            set(
                ptr,
                &ptr_ty,
                mk(
                    TK::VlaAlloc(b(local(bytes, &Type::U64))),
                    ptr_ty.clone(),
                    pos,
                ),
            ),
        ];
        if let Some(s) = self.ctx()?.scopes.last_mut() {
            s.insert(d.name.clone(), LSym::Vla { ptr, bytes });
        }
        Ok(Some(TStmt::Block(code)))
    }
}
