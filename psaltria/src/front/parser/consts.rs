//! Integer constant expressions (enum values, array sizes, case labels),
//! folded at parse time with C's integer semantics.

use super::{PResult, Parser};
use crate::front::ast::*;
use crate::front::types::Type;

impl Parser<'_> {
    // ----- integer constant expressions -----
    pub(super) fn const_int(&mut self, e: &Expr) -> PResult<i64> {
        match self.eval_const(e) {
            Ok(v) => Ok(v),
            Err(m) => self.error(e.pos, m),
        }
    }

    pub(super) fn eval_const(&self, e: &Expr) -> Result<i64, String> {
        Ok(match &e.kind {
            ExprKind::Int(v, t) => {
                if *t == Type::I32 {
                    *v as i64 as i32 as i64
                } else {
                    *v as i64
                }
            }
            ExprKind::Unary(op, a) => {
                let a = self.eval_const(a)?;
                match op {
                    UnOp::Neg => a.wrapping_neg(),
                    UnOp::Plus => a,
                    UnOp::Not => i64::from(a == 0),
                    UnOp::BitNot => !a,
                    _ => return Err("expression is not an integer constant".into()),
                }
            }
            ExprKind::Binary(op, a, b) => {
                let a = self.eval_const(a)?;
                let b = self.eval_const(b)?;
                match op {
                    BinOp::Add => a.wrapping_add(b),
                    BinOp::Sub => a.wrapping_sub(b),
                    BinOp::Mul => a.wrapping_mul(b),
                    BinOp::Div | BinOp::Rem => {
                        if b == 0 {
                            return Err("division by zero in constant expression".into());
                        }
                        if *op == BinOp::Div {
                            a.wrapping_div(b)
                        } else {
                            a.wrapping_rem(b)
                        }
                    }
                    BinOp::Shl => a.wrapping_shl(b as u32),
                    BinOp::Shr => a.wrapping_shr(b as u32),
                    BinOp::Lt => i64::from(a < b),
                    BinOp::Gt => i64::from(a > b),
                    BinOp::Le => i64::from(a <= b),
                    BinOp::Ge => i64::from(a >= b),
                    BinOp::Eq => i64::from(a == b),
                    BinOp::Ne => i64::from(a != b),
                    BinOp::BitAnd => a & b,
                    BinOp::BitXor => a ^ b,
                    BinOp::BitOr => a | b,
                    BinOp::LogAnd => i64::from(a != 0 && b != 0),
                    BinOp::LogOr => i64::from(a != 0 || b != 0),
                }
            }
            ExprKind::Cond(c, a, b) => {
                if self.eval_const(c)? != 0 {
                    self.eval_const(a)?
                } else {
                    self.eval_const(b)?
                }
            }
            ExprKind::Cast(t, a) => {
                let v = self.eval_const(a)?;
                match t {
                    Type::Bool => i64::from(v != 0),
                    Type::I8 => v as i8 as i64,
                    Type::U8 => v as u8 as i64,
                    Type::I16 => v as i16 as i64,
                    Type::U16 => v as u16 as i64,
                    Type::I32 => v as i32 as i64,
                    Type::U32 => v as u32 as i64,
                    Type::I64 | Type::U64 => v,
                    _ => return Err("expression is not an integer constant".into()),
                }
            }
            ExprKind::SizeofType(t) => match t.size(&self.types) {
                Some(s) => i64::from(s),
                None => {
                    return Err(format!(
                        "sizeof of incomplete type `{}`",
                        t.name(&self.types)
                    ));
                }
            },
            ExprKind::Comma(_, b) => self.eval_const(b)?,
            _ => return Err("expression is not an integer constant".into()),
        })
    }
}
