//! Initialisers: completing `T a[] = {...}` types and flattening brace lists
//! (with brace elision and string literals for char arrays) into
//! `(offset, converted scalar)` stores.

use super::expr::{b, konst, mk};
use super::fold::norm;
use super::{CResult, Checker};
use crate::front::ast::{Designator, Expr, ExprKind, Init};
use crate::front::source::Pos;
use crate::front::typed::{TBin, TExpr, TK};
use crate::front::types::Type;
use std::rc::Rc;

fn is_char(t: &Type) -> bool {
    matches!(t, Type::I8 | Type::U8)
}

fn string_of(e: &Expr) -> Option<&[u8]> {
    match &e.kind {
        ExprKind::Str(b) => Some(b),
        _ => None,
    }
}

impl Checker<'_> {
    /// Completes an array type of unknown size from its initialiser.
    pub(super) fn complete_type(
        &mut self,
        ty: &Type,
        init: Option<&Init>,
        pos: Pos,
    ) -> CResult<Type> {
        let Type::Array(elem, None) = ty else {
            return Ok(ty.clone());
        };
        let n = match init {
            None => return self.err(pos, "array size missing and no initializer"),
            Some(Init::Expr(e)) => match string_of(e) {
                Some(b) if is_char(elem) => b.len() as u32 + 1,
                _ => return self.err(pos, "array initializer must be a brace-enclosed list"),
            },
            Some(Init::Designated(_, _, dpos)) => {
                return self.err(*dpos, "a designator outside a brace-enclosed list");
            }
            Some(Init::List(items, _)) => {
                if elem.size(&self.tt).is_none() {
                    return self.err(pos, "array has incomplete element type");
                }
                // The size is one past the highest element initialised, designated or not.
                let mut idx = 0;
                let (mut i, mut n) = (0u32, 0u32);
                let mut scratch = Vec::new();
                while idx < items.len() {
                    if let Init::Designated(ds, _, dpos) = &items[idx] {
                        let Some(Designator::Index(k)) = ds.first() else {
                            return self.err(*dpos, "a member designator in an array initializer");
                        };
                        i = self.designated_index(*k, u32::MAX - 1, *dpos)?;
                        let (rest, init) = (&ds[1..], &items[idx]);
                        if let Init::Designated(_, init, _) = init {
                            self.init_designated(elem, 0, rest, init, *dpos, &mut scratch)?;
                        }
                        idx += 1;
                    } else {
                        self.init_member(elem, 0, items, &mut idx, &mut scratch)?;
                    }
                    i += 1;
                    n = n.max(i);
                }
                n
            }
        };
        let t = Type::Array(Rc::clone(elem), Some(n));
        if t.size(&self.tt).is_none_or(|s| s > self.memory_bytes) {
            return self.err(pos, "array too large");
        }
        Ok(t)
    }

    /// Flattens an initialiser for an object of type `ty`.
    pub(super) fn flatten_init(&mut self, ty: &Type, init: &Init) -> CResult<Vec<(u32, TExpr)>> {
        let mut out = Vec::new();
        match init {
            Init::Expr(e) => {
                if let (Type::Array(el, _), Some(b)) = (ty, string_of(e))
                    && is_char(el)
                {
                    self.string_init(ty, 0, b, e.pos, &mut out)?;
                } else if ty.is_scalar() {
                    let te = self.expr(e)?;
                    let te = self.assign_conv(te, ty, "initialization")?;
                    out.push((0, te));
                } else if let Type::Struct(_) = ty {
                    let te = self.expr(e)?;
                    if te.ty != *ty {
                        return self.err(
                            e.pos,
                            format!(
                                "cannot initialize `{}` from `{}`",
                                self.tname(ty),
                                self.tname(&te.ty)
                            ),
                        );
                    }
                    out.push((0, te));
                } else {
                    return self.err(e.pos, "array initializer must be a brace-enclosed list");
                }
            }
            Init::List(items, pos) => {
                let mut idx = 0;
                if ty.is_scalar() {
                    self.init_member(ty, 0, items, &mut idx, &mut out)?;
                } else {
                    self.init_agg(ty, 0, items, &mut idx, true, &mut out)?;
                }
                if idx < items.len() {
                    return self.err(*pos, "excess elements in initializer");
                }
            }
            Init::Designated(_, _, pos) => {
                return self.err(*pos, "a designator outside a brace-enclosed list");
            }
        }
        Ok(out)
    }

    fn string_init(
        &mut self,
        ty: &Type,
        off: u32,
        b: &[u8],
        pos: Pos,
        out: &mut Vec<(u32, TExpr)>,
    ) -> CResult<()> {
        let Type::Array(el, Some(n)) = ty else {
            return self.err(pos, "bad string initializer");
        };
        if b.len() > *n as usize {
            return self.err(pos, "initializer-string for char array is too long");
        }
        for (i, c) in b.iter().enumerate() {
            let v = crate::front::check::fold::norm(el, u64::from(*c));
            out.push((
                off + i as u32,
                TExpr {
                    kind: TK::Const(v),
                    ty: (**el).clone(),
                    pos,
                },
            ));
        }
        Ok(())
    }

    /// Initialises the aggregate `ty` at `off` from `items[*idx..]`: its own brace list when
    /// `braced` (designators then move the position within it, C99 6.7.8), else the items that
    /// brace elision gives it (a designator ends them: it belongs to the enclosing list).
    #[allow(clippy::too_many_arguments)]
    fn init_agg(
        &mut self,
        ty: &Type,
        off: u32,
        items: &[Init],
        idx: &mut usize,
        braced: bool,
        out: &mut Vec<(u32, TExpr)>,
    ) -> CResult<()> {
        match ty {
            Type::Array(elem, n) => {
                let n = n.unwrap_or(u32::MAX);
                let es = elem.size(&self.tt).unwrap_or(0);
                let mut i = 0;
                while *idx < items.len() {
                    if let Init::Designated(ds, init, dpos) = &items[*idx] {
                        if !braced {
                            break;
                        }
                        let Some((Designator::Index(k), rest)) = ds.split_first() else {
                            return self.err(*dpos, "a member designator in an array initializer");
                        };
                        let k = self.designated_index(*k, n, *dpos)?;
                        let at = off.wrapping_add(k.wrapping_mul(es));
                        self.init_designated(elem, at, rest, init, *dpos, out)?;
                        *idx += 1;
                        i = k + 1;
                        continue;
                    }
                    if i >= n {
                        break;
                    }
                    self.init_member(elem, off.wrapping_add(i.wrapping_mul(es)), items, idx, out)?;
                    i += 1;
                }
                Ok(())
            }
            Type::Struct(id) => {
                let Some(s) = self.tt.structs.get(*id as usize).cloned() else {
                    return Err(super::Fail);
                };
                let fields = if s.is_union {
                    &s.fields[..s.fields.len().min(1)]
                } else {
                    &s.fields[..]
                };
                // Bit-fields sharing a storage unit become one item: their values masked,
                // shifted into place and or-ed (a unit holds nothing but bit-fields).
                let mut unit_at: Option<u32> = None;
                let mut fi = 0;
                while *idx < items.len() {
                    if let Init::Designated(ds, init, dpos) = &items[*idx] {
                        if !braced {
                            break;
                        }
                        let Some((Designator::Field(name), rest)) = ds.split_first() else {
                            return self.err(*dpos, "an index designator in a struct initializer");
                        };
                        let Some(k) = s.fields.iter().position(|f| f.name == *name) else {
                            return self.err(
                                *dpos,
                                format!("`{}` has no member named `{name}`", self.tname(ty)),
                            );
                        };
                        let f = &s.fields[k];
                        if f.bits.is_some() {
                            return self.err(*dpos, "a designated bit-field is not supported");
                        }
                        self.init_designated(&f.ty, off + f.offset, rest, init, *dpos, out)?;
                        *idx += 1;
                        fi = k + 1;
                        unit_at = None;
                        continue;
                    }
                    let Some(f) = fields.get(fi) else {
                        break;
                    };
                    fi += 1;
                    let start = out.len();
                    self.init_member(&f.ty, off + f.offset, items, idx, out)?;
                    let Some((shift, width)) = f.bits else {
                        unit_at = None;
                        continue;
                    };
                    if out.len() != start + 1 {
                        continue;
                    }
                    let Some((o, v)) = out.pop() else {
                        continue;
                    };
                    let placed = bits_into_unit(v, &f.ty, shift, width);
                    match out.last_mut() {
                        Some((po, prev)) if unit_at == Some(o) && *po == o => {
                            let p = std::mem::replace(prev, konst(0, f.ty.clone(), placed.pos));
                            *prev = or_bits(p, placed);
                        }
                        _ => out.push((o, placed)),
                    }
                    unit_at = Some(o);
                }
                Ok(())
            }
            _ => self.init_member(ty, off, items, idx, out),
        }
    }

    /// A designated element's index, within the array's `n` elements.
    fn designated_index(&mut self, k: i64, n: u32, pos: Pos) -> CResult<u32> {
        match u32::try_from(k) {
            Ok(k) if k < n => Ok(k),
            _ => self.err(
                pos,
                format!("array index {k} in initializer is out of bounds"),
            ),
        }
    }

    /// `designators = init` for the object of type `ty` at `off`: each designator steps into a
    /// member or an element, the initialiser fills what it reaches.
    fn init_designated(
        &mut self,
        ty: &Type,
        off: u32,
        designators: &[Designator],
        init: &Init,
        pos: Pos,
        out: &mut Vec<(u32, TExpr)>,
    ) -> CResult<()> {
        match designators.split_first() {
            None => {
                let mut j = 0;
                self.init_member(ty, off, std::slice::from_ref(init), &mut j, out)
            }
            Some((Designator::Index(k), rest)) => {
                let Type::Array(elem, n) = ty else {
                    return self.err(
                        pos,
                        format!("an index designator for `{}`, not an array", self.tname(ty)),
                    );
                };
                let k = self.designated_index(*k, n.unwrap_or(u32::MAX), pos)?;
                let es = elem.size(&self.tt).unwrap_or(0);
                self.init_designated(
                    elem,
                    off.wrapping_add(k.wrapping_mul(es)),
                    rest,
                    init,
                    pos,
                    out,
                )
            }
            Some((Designator::Field(name), rest)) => {
                let field = match ty {
                    Type::Struct(id) => self
                        .tt
                        .structs
                        .get(*id as usize)
                        .and_then(|s| s.fields.iter().find(|f| f.name == *name).cloned()),
                    _ => None,
                };
                let Some(f) = field else {
                    return self.err(
                        pos,
                        format!("`{}` has no member named `{name}`", self.tname(ty)),
                    );
                };
                if f.bits.is_some() {
                    return self.err(pos, "a designated bit-field is not supported");
                }
                self.init_designated(&f.ty, off + f.offset, rest, init, pos, out)
            }
        }
    }

    fn init_member(
        &mut self,
        ty: &Type,
        off: u32,
        items: &[Init],
        idx: &mut usize,
        out: &mut Vec<(u32, TExpr)>,
    ) -> CResult<()> {
        let Some(item) = items.get(*idx) else {
            return Ok(());
        };
        let aggregate = !ty.is_scalar();
        match item {
            Init::List(sub, pos) => {
                *idx += 1;
                let mut j = 0;
                if aggregate {
                    if sub.len() == 1
                        && let (Type::Array(el, _), Init::Expr(e)) = (ty, &sub[0])
                        && let Some(b) = string_of(e)
                        && is_char(el)
                    {
                        return self.string_init(ty, off, b, e.pos, out);
                    }
                    self.init_agg(ty, off, sub, &mut j, true, out)?;
                } else {
                    self.init_member(ty, off, sub, &mut j, out)?;
                }
                if j < sub.len() {
                    return self.err(*pos, "excess elements in initializer");
                }
                Ok(())
            }
            Init::Designated(_, _, pos) => self.err(
                *pos,
                "a designator for a scalar (designators name members and elements)",
            ),
            Init::Expr(e) => {
                if let (Type::Array(el, _), Some(b)) = (ty, string_of(e))
                    && is_char(el)
                {
                    *idx += 1;
                    return self.string_init(ty, off, b, e.pos, out);
                }
                // A struct member initialised by a struct value (`.hi = p`, `{(struct P){1, 2}}`)
                // takes it whole; anything else starts brace elision. Only expressions that can
                // have a struct type are looked at first (a literal or arithmetic never can).
                if let Type::Struct(_) = ty
                    && matches!(
                        e.kind,
                        ExprKind::CompoundLit(..)
                            | ExprKind::Ident(_)
                            | ExprKind::Call(..)
                            | ExprKind::Member(..)
                            | ExprKind::Index(..)
                    )
                {
                    let te = self.expr(e)?;
                    if te.ty == *ty {
                        *idx += 1;
                        out.push((off, te));
                        return Ok(());
                    }
                }
                if aggregate {
                    return self.init_agg(ty, off, items, idx, false, out);
                }
                *idx += 1;
                let te = self.expr(e)?;
                let te = self.assign_conv(te, ty, "initialization")?;
                out.push((off, te));
                Ok(())
            }
        }
    }
}

/// `(v & (2^width - 1)) << shift`, in the unit's type (folded when `v` is a constant).
fn bits_into_unit(v: TExpr, ty: &Type, shift: u8, width: u8) -> TExpr {
    // A `_Bool` unit is stored as the byte it is.
    let ty = if *ty == Type::Bool { &Type::U8 } else { ty };
    let low = if width >= 64 {
        u64::MAX
    } else {
        (1u64 << width) - 1
    };
    if let TK::Const(c) = v.kind {
        return konst(norm(ty, (c & low) << shift), ty.clone(), v.pos);
    }
    let v = if v.ty == *ty {
        v
    } else {
        let pos = v.pos;
        mk(TK::Cast(b(v)), ty.clone(), pos)
    };
    let pos = v.pos;
    let masked = mk(
        TK::Bin(TBin::And, b(v), b(konst(norm(ty, low), ty.clone(), pos))),
        ty.clone(),
        pos,
    );
    mk(
        TK::Bin(
            TBin::Shl,
            b(masked),
            b(konst(u64::from(shift), ty.clone(), pos)),
        ),
        ty.clone(),
        pos,
    )
}

/// `a | b` of two placed bit-field values (folded when both are constants).
fn or_bits(a: TExpr, c: TExpr) -> TExpr {
    let (ty, pos) = (a.ty.clone(), a.pos);
    if let (TK::Const(x), TK::Const(y)) = (&a.kind, &c.kind) {
        return konst(x | y, ty, pos);
    }
    mk(TK::Bin(TBin::Or, b(a), b(c)), ty, pos)
}
