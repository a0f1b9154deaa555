//! Parser: preprocessed tokens → [`ast`](super::ast), declarations resolved to [`Type`]s.
//!
//! Recursive descent with precedence climbing for binary operators. Typedef
//! names and enum constants are tracked in scopes; enum constants, array sizes
//! and case labels are folded here (integer constant expressions). Errors are
//! recorded and the parser resynchronises at `;`/`}` so that all errors are found.

use super::ast::*;
use super::lexer::{Tok, Token, unescape};
use super::source::{Diags, Pos};
use super::types::{FuncSig, Type, TypeTable};
use std::collections::HashMap;
use std::rc::Rc;

/// Marker: an error was recorded.
#[derive(Debug)]
pub struct Fail;
type PResult<T> = Result<T, Fail>;

#[derive(Debug, Clone)]
enum Sym {
    Typedef(Type),
    Enum(i64),
    Var,
}

/// Result of parsing a translation unit.
#[derive(Debug)]
pub struct Unit {
    /// Items in order.
    pub items: Vec<Item>,
    /// Struct definitions.
    pub types: TypeTable,
}

/// Parses an integer pp-number; returns value and (unsigned suffix, long suffix, is decimal).
pub fn parse_int_literal(s: &str) -> Option<(u64, (bool, bool, bool))> {
    let lower = s.to_ascii_lowercase();
    let mut body = lower.as_str();
    let mut uns = false;
    let mut long = false;
    loop {
        if let Some(b) = body.strip_suffix('u') {
            uns = true;
            body = b;
        } else if let Some(b) = body.strip_suffix('l') {
            long = true;
            body = b;
        } else {
            break;
        }
    }
    let (digits, radix, dec) = if let Some(h) = body.strip_prefix("0x") {
        (h, 16, false)
    } else if let Some(b) = body.strip_prefix("0b") {
        (b, 2, false)
    } else if body.len() > 1 && body.starts_with('0') {
        (&body[1..], 8, false)
    } else {
        (body, 10, true)
    };
    if digits.is_empty() {
        return None;
    }
    let v = u64::from_str_radix(digits, radix).ok()?;
    Some((v, (uns, long, dec)))
}

/// Value of a character literal spelling (`'a'`, `'\n'`), as C `int`.
pub fn char_value(s: &str) -> Option<i64> {
    let body = s.strip_prefix('\'')?.strip_suffix('\'')?;
    let bytes = unescape(body).ok()?;
    match bytes.len() {
        0 => None,
        1 => Some(i64::from(bytes[0] as i8)),
        _ => Some(bytes.iter().fold(0i64, |a, &b| (a << 8) | i64::from(b)) as i32 as i64),
    }
}

/// The parser.
pub struct Parser<'a> {
    toks: Vec<Token>,
    i: usize,
    diags: &'a mut Diags,
    scopes: Vec<HashMap<Rc<str>, Sym>>,
    tags: HashMap<Rc<str>, (u32, bool)>,
    types: TypeTable,
    depth: u32,
    max_depth: u32,
    eof: Token,
}

impl std::fmt::Debug for Parser<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Parser").field("i", &self.i).finish()
    }
}

const BUILTIN_TYPES: &[(&str, Type)] = &[
    ("s8", Type::I8),
    ("u8", Type::U8),
    ("s16", Type::I16),
    ("u16", Type::U16),
    ("s32", Type::I32),
    ("u32", Type::U32),
    ("s64", Type::I64),
    ("u64", Type::U64),
    ("f32", Type::F32),
    ("f64", Type::F64),
];

impl<'a> Parser<'a> {
    /// Creates a parser over preprocessed tokens.
    pub fn new(toks: Vec<Token>, diags: &'a mut Diags, max_depth: u32) -> Self {
        let eof_pos = toks.last().map(|t| t.pos).unwrap_or_default();
        let mut global = HashMap::new();
        for (n, t) in BUILTIN_TYPES {
            global.insert(Rc::from(*n), Sym::Typedef(t.clone()));
        }
        global.insert(Rc::from("true"), Sym::Enum(1));
        global.insert(Rc::from("false"), Sym::Enum(0));
        Parser {
            toks,
            i: 0,
            diags,
            scopes: vec![global],
            tags: HashMap::new(),
            types: TypeTable::default(),
            depth: 0,
            max_depth,
            eof: Token {
                tok: Tok::Punct(""),
                pos: eof_pos,
                bol: true,
                space: true,
                hide: None,
            },
        }
    }

    // ----- token helpers -----
    fn peek(&self) -> &Token {
        self.toks.get(self.i).unwrap_or(&self.eof)
    }
    fn peek_at(&self, k: usize) -> &Token {
        self.toks.get(self.i + k).unwrap_or(&self.eof)
    }
    fn at_eof(&self) -> bool {
        self.i >= self.toks.len()
    }
    fn is(&self, p: &str) -> bool {
        self.peek().is(p)
    }
    fn is_kw(&self, k: &str) -> bool {
        self.peek().ident().is_some_and(|s| &**s == k)
    }
    fn eat(&mut self, p: &str) -> bool {
        if self.is(p) {
            self.i += 1;
            true
        } else {
            false
        }
    }
    fn eat_kw(&mut self, k: &str) -> bool {
        if self.is_kw(k) {
            self.i += 1;
            true
        } else {
            false
        }
    }
    fn pos(&self) -> Pos {
        self.peek().pos
    }
    fn error<T>(&mut self, pos: Pos, msg: impl Into<String>) -> PResult<T> {
        self.diags.error(pos, msg);
        Err(Fail)
    }
    fn expect(&mut self, p: &str) -> PResult<()> {
        if self.eat(p) {
            return Ok(());
        }
        let found = if self.at_eof() {
            "end of file".to_string()
        } else {
            format!("`{}`", self.peek().spell())
        };
        // A `;` missing at the end of a line is reported just after the previous
        // token and treated as present, so that parsing continues undisturbed.
        if p == ";" && self.i > 0 && !self.at_eof() {
            let prev = &self.toks[self.i - 1];
            if prev.pos.line != self.peek().pos.line || prev.pos.file != self.peek().pos.file {
                let pos = Pos {
                    col: prev.pos.col + prev.spell().len() as u32,
                    ..prev.pos
                };
                self.diags
                    .error(pos, format!("expected `;`, found {found}"));
                return Ok(());
            }
        }
        let pos = self.pos();
        self.error(pos, format!("expected `{p}`, found {found}"))
    }
    fn ident(&mut self) -> PResult<(Rc<str>, Pos)> {
        let t = self.peek().clone();
        match &t.tok {
            Tok::Ident(s) if !is_keyword(s) => {
                self.i += 1;
                Ok((s.clone(), t.pos))
            }
            _ => self.error(t.pos, format!("expected identifier, found `{}`", t.spell())),
        }
    }
    fn enter(&mut self) -> PResult<()> {
        self.depth += 1;
        if self.depth > self.max_depth {
            let p = self.pos();
            return self.error(p, "nesting too deep");
        }
        Ok(())
    }
    fn leave(&mut self) {
        self.depth = self.depth.saturating_sub(1);
    }
    fn lookup(&self, name: &str) -> Option<&Sym> {
        self.scopes.iter().rev().find_map(|s| s.get(name))
    }
    fn declare(&mut self, name: Rc<str>, sym: Sym) {
        if let Some(s) = self.scopes.last_mut() {
            s.insert(name, sym);
        }
    }
    /// Skips to just after the next `;` or before `}` at the current nesting.
    fn sync(&mut self) {
        let mut depth = 0i32;
        while !self.at_eof() {
            let t = self.peek();
            if t.is("{") || t.is("(") || t.is("[") {
                depth += 1;
            } else if t.is("}") || t.is(")") || t.is("]") {
                if depth == 0 {
                    if t.is("}") {
                        return;
                    }
                } else {
                    depth -= 1;
                    if depth == 0 && self.peek().is("}") {
                        self.i += 1;
                        if self.is(";") {
                            self.i += 1;
                        }
                        return;
                    }
                }
            } else if t.is(";") && depth == 0 {
                self.i += 1;
                return;
            }
            self.i += 1;
        }
    }

    // ----- translation unit -----
    /// Parses the whole unit.
    pub fn unit(mut self) -> Unit {
        let mut items = Vec::new();
        while !self.at_eof() {
            if self.diags.full() {
                break;
            }
            if self.eat(";") {
                continue;
            }
            let start = self.i;
            match self.external() {
                Ok(Some(it)) => items.push(it),
                Ok(None) => {}
                Err(Fail) => {
                    self.sync();
                    if self.is("}") {
                        self.i += 1;
                    }
                    if self.i == start {
                        self.i += 1;
                    }
                }
            }
        }
        Unit {
            items,
            types: self.types,
        }
    }

    fn external(&mut self) -> PResult<Option<Item>> {
        let spos = self.pos();
        let (base, storage) = self.decl_specs(true)?;
        if self.eat(";") {
            return Ok(None);
        }
        let mut decls = Vec::new();
        loop {
            let (name, ty, pos, params) = self.declarator(base.clone())?;
            let Some(name) = name else {
                return self.error(pos, "expected a declarator name");
            };
            if let Type::Func(sig) = &ty
                && self.is("{")
                && decls.is_empty()
            {
                if storage == Storage::Typedef {
                    return self.error(pos, "typedef cannot have a body");
                }
                self.declare(name.clone(), Sym::Var);
                let sig = sig.clone();
                let body = self.function_body(&params)?;
                return Ok(Some(Item::Func(FuncDef {
                    name,
                    sig,
                    params,
                    body,
                    pos,
                })));
            }
            let init = if self.eat("=") {
                Some(self.initializer()?)
            } else {
                None
            };
            if storage == Storage::Typedef {
                self.declare(name.clone(), Sym::Typedef(ty.clone()));
            } else {
                self.declare(name.clone(), Sym::Var);
            }
            decls.push(Decl {
                name,
                ty,
                init,
                storage,
                pos,
            });
            if !self.eat(",") {
                break;
            }
        }
        self.expect(";")?;
        let _ = spos;
        Ok(Some(Item::Decl(decls)))
    }

    fn function_body(&mut self, params: &[(Option<Rc<str>>, Pos)]) -> PResult<Stmt> {
        self.scopes.push(HashMap::new());
        for (n, _) in params.iter() {
            if let Some(n) = n {
                self.declare(n.clone(), Sym::Var);
            }
        }
        let r = self.block();
        self.scopes.pop();
        r
    }

    // ----- declarations -----
    fn is_type_start(&self) -> bool {
        let t = self.peek();
        match t.ident() {
            Some(s) => {
                matches!(
                    &**s,
                    "void"
                        | "char"
                        | "short"
                        | "int"
                        | "long"
                        | "float"
                        | "double"
                        | "signed"
                        | "unsigned"
                        | "bool"
                        | "_Bool"
                        | "struct"
                        | "union"
                        | "enum"
                        | "const"
                        | "volatile"
                        | "typedef"
                        | "extern"
                        | "static"
                        | "auto"
                        | "register"
                        | "inline"
                        | "restrict"
                ) || matches!(self.lookup(s), Some(Sym::Typedef(_)))
            }
            None => false,
        }
    }

    fn decl_specs(&mut self, allow_storage: bool) -> PResult<(Type, Storage)> {
        let start = self.pos();
        let mut storage = Storage::None;
        let (mut n_long, mut n_short, mut n_int, mut n_char) = (0, 0, 0, 0);
        let (mut signed, mut unsigned) = (false, false);
        let mut base: Option<Type> = None;
        let mut any = false;
        loop {
            let t = self.peek().clone();
            let Some(s) = t.ident().cloned() else { break };
            match &*s {
                "const" | "volatile" | "auto" | "register" | "inline" | "restrict" => {}
                "typedef" | "extern" | "static" => {
                    if !allow_storage {
                        return self.error(t.pos, format!("storage class `{s}` not allowed here"));
                    }
                    storage = match &*s {
                        "typedef" => Storage::Typedef,
                        "extern" => Storage::Extern,
                        _ => Storage::Static,
                    };
                }
                "long" => n_long += 1,
                "short" => n_short += 1,
                "int" => n_int += 1,
                "char" => n_char += 1,
                "signed" => signed = true,
                "unsigned" => unsigned = true,
                "void" | "float" | "double" | "bool" | "_Bool" => {
                    if base.is_some() {
                        return self
                            .error(t.pos, "two or more data types in declaration specifiers");
                    }
                    base = Some(match &*s {
                        "void" => Type::Void,
                        "float" => Type::F32,
                        "double" => Type::F64,
                        _ => Type::Bool,
                    });
                }
                "struct" | "union" => {
                    self.i += 1;
                    let ty = self.struct_spec(&*s == "union", t.pos)?;
                    base = Some(ty);
                    any = true;
                    continue;
                }
                "enum" => {
                    self.i += 1;
                    self.enum_spec()?;
                    base = Some(Type::I32);
                    any = true;
                    continue;
                }
                _ => {
                    let is_plain = base.is_none()
                        && n_long + n_short + n_int + n_char == 0
                        && !signed
                        && !unsigned;
                    match self.lookup(&s) {
                        Some(Sym::Typedef(td)) if is_plain => {
                            base = Some(td.clone());
                        }
                        _ => break,
                    }
                }
            }
            any = true;
            self.i += 1;
        }
        if !any {
            let t = self.peek().clone();
            return self.error(start, format!("expected a type, found `{}`", t.spell()));
        }
        let int_like = n_long + n_short + n_int + n_char > 0 || signed || unsigned;
        let ty = match base {
            Some(Type::F64) if n_long > 0 => Type::F64,
            Some(b) if int_like => {
                return self.error(
                    start,
                    format!("invalid type specifiers with `{}`", b.name(&self.types)),
                );
            }
            Some(b) => b,
            None => {
                if n_char > 0 {
                    if unsigned { Type::U8 } else { Type::I8 }
                } else if n_short > 0 {
                    if unsigned { Type::U16 } else { Type::I16 }
                } else if n_long > 0 {
                    if unsigned { Type::U64 } else { Type::I64 }
                } else if unsigned {
                    Type::U32
                } else {
                    Type::I32
                }
            }
        };
        Ok((ty, storage))
    }

    fn struct_spec(&mut self, is_union: bool, pos: Pos) -> PResult<Type> {
        let tag = if let Some(s) = self.peek().ident().cloned() {
            if is_keyword(&s) {
                return self.error(self.pos(), "expected struct tag or `{`");
            }
            self.i += 1;
            Some(s)
        } else {
            None
        };
        let has_body = self.is("{");
        let id = match &tag {
            Some(t)
                if !has_body
                    || self
                        .tags
                        .get(t)
                        .is_some_and(|(id, _)| !self.types.structs[*id as usize].complete) =>
            {
                match self.tags.get(t) {
                    Some((id, u)) => {
                        if *u != is_union {
                            return self.error(pos, format!("`{t}` defined as wrong kind of tag"));
                        }
                        *id
                    }
                    None => self.new_struct(Some(t.clone()), is_union),
                }
            }
            _ => self.new_struct(tag.clone(), is_union),
        };
        if !has_body {
            return Ok(Type::Struct(id));
        }
        self.i += 1;
        let mut fields: Vec<(Rc<str>, Type)> = Vec::new();
        while !self.is("}") {
            if self.at_eof() {
                return self.error(pos, "unterminated struct definition");
            }
            let (base, _) = self.decl_specs(false)?;
            loop {
                let (name, ty, fpos, _) = self.declarator(base.clone())?;
                if self.is(":") {
                    return self.error(self.pos(), "bit-fields are not supported");
                }
                match name {
                    Some(n) => {
                        if fields.iter().any(|(f, _)| *f == n) {
                            return self.error(fpos, format!("duplicate member `{n}`"));
                        }
                        fields.push((n, ty))
                    }
                    None => return self.error(fpos, "expected member name"),
                }
                if !self.eat(",") {
                    break;
                }
            }
            self.expect(";")?;
        }
        self.i += 1;
        if let Err(m) = self.types.complete(id, fields) {
            return self.error(pos, m);
        }
        Ok(Type::Struct(id))
    }

    fn new_struct(&mut self, tag: Option<Rc<str>>, is_union: bool) -> u32 {
        let id = self.types.structs.len() as u32;
        self.types.structs.push(super::types::StructDef {
            name: tag.clone().unwrap_or_else(|| "<anonymous>".into()),
            is_union,
            fields: Vec::new(),
            size: 0,
            align: 1,
            complete: false,
        });
        if let Some(t) = tag {
            self.tags.insert(t, (id, is_union));
        }
        id
    }

    fn enum_spec(&mut self) -> PResult<()> {
        if self.peek().ident().is_some() && !self.is("{") {
            self.i += 1;
        }
        if !self.eat("{") {
            return Ok(());
        }
        let mut next: i64 = 0;
        while !self.is("}") {
            let (name, _) = self.ident()?;
            if self.eat("=") {
                let e = self.cond_expr()?;
                next = self.const_int(&e)?;
            }
            self.declare(name, Sym::Enum(next));
            next = next.wrapping_add(1);
            if !self.eat(",") {
                break;
            }
        }
        self.expect("}")
    }

    /// Parses a declarator; returns name, type, position and (for functions) parameter names.
    fn declarator(&mut self, base: Type) -> PResult<Declarator> {
        self.enter()?;
        let r = self.declarator_inner(base);
        self.leave();
        r
    }

    fn declarator_inner(&mut self, base: Type) -> PResult<Declarator> {
        let mut ty = base;
        while self.eat("*") {
            ty = Type::ptr(ty);
            while self.eat_kw("const") || self.eat_kw("volatile") || self.eat_kw("restrict") {}
        }
        let pos = self.pos();
        // Nested declarator: parse it against a placeholder, then substitute.
        let mut nested: Option<Declarator> = None;
        let mut name = None;
        if self.is("(") && (self.peek_at(1).is("*") || self.peek_at(1).is("(")) {
            self.i += 1;
            nested = Some(self.declarator(Type::Void)?);
            self.expect(")")?;
        } else if let Some(s) = self.peek().ident().cloned()
            && !is_keyword(&s)
        {
            self.i += 1;
            name = Some(s);
        }
        let mut suffixes: Vec<Suffix> = Vec::new();
        let mut param_names = Vec::new();
        loop {
            if self.eat("[") {
                if self.eat("]") {
                    suffixes.push(Suffix::Array(None));
                } else {
                    let e = self.cond_expr()?;
                    let epos = e.pos;
                    let n = self.const_int(&e)?;
                    self.expect("]")?;
                    if !(0..=i64::from(u32::MAX)).contains(&n) {
                        return self.error(epos, "array size out of range");
                    }
                    suffixes.push(Suffix::Array(Some(n as u32)));
                }
            } else if self.is("(") {
                self.i += 1;
                let (sig, names) = self.params()?;
                if param_names.is_empty() {
                    param_names = names;
                }
                suffixes.push(Suffix::Func(sig));
            } else {
                break;
            }
        }
        for s in suffixes.into_iter().rev() {
            ty = match s {
                Suffix::Array(n) => {
                    if matches!(ty, Type::Func(_)) {
                        return self.error(pos, "array of functions is not allowed");
                    }
                    Type::Array(Rc::new(ty), n)
                }
                Suffix::Func(mut sig) => {
                    if matches!(ty, Type::Array(..) | Type::Func(_)) {
                        return self.error(pos, "function cannot return an array or a function");
                    }
                    sig.ret = ty;
                    Type::Func(Rc::new(sig))
                }
            };
        }
        if let Some((n, inner, ipos, iparams)) = nested {
            let t = substitute(&inner, &ty);
            let ps = if iparams.is_empty() {
                param_names
            } else {
                iparams
            };
            return Ok((n, t, ipos, ps));
        }
        Ok((name, ty, pos, param_names))
    }

    fn params(&mut self) -> PResult<(FuncSig, ParamNames)> {
        let mut sig = FuncSig {
            ret: Type::Void,
            params: Vec::new(),
            variadic: false,
            unspecified: false,
        };
        let mut names = Vec::new();
        if self.eat(")") {
            sig.unspecified = true;
            return Ok((sig, names));
        }
        if self.is_kw("void") && self.peek_at(1).is(")") {
            self.i += 2;
            return Ok((sig, names));
        }
        loop {
            if self.eat("...") {
                sig.variadic = true;
                break;
            }
            let (base, _) = self.decl_specs(false)?;
            let (name, ty, pos, _) = self.declarator(base)?;
            let ty = match ty {
                Type::Array(e, _) => Type::Ptr(e),
                Type::Func(f) => Type::ptr(Type::Func(f)),
                Type::Void => return self.error(pos, "parameter has type void"),
                t => t,
            };
            sig.params.push(ty);
            names.push((name, pos));
            if !self.eat(",") {
                break;
            }
        }
        self.expect(")")?;
        Ok((sig, names))
    }

    fn type_name(&mut self) -> PResult<Type> {
        let (base, _) = self.decl_specs(false)?;
        let (name, ty, pos, _) = self.declarator(base)?;
        if name.is_some() {
            return self.error(pos, "unexpected name in type name");
        }
        Ok(ty)
    }

    fn initializer(&mut self) -> PResult<Init> {
        if self.is("{") {
            let pos = self.pos();
            self.i += 1;
            self.enter()?;
            let mut items = Vec::new();
            while !self.is("}") {
                if self.is(".") || self.is("[") {
                    return self.error(self.pos(), "designated initializers are not supported");
                }
                items.push(self.initializer()?);
                if !self.eat(",") {
                    break;
                }
            }
            self.leave();
            self.expect("}")?;
            Ok(Init::List(items, pos))
        } else {
            Ok(Init::Expr(self.assign_expr()?))
        }
    }

    // ----- statements -----
    fn block(&mut self) -> PResult<Stmt> {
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

    fn block_item(&mut self) -> PResult<Stmt> {
        if self.is_type_start() && !self.peek_at(1).is(":") {
            let pos = self.pos();
            let (base, storage) = self.decl_specs(true)?;
            let mut decls = Vec::new();
            if !self.is(";") {
                loop {
                    let (name, ty, dpos, _) = self.declarator(base.clone())?;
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

    fn stmt(&mut self) -> PResult<Stmt> {
        self.enter()?;
        let r = self.stmt_inner();
        self.leave();
        r
    }

    fn sub_stmt(&mut self) -> PResult<Box<Stmt>> {
        // A declaration as the body of if/while/for gets its own scope.
        self.scopes.push(HashMap::new());
        let r = self.stmt();
        self.scopes.pop();
        r.map(Box::new)
    }

    fn stmt_inner(&mut self) -> PResult<Stmt> {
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
    fn case_body(&mut self) -> PResult<Stmt> {
        if self.is("}") {
            return Ok(Stmt {
                kind: StmtKind::Empty,
                pos: self.pos(),
            });
        }
        self.block_item()
    }

    // ----- expressions -----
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

    fn assign_expr(&mut self) -> PResult<Expr> {
        self.enter()?;
        let d = self.depth;
        let r = self.assign_inner();
        self.depth = d;
        self.leave();
        r
    }

    fn assign_inner(&mut self) -> PResult<Expr> {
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

    fn cond_expr(&mut self) -> PResult<Expr> {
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

    fn binary(&mut self, min: u8) -> PResult<Expr> {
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

    fn unary(&mut self) -> PResult<Expr> {
        self.enter()?;
        let r = self.unary_inner();
        self.leave();
        r
    }

    fn unary_inner(&mut self) -> PResult<Expr> {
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
                        return self.error(pos, "compound literals are not supported");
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

    fn postfix(&mut self) -> PResult<Expr> {
        let mut e = self.primary()?;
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

    fn primary(&mut self) -> PResult<Expr> {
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

    // ----- integer constant expressions -----
    fn const_int(&mut self, e: &Expr) -> PResult<i64> {
        match self.eval_const(e) {
            Ok(v) => Ok(v),
            Err(m) => self.error(e.pos, m),
        }
    }

    fn eval_const(&self, e: &Expr) -> Result<i64, String> {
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

/// Parameter names and positions of a function declarator.
type ParamNames = Vec<(Option<Rc<str>>, Pos)>;
/// A parsed declarator: name, type, position, parameter names.
type Declarator = (Option<Rc<str>>, Type, Pos, ParamNames);

enum Suffix {
    Array(Option<u32>),
    Func(FuncSig),
}

/// Replaces the innermost `Void` placeholder of a nested declarator with `t`.
fn substitute(inner: &Type, t: &Type) -> Type {
    match inner {
        Type::Void => t.clone(),
        Type::Ptr(p) => Type::ptr(substitute(p, t)),
        Type::Array(e, n) => Type::Array(Rc::new(substitute(e, t)), *n),
        Type::Func(s) => {
            let mut s2 = (**s).clone();
            s2.ret = substitute(&s.ret, t);
            Type::Func(Rc::new(s2))
        }
        other => other.clone(),
    }
}

fn number(s: &str) -> Option<ExprKind> {
    let lower = s.to_ascii_lowercase();
    let is_hex = lower.starts_with("0x");
    if !is_hex && (lower.contains('.') || lower.contains('e')) || (is_hex && lower.contains('p')) {
        let (body, ty) = if let Some(b) = lower.strip_suffix('f') {
            (b, Type::F32)
        } else if let Some(b) = lower.strip_suffix('l') {
            (b, Type::F64)
        } else {
            (lower.as_str(), Type::F64)
        };
        let v: f64 = body.parse().ok()?;
        return Some(ExprKind::Float(v, ty));
    }
    let (v, (uns, long, dec)) = parse_int_literal(s)?;
    let ty = if uns {
        if !long && v <= u64::from(u32::MAX) {
            Type::U32
        } else {
            Type::U64
        }
    } else if !long && v <= i32::MAX as u64 {
        Type::I32
    } else if !long && !dec && v <= u64::from(u32::MAX) {
        Type::U32
    } else if v <= i64::MAX as u64 {
        Type::I64
    } else {
        Type::U64
    };
    Some(ExprKind::Int(v, ty))
}

/// Reserved words (cannot be identifiers).
pub fn is_keyword(s: &str) -> bool {
    matches!(
        s,
        "auto"
            | "break"
            | "case"
            | "char"
            | "const"
            | "continue"
            | "default"
            | "do"
            | "double"
            | "else"
            | "enum"
            | "extern"
            | "float"
            | "for"
            | "goto"
            | "if"
            | "int"
            | "long"
            | "register"
            | "return"
            | "short"
            | "signed"
            | "sizeof"
            | "static"
            | "struct"
            | "switch"
            | "typedef"
            | "union"
            | "unsigned"
            | "void"
            | "volatile"
            | "while"
            | "bool"
            | "_Bool"
            | "inline"
            | "restrict"
    )
}
