//! Compiler: typed AST → register IR. Assigns registers (locals get fixed
//! registers, temporaries are stack-allocated per statement), lays out the
//! memory frame for address-taken locals and aggregates, lowers control flow
//! to branches and finally inserts per-basic-block fuel instructions.

mod expr;
mod lvalue;
mod stmt;

use crate::front::source::{Diags, Pos};
use crate::front::typed::{TFunc, TStmt, TUnit};
use crate::front::types::{Type, TypeTable};
use crate::program::{FuncInfo, IPos, Import, Program, Scalar};
use crate::vm::ir::{Instr, R};
use std::collections::HashMap;

/// How a call to a checked function id is lowered.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Target {
    Func(u32),
    Import(u32),
    Intrinsic(u16),
}

/// Compiles a checked unit into a program.
pub fn compile_unit(
    unit: TUnit,
    tt: &TypeTable,
    diags: &mut Diags,
    max_regs: u32,
) -> Option<Program> {
    // Resolve call targets.
    let mut targets = Vec::with_capacity(unit.funcs.len());
    let mut funcs_out: Vec<(u32, &TFunc)> = Vec::new();
    let mut imports = Vec::new();
    let mut import_sigs = Vec::new();
    for (i, f) in unit.funcs.iter().enumerate() {
        if let Some(body) = &f.body {
            targets.push(Some(Target::Func(funcs_out.len() as u32)));
            funcs_out.push((i as u32, body));
        } else if let Some(id) = f.intrinsic {
            targets.push(Some(Target::Intrinsic(id)));
        } else if f.used {
            let by_value = |t: &Type| matches!(t, Type::Struct(_));
            if f.sig.params.iter().any(by_value) || by_value(&f.sig.ret) {
                diags.error(
                    f.pos,
                    format!(
                        "host function `{}` cannot take or return a struct/union by value (pass a pointer)",
                        f.name
                    ),
                );
                targets.push(None);
                continue;
            }
            let ps: Option<Vec<Scalar>> = f.sig.params.iter().map(Scalar::of).collect();
            let (Some(ps), Some(r)) = (ps, Scalar::of(&f.sig.ret)) else {
                diags.error(
                    f.pos,
                    format!(
                        "host function `{}` must have scalar parameters and result",
                        f.name
                    ),
                );
                targets.push(None);
                continue;
            };
            if f.sig.variadic {
                diags.error(
                    f.pos,
                    format!("host function `{}` cannot be variadic", f.name),
                );
            }
            targets.push(Some(Target::Import(imports.len() as u32)));
            imports.push(Import {
                name: f.name.to_string(),
                params: ps.iter().map(|p| p.val_type()).collect(),
                ret: r.val_type(),
            });
            import_sigs.push((ps, r));
        } else {
            targets.push(None);
        }
    }
    let mut prog = Program {
        code: Vec::new(),
        pos: Vec::new(),
        files: (0..)
            .map_while(|i| {
                if i < u32::MAX {
                    Some(diags.sources.name(i).to_string())
                } else {
                    None
                }
            })
            .take_while(|n| n != "<unknown>")
            .collect(),
        funcs: Vec::new(),
        by_name: HashMap::new(),
        imports,
        import_sigs,
        consts: Vec::new(),
        fuel: Vec::new(),
        data: unit.data,
        init_func: None,
        jit: Default::default(),
    };
    let mut consts: HashMap<u64, u32> = HashMap::new();
    let mut all: Vec<(String, &TFunc, Vec<Type>, Type)> = Vec::new();
    for (fid, body) in &funcs_out {
        let f = &unit.funcs[*fid as usize];
        // Struct parameters and the hidden return-slot parameter are pointers.
        let params = body.locals[..(body.nparams as usize).min(body.locals.len())]
            .iter()
            .map(|l| l.ty.clone())
            .collect();
        all.push((f.name.to_string(), body, params, f.sig.ret.clone()));
    }
    let init_body;
    if !unit.global_init.is_empty() {
        init_body = TFunc {
            nparams: 0,
            locals: Vec::new(),
            body: TStmt::Block(unit.global_init.into_iter().map(TStmt::Expr).collect()),
            nlabels: 0,
            ncases: 0,
            pos: Pos::default(),
            vla: Vec::new(),
        };
        prog.init_func = Some(all.len() as u32);
        all.push(("<init>".to_string(), &init_body, Vec::new(), Type::Void));
    }
    for (name, body, params, ret) in all {
        let mut g = FnGen::new(
            tt,
            &targets,
            &unit.funcs,
            &mut consts,
            &mut prog.consts,
            diags,
            body,
            ret.clone(),
        );
        g.gen_function(body);
        let (code, pos, fuel) = g.finish();
        let nregs = g.max_reg;
        let frame_size = g.frame_size;
        if nregs > max_regs {
            diags.error(
                body.pos,
                format!("function `{name}` needs {nregs} registers (limit {max_regs})"),
            );
        }
        let entry = prog.code.len() as u32;
        for mut ins in code {
            if let Some(t) = ins.target() {
                ins.set_target(t + entry);
            }
            prog.code.push(ins);
        }
        prog.pos.extend(pos);
        prog.fuel.extend(fuel);
        let params = params
            .iter()
            .map(|p| Scalar::of(p).unwrap_or(Scalar::U64))
            .collect();
        let ret = match ret {
            Type::Struct(_) => Scalar::Ptr,
            r => Scalar::of(&r).unwrap_or(Scalar::Void),
        };
        if !name.starts_with('<') {
            prog.by_name.insert(name.clone(), prog.funcs.len() as u32);
        }
        prog.funcs.push(FuncInfo {
            name,
            entry,
            nregs,
            frame_size,
            params,
            ret,
        });
    }
    if diags.has_errors() { None } else { Some(prog) }
}

/// Per-function code generator.
pub(crate) struct FnGen<'a> {
    pub tt: &'a TypeTable,
    pub targets: &'a [Option<Target>],
    pub funcs: &'a [crate::front::typed::FuncEntry],
    pub const_map: &'a mut HashMap<u64, u32>,
    pub consts: &'a mut Vec<u64>,
    pub diags: &'a mut Diags,
    pub code: Vec<Instr>,
    pub ipos: Vec<IPos>,
    pub cur: IPos,
    /// Label id → instruction index.
    pub labels: Vec<Option<u32>>,
    pub local_reg: Vec<R>,
    pub local_off: Vec<Option<u32>>,
    /// The locals holding the function's variable length arrays (`TFunc::vla`).
    pub vla: Vec<u32>,
    pub local_sizes: Vec<u32>,
    pub nlocals: u32,
    pub next: u32,
    pub max_reg: u32,
    pub frame_size: u32,
    pub ret: Type,
    pub breaks: Vec<u32>,
    pub continues: Vec<u32>,
    pub case_labels: Vec<u32>,
    pub goto_labels: Vec<u32>,
    pub overflow: bool,
}

impl std::fmt::Debug for FnGen<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FnGen")
            .field("code", &self.code.len())
            .finish()
    }
}

impl<'a> FnGen<'a> {
    #[allow(clippy::too_many_arguments)]
    fn new(
        tt: &'a TypeTable,
        targets: &'a [Option<Target>],
        funcs: &'a [crate::front::typed::FuncEntry],
        const_map: &'a mut HashMap<u64, u32>,
        consts: &'a mut Vec<u64>,
        diags: &'a mut Diags,
        body: &TFunc,
        ret: Type,
    ) -> Self {
        let mut g = FnGen {
            tt,
            targets,
            funcs,
            const_map,
            consts,
            diags,
            code: Vec::new(),
            ipos: Vec::new(),
            cur: IPos {
                file: body.pos.file,
                line: body.pos.line,
                col: body.pos.col,
            },
            labels: Vec::new(),
            local_reg: Vec::new(),
            local_off: Vec::new(),
            vla: Vec::new(),
            local_sizes: Vec::new(),
            nlocals: body.locals.len() as u32,
            next: body.locals.len() as u32,
            max_reg: body.locals.len() as u32,
            frame_size: 0,
            ret,
            breaks: Vec::new(),
            continues: Vec::new(),
            case_labels: Vec::new(),
            goto_labels: Vec::new(),
            overflow: false,
        };
        for (i, l) in body.locals.iter().enumerate() {
            g.local_reg.push(i.min(u16::MAX as usize - 3) as R);
            g.local_sizes.push(l.ty.size(tt).unwrap_or(0));
            if l.in_mem {
                let size = l.ty.size(tt).unwrap_or(8).max(1);
                let al = l.ty.align(tt).max(1);
                let off = g
                    .frame_size
                    .checked_next_multiple_of(al)
                    .unwrap_or(u32::MAX - 16);
                g.frame_size = off
                    .saturating_add(size)
                    .checked_next_multiple_of(8)
                    .unwrap_or(u32::MAX - 8);
                g.local_off.push(Some(off));
            } else {
                g.local_off.push(None);
            }
        }
        g.goto_labels = (0..body.nlabels).map(|_| g.new_label()).collect();
        g.case_labels = (0..body.ncases).map(|_| g.new_label()).collect();
        g
    }

    pub fn set_pos(&mut self, p: Pos) {
        self.cur = IPos {
            file: p.file,
            line: p.line,
            col: p.col,
        };
    }

    /// Frees the function's variable length arrays before a return (`TFunc::vla`).
    pub(crate) fn free_vlas(&mut self) {
        let Some((free, _)) = crate::front::intrinsic_sigs::lookup("__psaltria_vla_free") else {
            return;
        };
        for k in 0..self.vla.len() {
            let local = crate::front::typed::TExpr {
                kind: crate::front::typed::TK::Local(self.vla[k]),
                ty: Type::ptr(Type::I8),
                pos: Pos::default(),
            };
            let r = self.tmp();
            self.expr(&local, Some(r));
            self.emit(Instr::CallIntr(free, r, 1));
        }
    }

    pub fn emit(&mut self, i: Instr) {
        self.code.push(i);
        self.ipos.push(self.cur);
    }

    pub fn new_label(&mut self) -> u32 {
        self.labels.push(None);
        (self.labels.len() - 1) as u32
    }

    pub fn place(&mut self, l: u32) {
        if let Some(s) = self.labels.get_mut(l as usize) {
            *s = Some(self.code.len() as u32);
        }
    }

    pub fn tmp(&mut self) -> R {
        let r = self.next;
        self.next += 1;
        if self.next > self.max_reg {
            self.max_reg = self.next;
        }
        if r >= u32::from(u16::MAX) - 2 {
            self.overflow = true;
            return 0;
        }
        r as R
    }

    pub fn konst64(&mut self, v: u64) -> u32 {
        if let Some(i) = self.const_map.get(&v) {
            return *i;
        }
        let i = self.consts.len() as u32;
        self.consts.push(v);
        self.const_map.insert(v, i);
        i
    }

    fn gen_function(&mut self, f: &TFunc) {
        for (i, l) in f.locals.iter().enumerate().take(f.nparams as usize) {
            if let Some(off) = self.local_off[i] {
                let st = self.store_op(&l.ty, self.local_reg[i], crate::vm::ir::FPREG, off as i32);
                self.emit(st);
            }
        }
        self.vla = f.vla.clone();
        self.stmt(&f.body);
        // Implicit return at the end.
        self.free_vlas();
        if self.ret == Type::Void {
            self.emit(Instr::RetVoid);
        } else {
            let r = self.tmp();
            match self.ret.class() {
                crate::front::types::Class::I32 | crate::front::types::Class::F32 => {
                    self.emit(Instr::ConstI32(r, 0))
                }
                _ => {
                    let k = self.konst64(0);
                    self.emit(Instr::ConstI64(r, k));
                }
            }
            self.emit(Instr::Ret(r));
        }
        if self.overflow {
            self.diags
                .error(f.pos, "function too large (register limit)");
        }
    }

    /// Resolves labels and computes the fuel of every basic block.
    ///
    /// Returns the code, its positions and, per instruction, the fuel charged when control
    /// *enters* it as a block leader (0 for non-leaders). The executor charges a block when a
    /// branch or call transfers control to its leader (taken: the target's fuel; not taken: the
    /// next instruction's), so no dispatch is spent on metering. Only where a block falls
    /// through into a leader without a branch is an explicit `Fuel` instruction inserted (it is
    /// not counted as an instruction itself).
    fn finish(&mut self) -> (Vec<Instr>, Vec<IPos>, Vec<u32>) {
        let n = self.code.len();
        let mut leader = vec![false; n + 1];
        if n > 0 {
            leader[0] = true;
        }
        let resolve = |l: u32| -> u32 {
            self.labels
                .get(l as usize)
                .copied()
                .flatten()
                .unwrap_or(n as u32)
        };
        for (i, ins) in self.code.iter().enumerate() {
            if let Some(t) = ins.target() {
                let t = resolve(t) as usize;
                if t <= n {
                    leader[t] = true;
                }
            }
            if ins.ends_block() {
                leader[i + 1] = true;
            }
        }
        // Block cost of each leader: its instruction count up to the next leader.
        let mut cost = vec![0u32; n + 1];
        let mut i = 0;
        while i < n {
            let mut j = i + 1;
            while j < n && !leader[j] {
                j += 1;
            }
            cost[i] = (j - i) as u32;
            i = j;
        }
        // Map old index → new index.
        let mut map = vec![0u32; n + 1];
        let mut out = Vec::with_capacity(n + n / 8 + 1);
        let mut opos = Vec::with_capacity(n + n / 8 + 1);
        let mut fuel = Vec::with_capacity(n + n / 8 + 1);
        for i in 0..n {
            if leader[i] && i > 0 && !self.code[i - 1].ends_block() {
                // Fall-through into a leader: charge it explicitly on this path.
                out.push(Instr::Fuel(cost[i]));
                opos.push(self.ipos[i]);
                fuel.push(0);
            }
            map[i] = out.len() as u32;
            out.push(self.code[i]);
            opos.push(self.ipos[i]);
            fuel.push(if leader[i] { cost[i] } else { 0 });
        }
        map[n] = out.len() as u32;
        // A label at the very end (after last instr) would jump past the code: add a guard.
        out.push(Instr::RetVoid);
        opos.push(self.cur);
        fuel.push(0);
        for ins in out.iter_mut() {
            if let Some(t) = ins.target() {
                let old = resolve(t) as usize;
                ins.set_target(map[old.min(n)]);
            }
        }
        // Fused compare-and-branches carry the fuel of both blocks they can enter.
        for (k, ins) in out.iter_mut().enumerate() {
            if let Some(t) = ins.target() {
                let taken = fuel.get(t as usize).copied().unwrap_or(0);
                let fall = fuel.get(k + 1).copied().unwrap_or(0);
                crate::vm::ir::BranchFuel::embed(ins, taken, fall);
            }
        }
        (out, opos, fuel)
    }
}
