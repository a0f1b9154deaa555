//! Checker: untyped AST → typed AST. Resolves names, computes types, inserts the
//! implicit conversions (integer promotions, usual arithmetic conversions,
//! assignment conversions), lays out globals in the data segment and flattens
//! initialisers. Reports every error it finds and keeps going.

mod call;
mod expr;
pub mod fold;
mod init;
mod member;
mod vla;

use super::ast::*;
use super::intrinsic_sigs;
use super::source::{Diags, Pos};
use super::typed::*;
use super::types::{FuncSig, Type, TypeTable};
use std::collections::HashMap;
use std::rc::Rc;

/// Null guard: addresses below this trap as null-pointer dereferences.
pub const NULL_GUARD: u32 = 1024;

/// Marker: an error was recorded.
#[derive(Debug)]
pub struct Fail;
type CResult<T> = Result<T, Fail>;

#[derive(Debug, Clone)]
enum GSym {
    Var(u32, Type),
    Func(u32),
}

#[derive(Debug, Clone)]
enum LSym {
    Local(u32),
    /// A struct parameter passed by reference: the local holds a pointer to the
    /// caller's copy, and the name denotes `*local`.
    ByRef(u32),
    Global(u32, Type),
    /// A variable length array (`vla`): the local holding its address, and the one holding its
    /// size in bytes.
    Vla {
        ptr: u32,
        bytes: u32,
    },
}

/// An open switch: (promoted condition type, cases, default case id).
type SwitchCtx = (Type, Vec<(u64, u32)>, Option<u32>);

struct FnCtx {
    ret: Type,
    locals: Vec<LocalInfo>,
    scopes: Vec<HashMap<Rc<str>, LSym>>,
    labels: HashMap<Rc<str>, (u32, bool, Pos)>,
    /// Stack of open switches: (cond type, cases, default)
    switches: Vec<SwitchCtx>,
    ncases: u32,
    loops: u32,
    /// Hidden parameter holding the caller's return slot (struct-returning functions).
    sret: Option<u32>,
    /// Hidden last parameter of a variadic function: the address of its variable arguments.
    va: Option<u32>,
    /// The name of the last named parameter (what `va_start` must be given).
    last_param: Option<Rc<str>>,
    /// The function's name, and the address of its `__func__` array once used (C99 6.4.2.2).
    name: Rc<str>,
    func_name: Option<u32>,
    /// The locals holding variable length arrays (zeroed on entry, freed at every return).
    vla: Vec<u32>,
}

/// Checker state for one translation unit.
pub struct Checker<'a> {
    diags: &'a mut Diags,
    tt: TypeTable,
    globals: HashMap<Rc<str>, GSym>,
    /// File-scope arrays declared without a size somewhere and with one elsewhere in the unit: the
    /// size of their composite type (C89 6.1.2.6), known before the first declaration is met.
    array_sizes: HashMap<Rc<str>, u32>,
    funcs: Vec<FuncEntry>,
    data: Vec<u8>,
    global_init: Vec<TExpr>,
    memory_bytes: u32,
    f: Option<FnCtx>,
    static_counter: u32,
    /// Strict C89 (`--std c89`): calls to C99 library functions are refused.
    c89: bool,
    /// Set while the callee of a call is checked when it is a plain identifier: a library
    /// function named there is called directly, not used as a value.
    direct_callee: bool,
    /// Library functions used as values (their address taken) with no wrapper in the unit yet
    /// ([`crate::front::wrappers`]).
    addressed: std::collections::BTreeSet<Rc<str>>,
}

impl std::fmt::Debug for Checker<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Checker")
            .field("funcs", &self.funcs.len())
            .finish()
    }
}

impl<'a> Checker<'a> {
    /// Creates a checker.
    pub fn new(diags: &'a mut Diags, tt: TypeTable, memory_bytes: u32) -> Self {
        Checker {
            diags,
            tt,
            globals: HashMap::new(),
            array_sizes: HashMap::new(),
            funcs: Vec::new(),
            data: vec![0; NULL_GUARD as usize],
            global_init: Vec::new(),
            memory_bytes,
            f: None,
            static_counter: 0,
            c89: false,
            direct_callee: false,
            addressed: Default::default(),
        }
    }

    /// Refuses calls to C99 library functions (`--std c89`).
    pub fn strict_c89(mut self, on: bool) -> Self {
        self.c89 = on;
        self
    }

    fn err<T>(&mut self, pos: Pos, msg: impl Into<String>) -> CResult<T> {
        self.diags.error(pos, msg);
        Err(Fail)
    }

    fn tname(&self, t: &Type) -> String {
        t.name(&self.tt)
    }

    /// Checks all items.
    pub fn check(mut self, items: &[Item]) -> TUnit {
        // Pre-pass: every function definition is visible from every body.
        for it in items {
            if let Item::Func(fd) = it {
                let _ = self.declare_func(&fd.name, &fd.sig, fd.pos, true);
            }
        }
        // Pre-pass: the sizes that complete file-scope arrays declared without one.
        for it in items {
            if let Item::Decl(ds) = it {
                for d in ds {
                    if let Some(n) = declared_size(d) {
                        self.array_sizes.entry(d.name.clone()).or_insert(n);
                    }
                }
            }
        }
        for it in items {
            match it {
                Item::Func(fd) => {
                    let _ = self.func_def(fd);
                }
                Item::Decl(ds) => {
                    for d in ds {
                        let _ = self.global_decl(d);
                    }
                }
            }
        }
        TUnit {
            funcs: self.funcs,
            data: self.data,
            global_init: self.global_init,
            addressed_library: self.addressed.into_iter().collect(),
        }
    }

    fn declare_func(
        &mut self,
        name: &Rc<str>,
        sig: &Rc<FuncSig>,
        pos: Pos,
        definition: bool,
    ) -> CResult<u32> {
        if let Some(g) = self.globals.get(name).cloned() {
            return match g {
                GSym::Func(id) => {
                    let e = &self.funcs[id as usize];
                    let compatible = e.sig.unspecified
                        || sig.unspecified
                        || (e.sig.params == sig.params
                            && e.sig.ret == sig.ret
                            && e.sig.variadic == sig.variadic);
                    if !compatible {
                        let old = self.tname(&Type::Func(e.sig.clone()));
                        return self.err(
                            pos,
                            format!("conflicting types for `{name}` (previously `{old}`)"),
                        );
                    }
                    let e = &mut self.funcs[id as usize];
                    if e.sig.unspecified && !sig.unspecified {
                        e.sig = sig.clone();
                    }
                    if definition {
                        e.defined = true;
                        e.intrinsic = None;
                    }
                    Ok(id)
                }
                GSym::Var(..) => self.err(
                    pos,
                    format!("`{name}` redeclared as a different kind of symbol"),
                ),
            };
        }
        let id = self.funcs.len() as u32;
        let intrinsic = if definition {
            None
        } else {
            intrinsic_sigs::lookup(name)
        };
        let sig = match &intrinsic {
            Some((_, s)) => Rc::new(s.clone()),
            None => sig.clone(),
        };
        self.funcs.push(FuncEntry {
            name: name.clone(),
            sig,
            body: None,
            defined: definition,
            intrinsic: intrinsic.map(|(i, _)| i),
            used: false,
            pos,
        });
        self.globals.insert(name.clone(), GSym::Func(id));
        Ok(id)
    }

    /// Allocates `size` bytes aligned to `align` in the data segment.
    /// Stores the flattened initialiser `items` of a static object at `addr`: constants into the
    /// data image, other scalars (addresses the folding left symbolic) as initialisers run when
    /// an instance starts; a struct value is not a constant.
    pub(super) fn store_static(&mut self, addr: u32, items: Vec<(u32, TExpr)>) -> CResult<()> {
        for (off, e) in items {
            let a = addr + off;
            if !e.ty.is_scalar() {
                return self.err(e.pos, "initializer of a static variable is not a constant");
            }
            if let TK::Const(v) = e.kind {
                let size = e.ty.size(&self.tt).unwrap_or(0) as usize;
                let bytes = if e.ty == Type::F32 {
                    u64::from((f64::from_bits(v) as f32).to_bits())
                } else {
                    v
                };
                let le = bytes.to_le_bytes();
                if let Some(dst) = self.data.get_mut(a as usize..a as usize + size) {
                    dst.copy_from_slice(&le[..size]);
                }
            } else if self.f.is_some() {
                return self.err(e.pos, "initializer of a static variable is not a constant");
            } else {
                let pos = e.pos;
                let lv = self.global_lvalue(a, e.ty.clone(), pos);
                self.global_init.push(TExpr {
                    kind: TK::Assign(Box::new(lv), Box::new(e.clone())),
                    ty: e.ty,
                    pos,
                });
            }
        }
        Ok(())
    }

    pub(super) fn alloc_data(&mut self, size: u32, align: u32, pos: Pos) -> CResult<u32> {
        let start = (self.data.len() as u32).checked_next_multiple_of(align.max(1));
        let end = start.and_then(|s| s.checked_add(size));
        match (start, end) {
            (Some(s), Some(e)) if e <= self.memory_bytes => {
                self.data.resize(e as usize, 0);
                Ok(s)
            }
            _ => self.err(
                pos,
                format!(
                    "global data exceeds the instance memory limit of {} bytes",
                    self.memory_bytes
                ),
            ),
        }
    }

    fn global_decl(&mut self, d: &Decl) -> CResult<()> {
        if d.storage == Storage::Typedef {
            return Ok(());
        }
        if let Type::Func(sig) = &d.ty {
            if d.init.is_some() {
                return self.err(
                    d.pos,
                    format!("function `{}` is initialised like a variable", d.name),
                );
            }
            self.declare_func(&d.name, sig, d.pos, false)?;
            return Ok(());
        }
        if let Type::Array(elem, None) = &d.ty
            && d.init.is_none()
        {
            // `int a[];`: its size is the one declared elsewhere in the unit; a tentative
            // definition never completed has one element (C89 6.7.2, as gcc does).
            let n = match (self.array_sizes.get(&d.name), d.storage) {
                (Some(&n), _) => n,
                (None, Storage::Extern) => {
                    // Reported once; the name stays declared so its uses add no errors.
                    self.diags.error(
                        d.pos,
                        format!(
                            "array `{}` is declared without a size and never defined",
                            d.name
                        ),
                    );
                    1
                }
                (None, _) => 1,
            };
            let completed = Decl {
                ty: Type::Array(elem.clone(), Some(n)),
                ..d.clone()
            };
            let (addr, ty) = self.define_static(&completed, None)?;
            self.globals.insert(d.name.clone(), GSym::Var(addr, ty));
            return Ok(());
        }
        let (addr, ty) = self.define_static(d, None)?;
        self.globals.insert(d.name.clone(), GSym::Var(addr, ty));
        Ok(())
    }

    /// Defines a variable with static storage (global or `static` local); returns its address and type.
    fn define_static(&mut self, d: &Decl, existing: Option<(u32, Type)>) -> CResult<(u32, Type)> {
        let prev = existing.or_else(|| match self.globals.get(&d.name) {
            Some(GSym::Var(a, t)) => Some((*a, t.clone())),
            _ => None,
        });
        if let Some(GSym::Func(_)) = self.globals.get(&d.name)
            && self.f.is_none()
        {
            return self.err(
                d.pos,
                format!("`{}` redeclared as a different kind of symbol", d.name),
            );
        }
        let ty = self.complete_type(&d.ty, d.init.as_ref(), d.pos)?;
        let addr = match prev {
            Some((a, t)) if self.f.is_none() => {
                if t != ty
                    && !matches!((&t, &ty), (Type::Array(e1, _), Type::Array(e2, _)) if e1 == e2)
                {
                    return self.err(d.pos, format!("conflicting types for `{}`", d.name));
                }
                a
            }
            _ => {
                let Some(size) = ty.size(&self.tt) else {
                    return self.err(
                        d.pos,
                        format!(
                            "variable `{}` has incomplete type `{}`",
                            d.name,
                            self.tname(&ty)
                        ),
                    );
                };
                let al = ty.align(&self.tt);
                self.alloc_data(size, al, d.pos)?
            }
        };
        if let Some(init) = &d.init {
            let items = self.flatten_init(&ty, init)?;
            self.store_static(addr, items)?;
        }
        Ok((addr, ty))
    }

    pub(super) fn global_lvalue(&self, addr: u32, ty: Type, pos: Pos) -> TExpr {
        let p = TExpr {
            kind: TK::Const(u64::from(addr)),
            ty: Type::ptr(ty.clone()),
            pos,
        };
        TExpr {
            kind: TK::Deref(Box::new(p)),
            ty,
            pos,
        }
    }

    fn func_def(&mut self, fd: &FuncDef) -> CResult<()> {
        let Some(GSym::Func(id)) = self.globals.get(&fd.name).cloned() else {
            return Err(Fail);
        };
        if self.funcs[id as usize].body.is_some() {
            return self.err(fd.pos, format!("redefinition of function `{}`", fd.name));
        }
        let sig = fd.sig.clone();
        let mut ctx = FnCtx {
            ret: sig.ret.clone(),
            locals: Vec::new(),
            scopes: vec![HashMap::new()],
            labels: HashMap::new(),
            switches: Vec::new(),
            ncases: 0,
            loops: 0,
            sret: None,
            va: None,
            last_param: None,
            name: fd.name.clone(),
            func_name: None,
            vla: Vec::new(),
        };
        let mut bad = false;
        if let Type::Struct(_) = sig.ret {
            if sig.ret.size(&self.tt).is_none() {
                self.diags.error(
                    fd.pos,
                    format!(
                        "function `{}` returns incomplete type `{}`",
                        fd.name,
                        self.tname(&sig.ret)
                    ),
                );
                bad = true;
            }
            // Hidden first parameter: the address of the caller's return slot.
            ctx.sret = Some(0);
            ctx.locals.push(LocalInfo {
                name: "<retslot>".into(),
                ty: Type::ptr(sig.ret.clone()),
                in_mem: false,
            });
        }
        let first = ctx.locals.len() as u32;
        for (i, (name, ppos)) in fd.params.iter().enumerate() {
            let mut ty = sig.params.get(i).cloned().unwrap_or(Type::I32);
            let by_ref = matches!(ty, Type::Struct(_));
            if by_ref {
                if ty.size(&self.tt).is_none() {
                    self.diags.error(
                        *ppos,
                        format!("parameter has incomplete type `{}`", self.tname(&ty)),
                    );
                    bad = true;
                }
                // Passed as a pointer to a copy made by the caller.
                ty = Type::ptr(ty);
            }
            let name: Rc<str> = name.clone().unwrap_or_else(|| format!("<param{i}>").into());
            let id = first + i as u32;
            ctx.locals.push(LocalInfo {
                name: name.clone(),
                ty,
                in_mem: false,
            });
            if let Some(s) = ctx.scopes.last_mut() {
                s.insert(
                    name,
                    if by_ref {
                        LSym::ByRef(id)
                    } else {
                        LSym::Local(id)
                    },
                );
            }
        }
        let mut nparams = first + fd.params.len() as u32;
        if sig.variadic {
            ctx.va = Some(nparams);
            ctx.last_param = fd.params.last().and_then(|(n, _)| n.clone());
            ctx.locals.push(LocalInfo {
                name: "<va>".into(),
                ty: Type::ptr(Type::I8),
                in_mem: false,
            });
            nparams += 1;
        }
        if bad {
            return Err(Fail);
        }
        self.f = Some(ctx);
        let mut body = self.stmt(&fd.body).unwrap_or(TStmt::Empty);
        if let Some(sr) = self.f.as_ref().and_then(|f| f.sret) {
            // Falling off the end returns the (unchanged) return slot.
            let slot = TExpr {
                kind: TK::Local(sr),
                ty: Type::ptr(sig.ret.clone()),
                pos: fd.pos,
            };
            body = TStmt::Block(vec![body, TStmt::Return(Some(slot), fd.pos)]);
        }
        let Some(ctx) = self.f.take() else {
            return Err(Fail);
        };
        if !ctx.vla.is_empty() {
            // No variable length array is allocated yet in a call.
            let mut start: Vec<TStmt> = ctx
                .vla
                .iter()
                .map(|&id| {
                    let ty = ctx.locals[id as usize].ty.clone();
                    let l = TExpr {
                        kind: TK::Local(id),
                        ty: ty.clone(),
                        pos: fd.pos,
                    };
                    let zero = TExpr {
                        kind: TK::Const(0),
                        ty: ty.clone(),
                        pos: fd.pos,
                    };
                    TStmt::Expr(TExpr {
                        kind: TK::Assign(Box::new(l), Box::new(zero)),
                        ty,
                        pos: fd.pos,
                    })
                })
                .collect();
            start.push(body);
            body = TStmt::Block(start);
        }
        let mut undefined: Vec<_> = ctx
            .labels
            .iter()
            .filter(|(_, (_, def, _))| !def)
            .map(|(n, (_, _, p))| (n.clone(), *p))
            .collect();
        undefined.sort_by_key(|(_, p)| (p.line, p.col));
        for (n, p) in undefined {
            self.diags
                .error(p, format!("label `{n}` used but not defined"));
        }
        let tf = TFunc {
            nparams,
            locals: ctx.locals,
            body,
            nlabels: ctx.labels.len() as u32,
            ncases: ctx.ncases,
            pos: fd.pos,
            vla: ctx.vla,
        };
        self.funcs[id as usize].body = Some(tf);
        Ok(())
    }

    fn ctx(&mut self) -> CResult<&mut FnCtx> {
        self.f.as_mut().ok_or(Fail)
    }

    fn lookup_local(&self, name: &str) -> Option<LSym> {
        self.f
            .as_ref()?
            .scopes
            .iter()
            .rev()
            .find_map(|s| s.get(name).cloned())
    }

    // ----- statements -----
    fn stmt(&mut self, s: &Stmt) -> CResult<TStmt> {
        Ok(match &s.kind {
            StmtKind::Expr(e) => TStmt::Expr(self.expr(e)?),
            StmtKind::Decl(ds) => {
                let mut out = Vec::new();
                for d in ds {
                    if let Ok(Some(st)) = self.local_decl(d) {
                        out.push(st);
                    }
                }
                if out.len() == 1 {
                    out.remove(0)
                } else {
                    TStmt::Block(out)
                }
            }
            StmtKind::Block(b) => {
                self.ctx()?.scopes.push(HashMap::new());
                let mut out = Vec::new();
                for st in b {
                    if let Ok(t) = self.stmt(st) {
                        out.push(t);
                    }
                }
                self.ctx()?.scopes.pop();
                TStmt::Block(out)
            }
            StmtKind::If(c, t, e) => {
                let c = self.cond(c);
                let t = self.scoped(t);
                let e = match e {
                    Some(e) => Some(Box::new(self.scoped(e)?)),
                    None => None,
                };
                TStmt::If(c?, Box::new(t?), e)
            }
            StmtKind::While(c, b) => {
                let c = self.cond(c);
                let b = self.loop_body(b);
                TStmt::While(c?, Box::new(b?))
            }
            StmtKind::DoWhile(b, c) => {
                let b = self.loop_body(b);
                let c = self.cond(c);
                TStmt::DoWhile(Box::new(b?), c?)
            }
            StmtKind::For(init, c, step, b) => {
                self.ctx()?.scopes.push(HashMap::new());
                let r = (|| {
                    let init = match init {
                        Some(i) => Some(Box::new(self.stmt(i)?)),
                        None => None,
                    };
                    let c = match c {
                        Some(c) => Some(self.cond(c)?),
                        None => None,
                    };
                    let step = match step {
                        Some(e) => Some(self.expr(e)?),
                        None => None,
                    };
                    let b = self.loop_body(b)?;
                    Ok(TStmt::For(init, c, step, Box::new(b)))
                })();
                self.ctx()?.scopes.pop();
                r?
            }
            StmtKind::Switch(c, body) => {
                let ce = self.expr(c)?;
                let ce = self.rvalue(ce);
                if !ce.ty.is_integer() {
                    return self.err(
                        c.pos,
                        format!(
                            "switch quantity is not an integer (`{}`)",
                            self.tname(&ce.ty)
                        ),
                    );
                }
                let pt = ce.ty.promote();
                let ce = self.convert(ce, &pt);
                self.ctx()?.switches.push((pt, Vec::new(), None));
                let b = self.scoped(body);
                let (_, cases, default) = self.ctx()?.switches.pop().ok_or(Fail)?;
                TStmt::Switch {
                    cond: ce,
                    body: Box::new(b?),
                    cases,
                    default,
                }
            }
            StmtKind::Case(v, body) => {
                let Some((t, cases, _)) = self.f.as_ref().and_then(|f| f.switches.last()) else {
                    self.diags
                        .error(s.pos, "`case` label not within a switch statement");
                    let _ = self.stmt(body);
                    return Err(Fail);
                };
                let bits = fold::norm(t, *v as u64);
                if cases.iter().any(|(c, _)| *c == bits) {
                    self.diags
                        .error(s.pos, format!("duplicate case value `{v}`"));
                    let _ = self.stmt(body);
                    return Err(Fail);
                }
                let ctx = self.ctx()?;
                let id = ctx.ncases;
                ctx.ncases += 1;
                if let Some(sw) = ctx.switches.last_mut() {
                    sw.1.push((bits, id));
                }
                let b = self.stmt(body)?;
                TStmt::Block(vec![TStmt::Case(id), b])
            }
            StmtKind::Default(body) => {
                let Some((_, _, d)) = self.f.as_ref().and_then(|f| f.switches.last()) else {
                    self.diags
                        .error(s.pos, "`default` label not within a switch statement");
                    let _ = self.stmt(body);
                    return Err(Fail);
                };
                if d.is_some() {
                    self.diags
                        .error(s.pos, "multiple default labels in one switch");
                    let _ = self.stmt(body);
                    return Err(Fail);
                }
                let ctx = self.ctx()?;
                let id = ctx.ncases;
                ctx.ncases += 1;
                if let Some(sw) = ctx.switches.last_mut() {
                    sw.2 = Some(id);
                }
                let b = self.stmt(body)?;
                TStmt::Block(vec![TStmt::Case(id), b])
            }
            StmtKind::Break => {
                let ctx = self.ctx()?;
                if ctx.loops == 0 && ctx.switches.is_empty() {
                    return self.err(s.pos, "`break` statement not within a loop or switch");
                }
                TStmt::Break
            }
            StmtKind::Continue => {
                if self.ctx()?.loops == 0 {
                    return self.err(s.pos, "`continue` statement not within a loop");
                }
                TStmt::Continue
            }
            StmtKind::Return(e) => {
                let ret = self.ctx()?.ret.clone();
                match (e, &ret) {
                    (None, Type::Void) => TStmt::Return(None, s.pos),
                    (None, _) => return self.err(s.pos, "non-void function must return a value"),
                    (Some(e), Type::Void) => {
                        let te = self.expr(e)?;
                        if te.ty != Type::Void {
                            return self.err(e.pos, "void function cannot return a value");
                        }
                        TStmt::Block(vec![TStmt::Expr(te), TStmt::Return(None, s.pos)])
                    }
                    (Some(e), r @ Type::Struct(_)) => {
                        let te = self.expr(e)?;
                        let te = self.assign_conv(te, r, "return")?;
                        let sr = self.ctx()?.sret.ok_or(Fail)?;
                        TStmt::Return(Some(self.struct_return(te, sr, e.pos)?), s.pos)
                    }
                    (Some(e), r) => {
                        let te = self.expr(e)?;
                        let te = self.assign_conv(te, r, "return")?;
                        TStmt::Return(Some(te), s.pos)
                    }
                }
            }
            StmtKind::Goto(l) => {
                let id = self.label(l, s.pos, false)?;
                TStmt::Goto(id, s.pos)
            }
            StmtKind::Label(l, body) => {
                let id = self.label(l, s.pos, true);
                // The labelled statement is checked even when the label is bad.
                let b = self.stmt(body);
                let (id, b) = (id?, b?);
                TStmt::Block(vec![TStmt::Label(id), b])
            }
            StmtKind::Empty => TStmt::Empty,
        })
    }

    fn label(&mut self, l: &Rc<str>, pos: Pos, define: bool) -> CResult<u32> {
        let ctx = self.ctx()?;
        let n = ctx.labels.len() as u32;
        let e = ctx.labels.entry(l.clone()).or_insert((n, false, pos));
        if define {
            if e.1 {
                return self.err(pos, format!("duplicate label `{l}`"));
            }
            e.1 = true;
        }
        Ok(e.0)
    }

    fn scoped(&mut self, s: &Stmt) -> CResult<TStmt> {
        self.ctx()?.scopes.push(HashMap::new());
        let r = self.stmt(s);
        self.ctx()?.scopes.pop();
        r
    }

    fn loop_body(&mut self, s: &Stmt) -> CResult<TStmt> {
        self.ctx()?.loops += 1;
        // Cases inside a loop inside a switch still belong to the switch; `break`
        // binds to the loop (codegen keeps its own break-target stack).
        let r = self.scoped(s);
        self.ctx()?.loops -= 1;
        r
    }

    fn cond(&mut self, e: &Expr) -> CResult<TExpr> {
        let t = self.expr(e)?;
        let t = self.rvalue(t);
        if !t.ty.is_scalar() {
            return self.err(
                e.pos,
                format!("used `{}` where a scalar is required", self.tname(&t.ty)),
            );
        }
        Ok(t)
    }

    fn local_decl(&mut self, d: &Decl) -> CResult<Option<TStmt>> {
        if let Some(size) = &d.vla {
            return self.vla_decl(d, size);
        }
        match d.storage {
            Storage::Typedef => return Ok(None),
            Storage::Extern => {
                if let Type::Func(sig) = &d.ty {
                    self.declare_func(&d.name, sig, d.pos, false)?;
                    return Ok(None);
                }
                let Some(GSym::Var(a, t)) = self.globals.get(&d.name).cloned() else {
                    return self.err(
                        d.pos,
                        format!("extern variable `{}` is not defined", d.name),
                    );
                };
                if let Some(s) = self.ctx()?.scopes.last_mut() {
                    s.insert(d.name.clone(), LSym::Global(a, t));
                }
                return Ok(None);
            }
            Storage::Static => {
                self.static_counter += 1;
                let (a, t) = self.define_static(d, None)?;
                if let Some(s) = self.ctx()?.scopes.last_mut() {
                    s.insert(d.name.clone(), LSym::Global(a, t));
                }
                return Ok(None);
            }
            Storage::None => {}
        }
        if let Type::Func(sig) = &d.ty {
            self.declare_func(&d.name, sig, d.pos, false)?;
            return Ok(None);
        }
        let ty = self.complete_type(&d.ty, d.init.as_ref(), d.pos)?;
        if ty.size(&self.tt).is_none() {
            return self.err(
                d.pos,
                format!(
                    "variable `{}` has incomplete type `{}`",
                    d.name,
                    self.tname(&ty)
                ),
            );
        }
        let in_mem = !ty.is_scalar();
        let ctx = self.ctx()?;
        let id = ctx.locals.len() as u32;
        ctx.locals.push(LocalInfo {
            name: d.name.clone(),
            ty: ty.clone(),
            in_mem,
        });
        if let Some(s) = ctx.scopes.last_mut() {
            s.insert(d.name.clone(), LSym::Local(id));
        }
        // As in C, the name is in scope in its own initializer (`T *p = malloc(sizeof *p)`).
        let items = match &d.init {
            Some(i) => Some(self.flatten_init(&ty, i)?),
            None => None,
        };
        Ok(items.map(|items| TStmt::InitLocal {
            local: id,
            zero: in_mem,
            items,
        }))
    }
}

/// The size a file-scope array declaration gives its array: an explicit one, or the count of a
/// string literal or of a brace list of scalars initialising it.
fn declared_size(d: &Decl) -> Option<u32> {
    let Type::Array(elem, size) = &d.ty else {
        return None;
    };
    if size.is_some() {
        return *size;
    }
    match d.init.as_ref()? {
        Init::Expr(e) => match &e.kind {
            ExprKind::Str(b) if matches!(**elem, Type::I8 | Type::U8) => Some(b.len() as u32 + 1),
            _ => None,
        },
        Init::List(items, _)
            if elem.is_scalar() && !items.iter().any(|i| matches!(i, Init::Designated(..))) =>
        {
            Some(items.len() as u32)
        }
        Init::List(..) | Init::Designated(..) => None,
    }
}
