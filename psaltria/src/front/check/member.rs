//! Member access: `s.m` and `p->m`, through anonymous struct and union members at any depth
//! (`TypeTable::member`), bit-fields included.

use super::expr::{b, konst, mk};
use super::{CResult, Checker};
use crate::front::ast::Expr;
use crate::front::source::Pos;
use crate::front::typed::{TExpr, TK};
use crate::front::types::Type;

impl Checker<'_> {
    /// `base.name` (`base->name` with `arrow`).
    pub(super) fn member(
        &mut self,
        base: &Expr,
        name: &str,
        arrow: bool,
        pos: Pos,
    ) -> CResult<TExpr> {
        let base = self.expr(base)?;
        let (addr, sid) = if arrow {
            let p = self.rvalue(base);
            match p.ty.pointee() {
                Some(Type::Struct(id)) => {
                    let id = *id;
                    (p, id)
                }
                _ => {
                    return self.err(
                        pos,
                        format!(
                            "`->` applied to non-struct-pointer type `{}`",
                            self.tname(&p.ty)
                        ),
                    );
                }
            }
        } else {
            let Type::Struct(id) = base.ty else {
                return self.err(
                    pos,
                    format!(
                        "`.{name}` applied to non-struct type `{}`",
                        self.tname(&base.ty)
                    ),
                );
            };
            if !matches!(base.kind, TK::Local(_) | TK::Deref(_)) {
                return self.err(pos, "member access on a non-lvalue struct is not supported");
            }
            let pt = Type::ptr(base.ty.clone());
            (self.addr_of_lvalue(base, pt, pos), id)
        };
        let Some(sd) = self.tt.structs.get(sid as usize) else {
            return Err(super::Fail);
        };
        if !sd.complete {
            let sn = self.tname(&Type::Struct(sid));
            return self.err(pos, format!("member access into incomplete type `{sn}`"));
        }
        let Some(f) = self.tt.member(sid, name) else {
            let sn = self.tname(&Type::Struct(sid));
            return self.err(pos, format!("no member named `{name}` in `{sn}`"));
        };
        let p = self.retype_ptr(addr, Type::ptr(Type::U8));
        let off = konst(u64::from(f.offset), Type::I64, pos);
        let p = self.ptr_add(p, off, 1, pos);
        let p = self.retype_ptr(p, Type::ptr(f.ty.clone()));
        let unit = mk(TK::Deref(b(p)), f.ty.clone(), pos);
        Ok(match f.bits {
            Some((shift, width)) => mk(
                TK::BitField {
                    unit: b(unit),
                    shift,
                    width,
                },
                f.ty,
                pos,
            ),
            None => unit,
        })
    }
}
