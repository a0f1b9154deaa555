//! Parser: preprocessed tokens → [`ast`](super::ast), declarations resolved to [`Type`]s.
//!
//! Recursive descent with precedence climbing for binary operators. Typedef
//! names and enum constants are tracked in scopes; enum constants, array sizes
//! and case labels are folded here (integer constant expressions). Errors are
//! recorded and the parser resynchronises at `;`/`}` so that all errors are found.
//!
//! This module holds the parser state, token helpers, scopes and error
//! recovery; [`decl`] parses declarations, [`stmt`] statements, [`expr`]
//! expressions, [`consts`] folds integer constant expressions and
//! [`literals`] decodes number and character spellings.

mod consts;
mod decl;
mod expr;
mod literals;
mod stmt;

pub use literals::{char_value, parse_int_literal};

use super::ast::{Expr, Item};
use super::lexer::{Tok, Token};
use super::source::{Diags, Pos};
use super::types::{Type, TypeTable};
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
    /// A struct/union tag (type id, is union); stored under the key
    /// `"struct NAME"` (see [`Parser::tag_key`]) so that tags follow block scopes
    /// without clashing with ordinary identifiers.
    Tag(u32, bool),
}

/// Result of parsing a translation unit.
#[derive(Debug)]
pub struct Unit {
    /// Items in order.
    pub items: Vec<Item>,
    /// Struct definitions.
    pub types: TypeTable,
}

/// The parser.
pub struct Parser<'a> {
    toks: Vec<Token>,
    i: usize,
    diags: &'a mut Diags,
    scopes: Vec<HashMap<Rc<str>, Sym>>,
    types: TypeTable,
    depth: u32,
    max_depth: u32,
    eof: Token,
    /// `--std c89`: each C99 construct is an error naming it.
    c89: bool,
    /// Per enumeration tag, whether none of its enumerators is negative (gcc then makes the
    /// enumeration's type `unsigned int`, which decides a bit-field of it: see `struct_spec`).
    enum_unsigned: HashMap<Rc<str>, bool>,
    /// Whether the last `enum` specifier `decl_specs` read has no negative enumerator.
    last_enum_unsigned: bool,
    /// The size expression of the variable length array the last declarator declared (C99
    /// 6.7.5.2: its first dimension), taken by the callers that allow one.
    vla_size: Option<Expr>,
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
            c89: false,
            enum_unsigned: HashMap::new(),
            last_enum_unsigned: false,
            vla_size: None,
        }
    }

    /// Refuses the C99 constructs (`--std c89`).
    pub fn strict_c89(mut self, on: bool) -> Self {
        self.c89 = on;
        self
    }

    /// In strict C89, the error that `what` is C99 (reported, and parsing goes on as C99 so that
    /// every such construct is named once); otherwise nothing.
    pub(super) fn c99(&mut self, pos: Pos, what: &str) -> PResult<()> {
        if self.c89 {
            self.diags
                .error(pos, format!("{what} is C99: `--std c89` refuses it"));
        }
        Ok(())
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
    /// Scope key of a struct/union tag.
    fn tag_key(tag: &str) -> Rc<str> {
        Rc::from(format!("struct {tag}"))
    }
    /// The visible declaration of tag `t`: (id, is union, declared in the innermost scope).
    fn lookup_tag(&self, t: &str) -> Option<(u32, bool, bool)> {
        let key = Self::tag_key(t);
        let n = self.scopes.len();
        self.scopes
            .iter()
            .enumerate()
            .rev()
            .find_map(|(k, s)| match s.get(&key) {
                Some(Sym::Tag(id, u)) => Some((*id, *u, k + 1 == n)),
                _ => None,
            })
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
