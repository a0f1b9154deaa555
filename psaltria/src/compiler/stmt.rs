//! Statement lowering: structured control flow → labels and branches.

use super::FnGen;
use crate::front::typed::{TExpr, TK, TStmt};
use crate::front::types::{Class, Type};
use crate::vm::ir::{Cmp, FPREG, Instr};

impl FnGen<'_> {
    /// Whether assigning to `lv` stores to memory (not to a register local).
    fn is_memory_lvalue(&self, lv: &TExpr) -> bool {
        match &lv.kind {
            TK::Deref(_) => true,
            TK::Local(id) => self
                .local_off
                .get(*id as usize)
                .copied()
                .flatten()
                .is_some(),
            _ => false,
        }
    }

    fn reset_temps(&mut self) {
        self.next = self.nlocals;
    }

    fn full_expr(&mut self, e: &TExpr) {
        // A discarded post-increment is a pre-increment (no copy of the old value).
        if let TK::IncDec {
            lv,
            pre: false,
            delta,
        } = &e.kind
        {
            let pre = TExpr {
                kind: TK::IncDec {
                    lv: lv.clone(),
                    pre: true,
                    delta: *delta,
                },
                ty: e.ty.clone(),
                pos: e.pos,
            };
            self.expr(&pre, None);
        } else if let TK::Assign(lv, rv) = &e.kind
            && let TK::Cast(inner) = &rv.kind
            && matches!(lv.ty, Type::I8 | Type::U8 | Type::I16 | Type::U16)
            && rv.ty == lv.ty
            && inner.ty.is_integer()
            && inner.ty.size(self.tt).unwrap_or(0) >= lv.ty.size(self.tt).unwrap_or(u32::MAX)
            && self.is_memory_lvalue(lv)
        {
            // A discarded narrowing store to memory: the store itself truncates, so the
            // conversion of the stored value is not needed.
            self.set_pos(e.pos);
            let l = self.lvalue(lv);
            let v = self.expr(inner, None);
            self.set_pos(e.pos);
            self.write_lv(l, &lv.ty, v);
        } else {
            self.expr(e, None);
        }
        self.reset_temps();
    }

    fn cond_branch(&mut self, e: &TExpr, when: bool, label: u32) {
        self.branch(e, when, label);
        self.reset_temps();
    }

    pub(crate) fn stmt(&mut self, s: &TStmt) {
        match s {
            TStmt::Expr(e) => self.full_expr(e),
            TStmt::Block(v) => {
                for st in v {
                    self.stmt(st);
                }
            }
            TStmt::If(c, t, e) => {
                let els = self.new_label();
                self.cond_branch(c, false, els);
                self.stmt(t);
                match e {
                    Some(e) => {
                        let end = self.new_label();
                        self.emit(Instr::Jmp(end));
                        self.place(els);
                        self.stmt(e);
                        self.place(end);
                    }
                    None => self.place(els),
                }
            }
            TStmt::While(c, body) => {
                // Inverted loop: the test is duplicated in front so that body and test form one
                // basic block (one fuel charge per iteration, on the backward branch).
                let (top, cont, end) = (self.new_label(), self.new_label(), self.new_label());
                self.cond_branch(c, false, end);
                self.place(top);
                self.loop_body(body, cont, end);
                self.place(cont);
                self.cond_branch(c, true, top);
                self.place(end);
            }
            TStmt::DoWhile(body, c) => {
                let (top, cont, end) = (self.new_label(), self.new_label(), self.new_label());
                self.place(top);
                self.loop_body(body, cont, end);
                self.place(cont);
                self.cond_branch(c, true, top);
                self.place(end);
            }
            TStmt::For(init, c, step, body) => {
                if let Some(i) = init {
                    self.stmt(i);
                }
                let (top, cont, test, end) = (
                    self.new_label(),
                    self.new_label(),
                    self.new_label(),
                    self.new_label(),
                );
                if let Some(c) = c {
                    self.cond_branch(c, false, end);
                }
                self.place(top);
                self.loop_body(body, cont, end);
                self.place(cont);
                if let Some(st) = step {
                    self.full_expr(st);
                }
                self.place(test);
                match c {
                    Some(c) => self.cond_branch(c, true, top),
                    None => self.emit(Instr::Jmp(top)),
                }
                self.place(end);
            }
            TStmt::Switch {
                cond,
                body,
                cases,
                default,
            } => {
                let r = self.expr(cond, None);
                let end = self.new_label();
                for (v, id) in cases {
                    let l = self.case_labels.get(*id as usize).copied().unwrap_or(end);
                    if cond.ty.class() == Class::I32 {
                        self.emit(Instr::br_cmp_i32_imm(Cmp::Eq, r, *v as u32 as i32, l));
                    } else {
                        let k = self.konst64(*v);
                        let t = self.tmp();
                        self.emit(Instr::ConstI64(t, k));
                        self.emit(Instr::CmpI64(Cmp::Eq, t, r, t));
                        self.emit(Instr::BrIf(t, l));
                    }
                }
                let dl = default
                    .and_then(|d| self.case_labels.get(d as usize).copied())
                    .unwrap_or(end);
                self.emit(Instr::Jmp(dl));
                self.reset_temps();
                self.breaks.push(end);
                self.stmt(body);
                self.breaks.pop();
                self.place(end);
            }
            TStmt::Case(id) => {
                if let Some(l) = self.case_labels.get(*id as usize).copied() {
                    self.place(l);
                }
            }
            TStmt::Break => {
                if let Some(l) = self.breaks.last().copied() {
                    self.emit(Instr::Jmp(l));
                }
            }
            TStmt::Continue => {
                if let Some(l) = self.continues.last().copied() {
                    self.emit(Instr::Jmp(l));
                }
            }
            TStmt::Return(e, pos) => {
                self.set_pos(*pos);
                match e {
                    Some(e) => {
                        let r = self.expr(e, None);
                        // (The value first: it may read a variable length array.)
                        self.free_vlas();
                        self.emit(Instr::Ret(r));
                    }
                    None => {
                        self.free_vlas();
                        self.emit(Instr::RetVoid);
                    }
                }
                self.reset_temps();
            }
            TStmt::Goto(id, pos) => {
                self.set_pos(*pos);
                if let Some(l) = self.goto_labels.get(*id as usize).copied() {
                    self.emit(Instr::Jmp(l));
                }
            }
            TStmt::Label(id) => {
                if let Some(l) = self.goto_labels.get(*id as usize).copied() {
                    self.place(l);
                }
            }
            TStmt::InitLocal { local, zero, items } => {
                let l = *local as usize;
                match self.local_off.get(l).copied().flatten() {
                    None => {
                        if let Some((_, e)) = items.first() {
                            let r = self.local_reg[l];
                            self.expr(e, Some(r));
                        }
                    }
                    Some(off) => {
                        let single_copy = items.len() == 1 && !items[0].1.ty.is_scalar();
                        if *zero && !single_copy {
                            let size = self.local_size(l);
                            let t = self.tmp();
                            self.emit(Instr::LocalAddr(t, off));
                            self.emit(Instr::MemZero(t, size));
                        }
                        for (o, e) in items {
                            if !e.ty.is_scalar() {
                                // struct initialised from another struct
                                let size = e.ty.size(self.tt).unwrap_or(0);
                                let p = TExpr {
                                    kind: TK::AddrOf(Box::new(e.clone())),
                                    ty: crate::front::types::Type::ptr(e.ty.clone()),
                                    pos: e.pos,
                                };
                                let src = self.expr(&p, None);
                                let d = self.tmp();
                                self.emit(Instr::LocalAddr(d, off + o));
                                self.emit(Instr::MemCopy(d, src, size));
                                continue;
                            }
                            let v = self.expr(e, None);
                            let st = self.store_op(&e.ty, v, FPREG, (off + o) as i32);
                            self.emit(st);
                        }
                    }
                }
                self.reset_temps();
            }
            TStmt::Empty => {}
        }
    }

    fn local_size(&self, _l: usize) -> u32 {
        self.local_sizes.get(_l).copied().unwrap_or(0)
    }

    fn loop_body(&mut self, body: &TStmt, cont: u32, end: u32) {
        self.breaks.push(end);
        self.continues.push(cont);
        self.stmt(body);
        self.breaks.pop();
        self.continues.pop();
    }
}
