//! Statements: blocks (declarations mixed with statements, scopes), `if`,
//! loops, `switch`/`case`/`default`, jumps and labels.

use super::{Fail, PResult, Parser, Sym, is_keyword};
use crate::front::ast::*;
use std::collections::HashMap;
use std::rc::Rc;

impl Parser<'_> {
    pub(super) fn block(&mut self) -> PResult<Stmt> {
        let pos = self.pos();
        self.expect("{")?;
        self.scopes.push(HashMap::new());
        let mut stmts = Vec::new();
        let mut failed = false;
        while !self.is("}") {
            if self.at_eof() {
                self.scopes.pop();
                return self.error(pos, "unterminated block: expected `}`");
            }
            if self.diags.full() {
                break;
            }
            let start = self.i;
            let is_decl = self.is_type_start() && !self.peek_at(1).is(":");
            if is_decl
                && self.c89
                && stmts
                    .iter()
                    .any(|s: &Stmt| !matches!(s.kind, StmtKind::Decl(..)))
            {
                let at = self.pos();
                let _ = self.c99(at, "a declaration after a statement");
            }
            match self.block_item() {
                Ok(s) => stmts.push(s),
                Err(Fail) => {
                    failed = true;
                    self.sync();
                    if self.i == start {
                        self.i += 1;
                    }
                }
            }
        }
        self.scopes.pop();
        self.expect("}")?;
        let _ = failed;
        Ok(Stmt {
            kind: StmtKind::Block(stmts),
            pos,
        })
    }

    pub(super) fn block_item(&mut self) -> PResult<Stmt> {
        // `Name x...` where `Name` is not declared: a declaration with an unknown type.
        if let (Some(a), Some(b)) = (self.peek().ident(), self.peek_at(1).ident())
            && !is_keyword(a)
            && !is_keyword(b)
            && self.lookup(a).is_none()
        {
            let msg = format!("unknown type name `{a}`");
            return self.error(self.pos(), msg);
        }
        if self.is_type_start() && !self.peek_at(1).is(":") {
            let pos = self.pos();
            let (base, storage) = self.decl_specs(true)?;
            let mut decls = Vec::new();
            if !self.is(";") {
                loop {
                    let ((name, ty, dpos, _), vla) = self.declarator_vla(base.clone())?;
                    let Some(name) = name else {
                        return self.error(dpos, "expected a declarator name");
                    };
                    let init = if self.eat("=") {
                        Some(self.initializer()?)
                    } else {
                        None
                    };
                    self.declare(
                        name.clone(),
                        if storage == Storage::Typedef {
                            Sym::Typedef(ty.clone())
                        } else {
                            Sym::Var
                        },
                    );
                    decls.push(Decl {
                        name,
                        ty,
                        init,
                        storage,
                        pos: dpos,
                        vla,
                    });
                    if !self.eat(",") {
                        break;
                    }
                }
            }
            self.expect(";")?;
            return Ok(Stmt {
                kind: StmtKind::Decl(decls),
                pos,
            });
        }
        self.stmt()
    }

    pub(super) fn stmt(&mut self) -> PResult<Stmt> {
        self.enter()?;
        let r = self.stmt_inner();
        self.leave();
        r
    }

    pub(super) fn sub_stmt(&mut self) -> PResult<Box<Stmt>> {
        // A declaration as the body of if/while/for gets its own scope.
        self.scopes.push(HashMap::new());
        let r = self.stmt();
        self.scopes.pop();
        r.map(Box::new)
    }

    pub(super) fn stmt_inner(&mut self) -> PResult<Stmt> {
        let kw = self.peek().ident().cloned();
        // C99 6.8.4p3, 6.8.5p5: a selection or iteration statement is a block of its own, so a
        // tag or enumeration constant its controlling expression declares ends with it (in C89
        // it stays visible after). `for` opens its scope itself.
        if !self.c89 && matches!(kw.as_deref(), Some("if" | "while" | "do" | "switch")) {
            self.scopes.push(HashMap::new());
            let r = self.stmt_kind();
            self.scopes.pop();
            return r;
        }
        self.stmt_kind()
    }

    fn stmt_kind(&mut self) -> PResult<Stmt> {
        let pos = self.pos();
        let kw = self.peek().ident().cloned();
        let kind = match kw.as_deref() {
            Some("if") => {
                self.i += 1;
                self.expect("(")?;
                let c = self.expr()?;
                self.expect(")")?;
                let t = self.sub_stmt()?;
                let e = if self.eat_kw("else") {
                    Some(self.sub_stmt()?)
                } else {
                    None
                };
                StmtKind::If(c, t, e)
            }
            Some("while") => {
                self.i += 1;
                self.expect("(")?;
                let c = self.expr()?;
                self.expect(")")?;
                StmtKind::While(c, self.sub_stmt()?)
            }
            Some("do") => {
                self.i += 1;
                let body = self.sub_stmt()?;
                if !self.eat_kw("while") {
                    return self.error(self.pos(), "expected `while` after do body");
                }
                self.expect("(")?;
                let c = self.expr()?;
                self.expect(")")?;
                self.expect(";")?;
                StmtKind::DoWhile(body, c)
            }
            Some("for") => {
                self.i += 1;
                self.expect("(")?;
                self.scopes.push(HashMap::new());
                let r = (|| {
                    let init = if self.eat(";") {
                        None
                    } else if self.is_type_start() {
                        let at = self.pos();
                        self.c99(at, "a declaration in `for`")?;
                        Some(Box::new(self.block_item()?))
                    } else {
                        let e = self.expr()?;
                        let p = e.pos;
                        self.expect(";")?;
                        Some(Box::new(Stmt {
                            kind: StmtKind::Expr(e),
                            pos: p,
                        }))
                    };
                    let cond = if self.is(";") {
                        None
                    } else {
                        Some(self.expr()?)
                    };
                    self.expect(";")?;
                    let step = if self.is(")") {
                        None
                    } else {
                        Some(self.expr()?)
                    };
                    self.expect(")")?;
                    let body = self.sub_stmt()?;
                    Ok(StmtKind::For(init, cond, step, body))
                })();
                self.scopes.pop();
                r?
            }
            Some("switch") => {
                self.i += 1;
                self.expect("(")?;
                let c = self.expr()?;
                self.expect(")")?;
                StmtKind::Switch(c, self.sub_stmt()?)
            }
            Some("case") => {
                self.i += 1;
                let e = self.cond_expr()?;
                let v = self.const_int(&e)?;
                if self.eat("...") {
                    return self.error(pos, "case ranges are not supported");
                }
                self.expect(":")?;
                StmtKind::Case(v, Box::new(self.case_body()?))
            }
            Some("default") => {
                self.i += 1;
                self.expect(":")?;
                StmtKind::Default(Box::new(self.case_body()?))
            }
            Some("break") => {
                self.i += 1;
                self.expect(";")?;
                StmtKind::Break
            }
            Some("continue") => {
                self.i += 1;
                self.expect(";")?;
                StmtKind::Continue
            }
            Some("return") => {
                self.i += 1;
                let e = if self.is(";") {
                    None
                } else {
                    Some(self.expr()?)
                };
                self.expect(";")?;
                StmtKind::Return(e)
            }
            Some("goto") => {
                self.i += 1;
                let (l, _) = self.ident()?;
                self.expect(";")?;
                StmtKind::Goto(l)
            }
            Some(s) if !is_keyword(s) && self.peek_at(1).is(":") => {
                let l: Rc<str> = s.into();
                self.i += 2;
                StmtKind::Label(l, Box::new(self.case_body()?))
            }
            _ => {
                if self.is("{") {
                    return self.block();
                }
                if self.eat(";") {
                    StmtKind::Empty
                } else {
                    let e = self.expr()?;
                    self.expect(";")?;
                    StmtKind::Expr(e)
                }
            }
        };
        Ok(Stmt { kind, pos })
    }

    /// The statement after a label: a declaration is allowed there too (C23).
    pub(super) fn case_body(&mut self) -> PResult<Stmt> {
        if self.is("}") {
            return Ok(Stmt {
                kind: StmtKind::Empty,
                pos: self.pos(),
            });
        }
        self.block_item()
    }
}
