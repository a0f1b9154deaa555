//! Expressions: comma, assignment, conditional, binary operators by
//! precedence climbing, unary/cast/`sizeof`, postfix and primary expressions.

use super::literals::{char_value, number};
use super::{PResult, Parser, Sym, is_keyword};
use crate::front::ast::*;
use crate::front::lexer::{Tok, unescape};
use crate::front::types::Type;

impl Parser<'_> {
    /// Full expression (with comma).
    pub fn expr(&mut self) -> PResult<Expr> {
        let mut e = self.assign_expr()?;
        while self.is(",") {
            let pos = self.pos();
            self.i += 1;
            let r = self.assign_expr()?;
            e = Expr {
                kind: ExprKind::Comma(Box::new(e), Box::new(r)),
                pos,
            };
            self.enter()?;
        }
        Ok(e)
    }

    pub(super) fn assign_expr(&mut self) -> PResult<Expr> {
        self.enter()?;
        let d = self.depth;
        let r = self.assign_inner();
        self.depth = d;
        self.leave();
        r
    }

    pub(super) fn assign_inner(&mut self) -> PResult<Expr> {
        let lhs = self.cond_expr()?;
        let Tok::Punct(p) = self.peek().tok.clone() else {
            return Ok(lhs);
        };
        let op = match p {
            "=" => None,
            "+=" => Some(BinOp::Add),
            "-=" => Some(BinOp::Sub),
            "*=" => Some(BinOp::Mul),
            "/=" => Some(BinOp::Div),
            "%=" => Some(BinOp::Rem),
            "<<=" => Some(BinOp::Shl),
            ">>=" => Some(BinOp::Shr),
            "&=" => Some(BinOp::BitAnd),
            "^=" => Some(BinOp::BitXor),
            "|=" => Some(BinOp::BitOr),
            _ => return Ok(lhs),
        };
        let pos = self.pos();
        self.i += 1;
        let rhs = self.assign_expr()?;
        Ok(Expr {
            kind: ExprKind::Assign(op, Box::new(lhs), Box::new(rhs)),
            pos,
        })
    }

    pub(super) fn cond_expr(&mut self) -> PResult<Expr> {
        let c = self.binary(0)?;
        if self.is("?") {
            let pos = self.pos();
            self.i += 1;
            self.enter()?;
            let a = self.expr()?;
            self.expect(":")?;
            let b = self.cond_expr()?;
            self.leave();
            return Ok(Expr {
                kind: ExprKind::Cond(Box::new(c), Box::new(a), Box::new(b)),
                pos,
            });
        }
        Ok(c)
    }

    pub(super) fn binary(&mut self, min: u8) -> PResult<Expr> {
        let mut l = self.unary()?;
        let start_depth = self.depth;
        while let Tok::Punct(p) = self.peek().tok {
            let (prec, op) = match p {
                "||" => (1, BinOp::LogOr),
                "&&" => (2, BinOp::LogAnd),
                "|" => (3, BinOp::BitOr),
                "^" => (4, BinOp::BitXor),
                "&" => (5, BinOp::BitAnd),
                "==" => (6, BinOp::Eq),
                "!=" => (6, BinOp::Ne),
                "<" => (7, BinOp::Lt),
                ">" => (7, BinOp::Gt),
                "<=" => (7, BinOp::Le),
                ">=" => (7, BinOp::Ge),
                "<<" => (8, BinOp::Shl),
                ">>" => (8, BinOp::Shr),
                "+" => (9, BinOp::Add),
                "-" => (9, BinOp::Sub),
                "*" => (10, BinOp::Mul),
                "/" => (10, BinOp::Div),
                "%" => (10, BinOp::Rem),
                _ => break,
            };
            if prec <= min {
                break;
            }
            let pos = self.pos();
            self.i += 1;
            // Left-nested chains deepen the tree: count them against the nesting limit.
            self.enter()?;
            let r = self.binary(prec)?;
            l = Expr {
                kind: ExprKind::Binary(op, Box::new(l), Box::new(r)),
                pos,
            };
        }
        self.depth = start_depth;
        Ok(l)
    }

    pub(super) fn unary(&mut self) -> PResult<Expr> {
        self.enter()?;
        let r = self.unary_inner();
        self.leave();
        r
    }

    pub(super) fn unary_inner(&mut self) -> PResult<Expr> {
        let pos = self.pos();
        let Tok::Punct(p) = self.peek().tok else {
            if self.is_kw("sizeof") {
                self.i += 1;
                if self.is("(") && {
                    self.i += 1;
                    let ts = self.is_type_start();
                    self.i -= 1;
                    ts
                } {
                    self.i += 1;
                    let t = self.type_name()?;
                    self.expect(")")?;
                    return Ok(Expr {
                        kind: ExprKind::SizeofType(t),
                        pos,
                    });
                }
                let e = self.unary()?;
                return Ok(Expr {
                    kind: ExprKind::SizeofExpr(Box::new(e)),
                    pos,
                });
            }
            return self.postfix();
        };
        let op = match p {
            "-" => UnOp::Neg,
            "+" => UnOp::Plus,
            "!" => UnOp::Not,
            "~" => UnOp::BitNot,
            "*" => UnOp::Deref,
            "&" => UnOp::AddrOf,
            "++" | "--" => {
                self.i += 1;
                let e = self.unary()?;
                return Ok(Expr {
                    kind: ExprKind::IncDec {
                        pre: true,
                        inc: p == "++",
                        e: Box::new(e),
                    },
                    pos,
                });
            }
            "(" => {
                self.i += 1;
                if self.is_type_start() {
                    let t = self.type_name()?;
                    self.expect(")")?;
                    if self.is("{") {
                        self.c99(pos, "a compound literal")?;
                        let init = self.initializer()?;
                        let lit = Expr {
                            kind: ExprKind::CompoundLit(t, Box::new(init)),
                            pos,
                        };
                        return self.postfix_ops(lit);
                    }
                    let e = self.unary()?;
                    return Ok(Expr {
                        kind: ExprKind::Cast(t, Box::new(e)),
                        pos,
                    });
                }
                self.i -= 1;
                return self.postfix();
            }
            _ => return self.postfix(),
        };
        self.i += 1;
        let e = self.unary()?;
        Ok(Expr {
            kind: ExprKind::Unary(op, Box::new(e)),
            pos,
        })
    }

    pub(super) fn postfix(&mut self) -> PResult<Expr> {
        let e = self.primary()?;
        self.postfix_ops(e)
    }

    /// The postfix operators (`[]`, `()`, `.`, `->`, `++`, `--`) applied to `e`.
    fn postfix_ops(&mut self, mut e: Expr) -> PResult<Expr> {
        let d = self.depth;
        loop {
            let pos = self.pos();
            if self.eat("[") {
                let i = self.expr()?;
                self.expect("]")?;
                e = Expr {
                    kind: ExprKind::Index(Box::new(e), Box::new(i)),
                    pos,
                };
            } else if self.eat("(") {
                let mut args = Vec::new();
                if !self.is(")") {
                    loop {
                        args.push(self.assign_expr()?);
                        if !self.eat(",") {
                            break;
                        }
                    }
                }
                self.expect(")")?;
                let cpos = e.pos;
                e = Expr {
                    kind: ExprKind::Call(Box::new(e), args),
                    pos: cpos,
                };
            } else if self.is(".") || self.is("->") {
                let arrow = self.is("->");
                self.i += 1;
                let (m, _) = self.ident()?;
                e = Expr {
                    kind: ExprKind::Member(Box::new(e), m, arrow),
                    pos,
                };
            } else if self.is("++") || self.is("--") {
                let inc = self.is("++");
                self.i += 1;
                e = Expr {
                    kind: ExprKind::IncDec {
                        pre: false,
                        inc,
                        e: Box::new(e),
                    },
                    pos,
                };
            } else {
                break;
            }
            self.enter()?;
        }
        self.depth = d;
        Ok(e)
    }

    pub(super) fn primary(&mut self) -> PResult<Expr> {
        let t = self.peek().clone();
        let pos = t.pos;
        let kind = match &t.tok {
            Tok::Num(s) => {
                self.i += 1;
                number(s)
                    .ok_or(())
                    .or_else(|_| self.error(pos, format!("invalid number `{s}`")))?
            }
            Tok::Char(s) => {
                self.i += 1;
                match char_value(s) {
                    Some(v) => ExprKind::Int(v as u64, Type::I32),
                    None => return self.error(pos, format!("invalid character literal {s}")),
                }
            }
            Tok::Str(_) => {
                let mut bytes = Vec::new();
                while let Tok::Str(s) = &self.peek().tok {
                    let s = s.clone();
                    let p = self.pos();
                    self.i += 1;
                    let body = &s[1..s.len().saturating_sub(1).max(1)];
                    match unescape(body) {
                        Ok(b) => bytes.extend(b),
                        Err(m) => return self.error(p, m),
                    }
                }
                ExprKind::Str(bytes)
            }
            Tok::Ident(s) => {
                if is_keyword(s) {
                    return self.error(pos, format!("expected expression, found `{s}`"));
                }
                self.i += 1;
                if &**s == "__func__" {
                    let s = s.clone();
                    self.c99(pos, &format!("`{s}`"))?;
                }
                match self.lookup(s) {
                    Some(Sym::Enum(v)) => ExprKind::Int(*v as u64, Type::I32),
                    Some(Sym::Typedef(_)) => {
                        return self.error(pos, format!("unexpected type name `{s}`"));
                    }
                    _ => ExprKind::Ident(s.clone()),
                }
            }
            Tok::Punct("(") => {
                self.i += 1;
                let e = self.expr()?;
                self.expect(")")?;
                return Ok(e);
            }
            _ => {
                let found = if self.at_eof() {
                    "end of file".to_string()
                } else {
                    format!("`{}`", t.spell())
                };
                return self.error(pos, format!("expected expression, found {found}"));
            }
        };
        Ok(Expr { kind, pos })
    }
}
