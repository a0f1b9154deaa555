//! Declarations: declaration specifiers, `struct`/`union`/`enum` specifiers,
//! declarators (pointers, arrays, functions, nested), parameter lists, type
//! names, initialisers and external definitions (functions, globals, typedefs).

use super::{PResult, Parser, Sym, is_keyword};
use crate::front::ast::*;
use crate::front::source::Pos;
use crate::front::types::{ANONYMOUS_MEMBER, FieldDecl, FuncSig, StructDef, Type};
use std::collections::HashMap;
use std::rc::Rc;

impl Parser<'_> {
    pub(super) fn external(&mut self) -> PResult<Option<Item>> {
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
                vla: None,
            });
            if !self.eat(",") {
                break;
            }
        }
        self.expect(";")?;
        let _ = spos;
        Ok(Some(Item::Decl(decls)))
    }

    pub(super) fn function_body(&mut self, params: &[(Option<Rc<str>>, Pos)]) -> PResult<Stmt> {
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
    /// Whether the `(` at the cursor opens a parenthesised declarator rather than a parameter
    /// list: `(*`, `((`, `([` (abstract, as in `int ([4])`), or `(name` where `name` is not a type
    /// (`int (f)(int x)`; `int (T)` with `T` a typedef name is a function of a `T`).
    fn nested_declarator_follows(&self) -> bool {
        let next = self.peek_at(1);
        if next.is("*") || next.is("(") || next.is("[") {
            return true;
        }
        match next.ident() {
            Some(s) if !is_keyword(s) => !matches!(self.lookup(s), Some(Sym::Typedef(_))),
            _ => false,
        }
    }

    pub(super) fn is_type_start(&self) -> bool {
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

    pub(super) fn decl_specs(&mut self, allow_storage: bool) -> PResult<(Type, Storage)> {
        let start = self.pos();
        let mut storage = Storage::None;
        let (mut n_long, mut n_short, mut n_int, mut n_char) = (0, 0, 0, 0);
        let (mut signed, mut unsigned) = (false, false);
        let mut base: Option<Type> = None;
        let mut any = false;
        self.last_enum_unsigned = false;
        loop {
            let t = self.peek().clone();
            let Some(s) = t.ident().cloned() else { break };
            match &*s {
                "inline" | "restrict" => self.c99(t.pos, &format!("`{s}`"))?,
                "const" | "volatile" | "auto" | "register" => {}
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
                "long" => {
                    n_long += 1;
                    if n_long == 2 {
                        self.c99(t.pos, "`long long`")?;
                    }
                }
                "short" => n_short += 1,
                "int" => n_int += 1,
                "char" => n_char += 1,
                "signed" => signed = true,
                "unsigned" => unsigned = true,
                "void" | "float" | "double" | "bool" | "_Bool" => {
                    if &*s == "_Bool" {
                        self.c99(t.pos, "`_Bool`")?;
                    }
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

    pub(super) fn struct_spec(&mut self, is_union: bool, pos: Pos) -> PResult<Type> {
        self.enter()?;
        let r = self.struct_spec_inner(is_union, pos);
        self.leave();
        r
    }

    fn struct_spec_inner(&mut self, is_union: bool, pos: Pos) -> PResult<Type> {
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
        // A reference (no body) names the visible tag; a definition completes a
        // tag declared in the innermost scope or declares a new one there.
        let visible = tag.as_deref().and_then(|t| self.lookup_tag(t));
        let id = match (&tag, visible) {
            (Some(t), Some((id, u, inner))) if !has_body || inner => {
                if u != is_union {
                    return self.error(pos, format!("`{t}` defined as wrong kind of tag"));
                }
                if has_body && self.types.structs[id as usize].complete {
                    return self.error(pos, format!("redefinition of `{t}`"));
                }
                id
            }
            _ => self.new_struct(tag.clone(), is_union),
        };
        if !has_body {
            return Ok(Type::Struct(id));
        }
        self.i += 1;
        let mut fields: Vec<FieldDecl> = Vec::new();
        while !self.is("}") {
            if self.at_eof() {
                return self.error(pos, "unterminated struct definition");
            }
            let (base, _) = self.decl_specs(false)?;
            // A bit-field of an enumeration with no negative enumerator is unsigned, as gcc
            // makes it (C leaves a bit-field of enum type to the implementation).
            let enum_unsigned = self.last_enum_unsigned && base == Type::I32;
            // An anonymous struct or union member (C11 6.7.2.1): its members are found as the
            // enclosing one's (`TypeTable::member`).
            if let Type::Struct(inner) = base
                && self.is(";")
            {
                let fpos = self.pos();
                let untagged = self
                    .types
                    .structs
                    .get(inner as usize)
                    .is_some_and(|d| &*d.name == "<anonymous>");
                if !untagged {
                    // Declares nothing (gcc warns; C11 allows only an untagged one here).
                    self.diags.error(
                        fpos,
                        "expected member name (only an untagged struct or union may be an anonymous member)",
                    );
                    self.expect(";")?;
                    continue;
                }
                if self.c89 {
                    return self.error(
                        fpos,
                        "an anonymous struct or union member is C11: `--std c89` refuses it",
                    );
                }
                let name: Rc<str> = format!("{ANONYMOUS_MEMBER}{}", fields.len()).into();
                fields.push(FieldDecl {
                    name: Some(name),
                    ty: base,
                    width: None,
                });
                self.expect(";")?;
                continue;
            }
            loop {
                let (name, ty, fpos) = if self.is(":") {
                    (None, base.clone(), self.pos())
                } else {
                    let (name, ty, fpos, _) = self.declarator(base.clone())?;
                    (name, ty, fpos)
                };
                let width = if self.eat(":") {
                    let e = self.cond_expr()?;
                    let epos = e.pos;
                    let w = self.const_int(&e)?;
                    Some(self.bit_field_width(&name, &ty, w, epos))
                } else {
                    None
                };
                let ty = if width.is_some() && enum_unsigned && ty == Type::I32 {
                    Type::U32
                } else {
                    ty
                };
                match &name {
                    Some(n) if fields.iter().any(|f| f.name.as_ref() == Some(n)) => {
                        return self.error(fpos, format!("duplicate member `{n}`"));
                    }
                    None if width.is_none() => return self.error(fpos, "expected member name"),
                    _ => fields.push(FieldDecl { name, ty, width }),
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

    /// Checks a bit-field's width against its type (an integer type, at most its size in
    /// bits; zero only without a name). A bad width is reported and parsing goes on with a
    /// width that is valid.
    fn bit_field_width(&mut self, name: &Option<Rc<str>>, ty: &Type, w: i64, pos: Pos) -> u32 {
        let what = name
            .as_ref()
            .map(|n| format!("bit-field `{n}`"))
            .unwrap_or_else(|| "unnamed bit-field".into());
        let bits = i64::from(ty.size(&self.types).unwrap_or(0)) * 8;
        let problem = if !ty.is_integer() {
            Some(format!(
                "{what} has non-integer type `{}`",
                ty.name(&self.types)
            ))
        } else if w < 0 {
            Some(format!("{what} has negative width ({w})"))
        } else if w == 0 && name.is_some() {
            Some(format!("{what} has zero width"))
        } else if w > bits {
            Some(format!(
                "width of {what} ({w} bits) exceeds the width of its type ({bits} bits)"
            ))
        } else {
            None
        };
        match problem {
            Some(m) => {
                self.diags.error(pos, m);
                1
            }
            None => w as u32,
        }
    }

    pub(super) fn new_struct(&mut self, tag: Option<Rc<str>>, is_union: bool) -> u32 {
        let id = self.types.structs.len() as u32;
        self.types.structs.push(StructDef {
            name: tag.clone().unwrap_or_else(|| "<anonymous>".into()),
            is_union,
            fields: Vec::new(),
            size: 0,
            align: 1,
            complete: false,
        });
        if let Some(t) = tag {
            self.declare(Self::tag_key(&t), Sym::Tag(id, is_union));
        }
        id
    }

    /// An `enum` specifier: its enumerators are declared; [`Parser::last_enum_unsigned`] says
    /// whether none of them is negative (for a tag without a body, what its definition said).
    pub(super) fn enum_spec(&mut self) -> PResult<()> {
        let tag = match self.peek().ident() {
            Some(t) if !self.is("{") => {
                let t = t.clone();
                self.i += 1;
                Some(t)
            }
            _ => None,
        };
        if !self.eat("{") {
            self.last_enum_unsigned = tag
                .as_ref()
                .and_then(|t| self.enum_unsigned.get(t).copied())
                .unwrap_or(false);
            return Ok(());
        }
        let mut next: i64 = 0;
        let mut unsigned = true;
        while !self.is("}") {
            let (name, _) = self.ident()?;
            if self.eat("=") {
                let e = self.cond_expr()?;
                next = self.const_int(&e)?;
            }
            unsigned &= next >= 0;
            self.declare(name, Sym::Enum(next));
            next = next.wrapping_add(1);
            if !self.eat(",") {
                break;
            }
        }
        if let Some(t) = tag {
            self.enum_unsigned.insert(t, unsigned);
        }
        self.last_enum_unsigned = unsigned;
        self.expect("}")
    }

    /// Parses a declarator; returns name, type, position and (for functions) parameter names.
    /// A variable length array is an error here (see [`Parser::declarator_vla`]).
    pub(super) fn declarator(&mut self, base: Type) -> PResult<Declarator> {
        let pos = self.pos();
        let (d, vla) = self.declarator_vla(base)?;
        if let Some(e) = vla {
            let _ = pos;
            return self.error(
                e.pos,
                "a variable length array may only be declared as a local variable or a parameter",
            );
        }
        Ok(d)
    }

    /// As [`Parser::declarator`], also allowing a variable length array: a local variable's or a
    /// parameter's first dimension that is not a constant. Returns it as an incomplete array
    /// with the size expression.
    pub(super) fn declarator_vla(&mut self, base: Type) -> PResult<(Declarator, Option<Expr>)> {
        self.enter()?;
        self.vla_size = None;
        let r = self.declarator_inner(base);
        self.leave();
        let vla = self.vla_size.take();
        Ok((r?, vla))
    }

    pub(super) fn declarator_inner(&mut self, base: Type) -> PResult<Declarator> {
        // Derived types are bounded by the nesting limit: deeper ones would make
        // every recursive walk over the type (and its drop) overflow the stack.
        let mut depth = derivation_depth(&base);
        let mut ty = base;
        while self.eat("*") {
            depth += 1;
            if depth > self.max_depth {
                return self.error(self.pos(), "type is nested too deeply");
            }
            ty = Type::ptr(ty);
            while self.eat_kw("const") || self.eat_kw("volatile") || self.eat_kw("restrict") {}
        }
        let pos = self.pos();
        // Nested declarator: parse it against a placeholder, then substitute.
        let mut nested: Option<Declarator> = None;
        let mut name = None;
        if self.is("(") && self.nested_declarator_follows() {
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
            if (self.is("[") || self.is("(")) && depth + suffixes.len() as u32 >= self.max_depth {
                return self.error(self.pos(), "type is nested too deeply");
            }
            if self.eat("[") {
                // C99 6.7.5.3: a parameter's array may carry qualifiers and `static` (the
                // parameter is a pointer all the same).
                let qpos = self.pos();
                let mut qualified = false;
                while self.eat_kw("const")
                    || self.eat_kw("volatile")
                    || self.eat_kw("restrict")
                    || self.eat_kw("static")
                {
                    qualified = true;
                }
                if qualified {
                    self.c99(qpos, "a qualified array parameter")?;
                }
                // `[*]`: a variable length array of unspecified size, in a prototype.
                if self.is("*") && self.peek_at(1).is("]") {
                    self.i += 1;
                }
                if self.eat("]") {
                    suffixes.push(Suffix::Array(None));
                } else {
                    let e = self.assign_expr()?;
                    let epos = e.pos;
                    self.expect("]")?;
                    match self.eval_const(&e) {
                        Ok(n) if !(0..=i64::from(u32::MAX)).contains(&n) => {
                            return self.error(epos, "array size out of range");
                        }
                        Ok(n) => suffixes.push(Suffix::Array(Some(n as u32))),
                        // C99: a variable length array (checked where it is declared).
                        Err(_) => suffixes.push(Suffix::Vla(e)),
                    }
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
        let outermost = suffixes.len().saturating_sub(1);
        for (k, s) in suffixes.into_iter().rev().enumerate() {
            let s = match s {
                Suffix::Vla(e) if k == outermost && name.is_some() => {
                    self.c99(e.pos, "a variable length array")?;
                    self.vla_size = Some(e);
                    Suffix::Array(None)
                }
                Suffix::Vla(e) => {
                    return self.error(
                        e.pos,
                        "only the first dimension of a variable length array may vary (the array size is not a constant)",
                    );
                }
                s => s,
            };
            ty = match s {
                Suffix::Vla(e) => return self.error(e.pos, "the array size is not a constant"),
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
            if derivation_depth(&inner) + derivation_depth(&ty) > self.max_depth {
                return self.error(ipos, "type is nested too deeply");
            }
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

    pub(super) fn params(&mut self) -> PResult<(FuncSig, ParamNames)> {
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
            // A parameter's variable length array is a pointer like any array parameter (its size
            // expression is not evaluated).
            let ((name, ty, pos, _), _) = self.declarator_vla(base)?;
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

    pub(super) fn type_name(&mut self) -> PResult<Type> {
        let (base, _) = self.decl_specs(false)?;
        let (name, ty, pos, _) = self.declarator(base)?;
        if name.is_some() {
            return self.error(pos, "unexpected name in type name");
        }
        Ok(ty)
    }

    pub(super) fn initializer(&mut self) -> PResult<Init> {
        if self.is("{") {
            let pos = self.pos();
            self.i += 1;
            self.enter()?;
            let mut items = Vec::new();
            while !self.is("}") {
                if self.is(".") || self.is("[") {
                    let dpos = self.pos();
                    self.c99(dpos, "a designated initialiser")?;
                    let mut designators = Vec::new();
                    loop {
                        if self.eat(".") {
                            let Some(name) = self.peek().ident().cloned() else {
                                return self.error(self.pos(), "expected a member name after `.`");
                            };
                            self.i += 1;
                            designators.push(Designator::Field(name));
                        } else if self.eat("[") {
                            let e = self.cond_expr()?;
                            let n = self.const_int(&e)?;
                            self.expect("]")?;
                            designators.push(Designator::Index(n));
                        } else {
                            break;
                        }
                    }
                    self.expect("=")?;
                    let init = self.initializer()?;
                    items.push(Init::Designated(designators, Box::new(init), dpos));
                    if !self.eat(",") {
                        break;
                    }
                    continue;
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
}

/// Parameter names and positions of a function declarator.
pub(super) type ParamNames = Vec<(Option<Rc<str>>, Pos)>;
/// A parsed declarator: name, type, position, parameter names.
pub(super) type Declarator = (Option<Rc<str>>, Type, Pos, ParamNames);

pub(super) enum Suffix {
    Array(Option<u32>),
    /// A first dimension that is not a constant: a variable length array.
    Vla(Expr),
    Func(FuncSig),
}

/// Number of pointer/array/function derivations from `t` down to its base type
/// (computed without recursion).
pub(super) fn derivation_depth(t: &Type) -> u32 {
    let mut n = 0;
    let mut t = t;
    loop {
        t = match t {
            Type::Ptr(p) => p,
            Type::Array(e, _) => e,
            Type::Func(s) => &s.ret,
            _ => return n,
        };
        n += 1;
    }
}

/// Replaces the innermost `Void` placeholder of a nested declarator with `t`.
pub(super) fn substitute(inner: &Type, t: &Type) -> Type {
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
