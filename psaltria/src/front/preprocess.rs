//! Preprocessor: `#include`, `#define` (object- and function-like, `#`, `##`,
//! `__VA_ARGS__`), `#undef`, conditional compilation and `#error`.
//!
//! Macro expansion uses hide sets (Prosser's algorithm, simplified): a token
//! produced by expanding macro `M` is never expanded as `M` again. Expanded
//! tokens carry the position of the invocation, so every diagnostic points at a
//! real `file:line:col`. Total output is bounded by `Limits::max_tokens`.

use super::headers;
use super::lexer::{Tok, Token, lex, lex_dialect};
use super::pp_expr;
use super::source::{Diags, Pos};
use crate::{IncludeResolver, Limits};
use std::collections::{HashMap, HashSet, VecDeque};
use std::rc::Rc;

#[derive(Debug, Clone)]
struct Macro {
    params: Option<Vec<Rc<str>>>,
    variadic: bool,
    body: Vec<Token>,
}

#[derive(Debug)]
struct Cond {
    active: bool,
    taken: bool,
    parent_active: bool,
    else_seen: bool,
    pos: Pos,
}

/// Preprocessor state for one compilation.
pub struct Preprocessor<'a> {
    diags: &'a mut Diags,
    resolver: &'a dyn IncludeResolver,
    limits: &'a Limits,
    macros: HashMap<Rc<str>, Macro>,
    /// `#pragma push_macro("name")`: the definitions saved per name (`None`: was undefined).
    pushed: HashMap<Rc<str>, Vec<Option<Macro>>>,
    /// Per source file, what `#line N` added to the physical line numbers `__LINE__` reports.
    line_offset: HashMap<u32, i64>,
    out: Vec<Token>,
    produced: usize,
    overflow: bool,
    once: HashSet<String>,
    /// Strict C89 (`--std c89`): `//` comments and variadic macros are refused as C99.
    c89: bool,
}

impl std::fmt::Debug for Preprocessor<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Preprocessor")
            .field("macros", &self.macros.len())
            .finish()
    }
}

impl Preprocessor<'_> {
    /// Refuses the C99 constructs of the preprocessor and lexer (`--std c89`).
    pub fn strict_c89(mut self, on: bool) -> Self {
        self.c89 = on;
        self
    }
}

fn line_end(toks: &[Token], from: usize) -> usize {
    let mut j = from + 1;
    while j < toks.len() && !toks[j].bol {
        j += 1;
    }
    j
}

impl<'a> Preprocessor<'a> {
    /// Creates a preprocessor with the predefined macros.
    pub fn new(
        diags: &'a mut Diags,
        resolver: &'a dyn IncludeResolver,
        limits: &'a Limits,
        defines: &[(String, String)],
    ) -> Self {
        let mut pp = Preprocessor {
            diags,
            resolver,
            limits,
            macros: HashMap::new(),
            pushed: HashMap::new(),
            line_offset: HashMap::new(),
            out: Vec::new(),
            produced: 0,
            overflow: false,
            once: HashSet::new(),
            c89: false,
        };
        pp.define_text("__PSALTRIA__", "1");
        pp.define_text("__CARMINA_C__", "1");
        // The data model: long and pointers are 64-bit, as on the gcc targets Carmina matches.
        pp.define_text("__LP64__", "1");
        pp.define_text("_LP64", "1");
        for (k, v) in defines {
            pp.define_text(k, v);
        }
        pp
    }

    fn define_text(&mut self, name: &str, value: &str) {
        let mut scratch = Diags::default();
        let body = lex(value, u32::MAX, &mut scratch);
        self.macros.insert(
            name.into(),
            Macro {
                params: None,
                variadic: false,
                body,
            },
        );
    }

    /// Preprocesses a file (and everything it includes); returns the token stream.
    pub fn run(mut self, name: &str, text: &str) -> Vec<Token> {
        self.file(name, text, 0, Pos::default());
        self.out
    }

    fn file(&mut self, name: &str, text: &str, depth: u32, from: Pos) {
        if text.len() > self.limits.max_source_bytes
            || self.diags.sources.total_bytes() + text.len()
                > self.limits.max_source_bytes.saturating_mul(4)
        {
            self.diags
                .error(from, format!("source `{name}` exceeds the size limit"));
            return;
        }
        let fid = self.diags.sources.add(name, text);
        let toks = lex_dialect(text, fid, self.diags, self.c89);
        let mut conds: Vec<Cond> = Vec::new();
        let mut i = 0;
        while i < toks.len() {
            if self.overflow || self.diags.full() {
                return;
            }
            if toks[i].bol && toks[i].is("#") {
                let j = line_end(&toks, i);
                self.directive(&toks[i], &toks[i + 1..j], &mut conds, depth, name);
                i = j;
                continue;
            }
            let mut j = i + 1;
            while j < toks.len() && !(toks[j].bol && toks[j].is("#")) {
                j += 1;
            }
            if conds.last().is_none_or(|c| c.active) {
                let run: Vec<Token> = toks[i..j].to_vec();
                let expanded = self.expand(run, 0);
                self.out.extend(expanded);
            }
            i = j;
        }
        for c in conds {
            self.diags
                .error(c.pos, "unterminated conditional directive");
        }
    }

    fn directive(
        &mut self,
        hash: &Token,
        line: &[Token],
        conds: &mut Vec<Cond>,
        depth: u32,
        cur_file: &str,
    ) {
        let Some(first) = line.first() else { return };
        let name = match &first.tok {
            Tok::Ident(s) => s.to_string(),
            _ => {
                if conds.last().is_none_or(|c| c.active) {
                    self.diags
                        .error(first.pos, "invalid preprocessing directive");
                }
                return;
            }
        };
        let args = &line[1..];
        let active = conds.last().is_none_or(|c| c.active);
        match name.as_str() {
            "if" | "ifdef" | "ifndef" => {
                let v = if !active {
                    false
                } else if name == "if" {
                    self.eval_if(first.pos, args)
                } else {
                    match args.first().and_then(|t| t.ident()) {
                        Some(id) => self.macros.contains_key(id) == (name == "ifdef"),
                        None => {
                            self.bad_macro_name(first.pos, &name, args);
                            false
                        }
                    }
                };
                conds.push(Cond {
                    active: active && v,
                    taken: v,
                    parent_active: active,
                    else_seen: false,
                    pos: hash.pos,
                });
            }
            "elif" => {
                let Some(c) = conds.last() else {
                    self.diags.error(first.pos, "#elif without #if");
                    return;
                };
                if c.else_seen {
                    self.diags.error(first.pos, "#elif after #else");
                }
                let (pa, taken) = (c.parent_active, c.taken);
                let v = pa && !taken && self.eval_if(first.pos, args);
                if let Some(c) = conds.last_mut() {
                    c.active = v;
                    c.taken |= v;
                }
            }
            "else" => match conds.last_mut() {
                Some(c) => {
                    if c.else_seen {
                        self.diags.error(first.pos, "#else after #else");
                    }
                    c.else_seen = true;
                    c.active = c.parent_active && !c.taken;
                    c.taken = true;
                }
                None => self.diags.error(first.pos, "#else without #if"),
            },
            "endif" => {
                if conds.pop().is_none() {
                    self.diags.error(first.pos, "#endif without #if");
                }
            }
            _ if !active => {}
            "define" => self.define(first.pos, args),
            "undef" => match args.first().and_then(|t| t.ident()) {
                Some(id) => {
                    self.macros.remove(id);
                }
                None => self.bad_macro_name(first.pos, "undef", args),
            },
            "include" => self.include(
                args.first().map_or(first.pos, |t| t.pos),
                args,
                depth,
                cur_file,
            ),
            "error" => {
                let msg: Vec<String> = args.iter().map(Token::spell).collect();
                self.diags
                    .error(first.pos, format!("#error {}", msg.join(" ")));
            }
            "pragma" => {
                let what = args.first().and_then(|t| t.ident()).cloned();
                match what.as_deref() {
                    Some("once") => {
                        self.once.insert(cur_file.to_string());
                    }
                    // `#pragma push_macro("name")` / `pop_macro("name")` (gcc, MSVC): save and
                    // restore a macro's definition.
                    Some(op @ ("push_macro" | "pop_macro")) => {
                        let name = match args.get(1..4) {
                            Some(
                                [
                                    l,
                                    Token {
                                        tok: Tok::Str(n), ..
                                    },
                                    r,
                                ],
                            ) if l.is("(") && r.is(")") => {
                                Some(Rc::<str>::from(n.trim_matches('"')))
                            }
                            _ => None,
                        };
                        let Some(name) = name else {
                            self.diags.error(
                                first.pos,
                                format!(
                                    "#pragma {op} takes a macro name in quotes: {op}(\"NAME\")"
                                ),
                            );
                            return;
                        };
                        if op == "push_macro" {
                            let saved = self.macros.get(&name).cloned();
                            self.pushed.entry(name).or_default().push(saved);
                        } else if let Some(saved) = self.pushed.get_mut(&name).and_then(Vec::pop) {
                            match saved {
                                Some(m) => {
                                    self.macros.insert(name, m);
                                }
                                None => {
                                    self.macros.remove(&name);
                                }
                            }
                        }
                    }
                    _ => {}
                }
            }
            "line" => {
                // `#line N ["file"]` (after macro expansion): the next line is line N for
                // `__LINE__` (diagnostics keep naming physical lines).
                let expanded = self.expand(line[1..].to_vec(), 0);
                let n = expanded.first().and_then(|t| match &t.tok {
                    Tok::Num(n) => n.parse::<i64>().ok(),
                    _ => None,
                });
                match n {
                    Some(n) if n > 0 => {
                        let physical_next = i64::from(first.pos.line) + 1;
                        self.line_offset.insert(first.pos.file, n - physical_next);
                    }
                    _ => self
                        .diags
                        .error(first.pos, "#line takes a positive line number"),
                }
            }
            "warning" | "ident" => {}
            _ => self.diags.error(
                first.pos,
                format!("unknown preprocessing directive `#{name}`"),
            ),
        }
    }

    /// Reports a missing macro name (at the directive) or one that is not an
    /// identifier (at that token).
    fn bad_macro_name(&mut self, pos: Pos, directive: &str, args: &[Token]) {
        match args.first() {
            Some(t) => self.diags.error(t.pos, "macro name must be an identifier"),
            None => self
                .diags
                .error(pos, format!("#{directive} needs a macro name")),
        }
    }

    fn define(&mut self, pos: Pos, args: &[Token]) {
        let Some(name) = args.first().and_then(|t| t.ident()).cloned() else {
            self.bad_macro_name(pos, "define", args);
            return;
        };
        let mut i = 1;
        let mut params = None;
        let mut variadic = false;
        if args.get(1).is_some_and(|t| t.is("(") && !t.space) {
            let mut ps = Vec::new();
            i = 2;
            loop {
                let Some(t) = args.get(i) else {
                    self.diags.error(pos, "unterminated macro parameter list");
                    return;
                };
                if t.is(")") && ps.is_empty() && !variadic {
                    i += 1;
                    break;
                }
                if t.is("...") {
                    if self.c89 {
                        self.diags
                            .error(t.pos, "a variadic macro is C99: `--std c89` refuses it");
                    }
                    variadic = true;
                    ps.push(Rc::from("__VA_ARGS__"));
                } else if let Some(id) = t.ident() {
                    if ps.contains(id) {
                        self.diags
                            .error(t.pos, format!("duplicate macro parameter `{id}`"));
                    }
                    ps.push(id.clone());
                } else {
                    self.diags.error(t.pos, "expected macro parameter name");
                    return;
                }
                i += 1;
                match args.get(i) {
                    Some(t) if t.is(",") && !variadic => i += 1,
                    Some(t) if t.is(")") => {
                        i += 1;
                        break;
                    }
                    Some(t) => {
                        self.diags
                            .error(t.pos, "expected `,` or `)` in macro parameter list");
                        return;
                    }
                    None => {
                        self.diags.error(pos, "unterminated macro parameter list");
                        return;
                    }
                }
            }
            params = Some(ps);
        }
        let body: Vec<Token> = args[i.min(args.len())..].to_vec();
        if let (Some(f), Some(l)) = (body.first(), body.last())
            && (f.is("##") || l.is("##"))
        {
            self.diags.error(
                f.pos,
                "`##` cannot appear at either end of a macro expansion",
            );
            return;
        }
        self.macros.insert(
            name,
            Macro {
                params,
                variadic,
                body,
            },
        );
    }

    fn include(&mut self, pos: Pos, args: &[Token], depth: u32, cur_file: &str) {
        let toks: Vec<Token> = if matches!(args.first().map(|t| &t.tok), Some(Tok::Str(_)))
            || args.first().is_some_and(|t| t.is("<"))
        {
            args.to_vec()
        } else {
            self.expand(args.to_vec(), 0)
        };
        let (name, system) = match toks.first().map(|t| &t.tok) {
            Some(Tok::Str(s)) if s.len() >= 2 => (s[1..s.len() - 1].to_string(), false),
            Some(Tok::Punct("<")) => {
                let mut n = String::new();
                let mut closed = false;
                for t in &toks[1..] {
                    if t.is(">") {
                        closed = true;
                        break;
                    }
                    n.push_str(&t.spell());
                }
                if !closed {
                    self.diags.error(pos, "missing `>` in #include");
                    return;
                }
                (n, true)
            }
            _ => {
                self.diags.error(pos, "#include expects \"FILE\" or <FILE>");
                return;
            }
        };
        if depth + 1 > self.limits.max_include_depth {
            self.diags.error(
                pos,
                format!(
                    "#include nested too deeply (limit {})",
                    self.limits.max_include_depth
                ),
            );
            return;
        }
        let found = self
            .resolver
            .resolve(&name, system, cur_file)
            .or_else(|| headers::builtin(&name).map(|t| (format!("<{name}>"), t.to_string())));
        match found {
            Some((path, text)) => {
                if self.once.contains(&path) {
                    return;
                }
                self.file(&path, &text, depth + 1, pos);
            }
            None => self
                .diags
                .error(pos, format!("cannot find include file `{name}`")),
        }
    }

    fn eval_if(&mut self, pos: Pos, args: &[Token]) -> bool {
        let mut toks = Vec::new();
        let mut i = 0;
        while i < args.len() {
            let t = &args[i];
            if t.ident().is_some_and(|s| &**s == "defined") {
                let (name, skip) = if args.get(i + 1).is_some_and(|t| t.is("(")) {
                    (
                        args.get(i + 2).and_then(|t| t.ident()).cloned(),
                        if args.get(i + 3).is_some_and(|t| t.is(")")) {
                            4
                        } else {
                            0
                        },
                    )
                } else {
                    (args.get(i + 1).and_then(|t| t.ident()).cloned(), 2)
                };
                match (name, skip) {
                    (Some(n), s) if s > 0 => {
                        let v = if self.macros.contains_key(&n) {
                            "1"
                        } else {
                            "0"
                        };
                        toks.push(Token {
                            tok: Tok::Num(v.into()),
                            ..t.clone()
                        });
                        i += s;
                        continue;
                    }
                    _ => {
                        self.diags.error(t.pos, "`defined` needs a macro name");
                        return false;
                    }
                }
            }
            toks.push(t.clone());
            i += 1;
        }
        let toks = self.expand(toks, 0);
        match pp_expr::eval(&toks) {
            Ok(v) => v != 0,
            Err((p, m)) => {
                self.diags.error(p.unwrap_or(pos), m);
                false
            }
        }
    }

    fn bump_produced(&mut self, n: usize, pos: Pos) -> bool {
        self.produced = self.produced.saturating_add(n);
        if self.produced > self.limits.max_tokens {
            if !self.overflow {
                self.diags.error(
                    pos,
                    format!(
                        "preprocessing produced more than {} tokens",
                        self.limits.max_tokens
                    ),
                );
            }
            self.overflow = true;
            return false;
        }
        true
    }

    /// Fully macro-expands a token sequence.
    fn expand(&mut self, toks: Vec<Token>, depth: u32) -> Vec<Token> {
        if depth > self.limits.max_nesting {
            if let Some(t) = toks.first() {
                self.diags.error(t.pos, "macro arguments nested too deeply");
            }
            self.overflow = true;
            return Vec::new();
        }
        let mut input: VecDeque<Token> = toks.into();
        let mut out = Vec::new();
        while let Some(t) = input.pop_front() {
            if self.overflow {
                break;
            }
            let Some(name) = t.ident().cloned() else {
                out.push(t);
                continue;
            };
            if t.hide.as_ref().is_some_and(|h| h.contains(&name)) {
                out.push(t);
                continue;
            }
            if &*name == "__LINE__" || &*name == "__FILE__" {
                let tok = if &*name == "__LINE__" {
                    let offset = self.line_offset.get(&t.pos.file).copied().unwrap_or(0);
                    Tok::Num((i64::from(t.pos.line) + offset).to_string().into())
                } else {
                    Tok::Str(format!("{:?}", self.diags.sources.name(t.pos.file)).into())
                };
                out.push(Token { tok, ..t });
                continue;
            }
            let Some(m) = self.macros.get(&name).cloned() else {
                out.push(t);
                continue;
            };
            // The hide set of the expansion (Prosser's algorithm): the name token's, for a
            // function-like macro only what it shares with the closing parenthesis's (so a name
            // produced by an expansion and called with arguments from the source, as in
            // `CAT(A,B)(x)`, expands again), plus the macro itself.
            let mut inherited: Vec<Rc<str>> =
                t.hide.as_ref().map(|h| (**h).clone()).unwrap_or_default();
            let body = match &m.params {
                None => self.subst(&m, &[], depth),
                Some(params) => {
                    if !input.front().is_some_and(|n| n.is("(")) {
                        out.push(t);
                        continue;
                    }
                    input.pop_front();
                    let mut args: Vec<Vec<Token>> = vec![Vec::new()];
                    let mut level = 0;
                    let mut closed = false;
                    while let Some(a) = input.pop_front() {
                        if a.is("(") {
                            level += 1;
                        } else if a.is(")") {
                            if level == 0 {
                                closed = true;
                                let paren = a.hide.as_deref().map_or(&[][..], |h| &h[..]);
                                inherited.retain(|n| paren.contains(n));
                                break;
                            }
                            level -= 1;
                        } else if a.is(",")
                            && level == 0
                            && !(m.variadic && args.len() == params.len())
                        {
                            args.push(Vec::new());
                            continue;
                        }
                        if let Some(last) = args.last_mut() {
                            last.push(a);
                        }
                    }
                    if !closed {
                        self.diags
                            .error(t.pos, format!("unterminated call of macro `{name}`"));
                        return out;
                    }
                    if params.is_empty() && args.len() == 1 && args[0].is_empty() {
                        args.clear();
                    }
                    if m.variadic && args.len() + 1 == params.len() {
                        args.push(Vec::new());
                    }
                    if args.len() != params.len() {
                        self.diags.error(
                            t.pos,
                            format!(
                                "macro `{name}` expects {} argument(s), got {}",
                                params.len(),
                                args.len()
                            ),
                        );
                        out.push(Token {
                            tok: Tok::Num("0".into()),
                            ..t
                        });
                        continue;
                    }
                    self.subst(&m, &args, depth)
                }
            };
            if !self.bump_produced(body.len(), t.pos) {
                break;
            }
            let mut hide = inherited;
            hide.push(name.clone());
            let hide = Rc::new(hide);
            for (k, mut b) in body.into_iter().enumerate().rev() {
                b.pos = t.pos;
                b.bol = false;
                if k == 0 {
                    b.space = t.space;
                }
                let merged = match &b.hide {
                    Some(h) if !h.is_empty() => {
                        let mut v = (*hide).clone();
                        v.extend(h.iter().filter(|x| !hide.contains(x)).cloned());
                        Rc::new(v)
                    }
                    _ => hide.clone(),
                };
                b.hide = Some(merged);
                input.push_front(b);
            }
        }
        out
    }

    fn subst(&mut self, m: &Macro, args: &[Vec<Token>], depth: u32) -> Vec<Token> {
        let params: &[Rc<str>] = m.params.as_deref().unwrap_or(&[]);
        let param_index = |t: &Token| t.ident().and_then(|id| params.iter().position(|p| p == id));
        let mut res: Vec<Token> = Vec::new();
        let body = &m.body;
        let mut i = 0;
        let mut paste_next = false;
        // Whether the last item pushed was an empty argument (a placemarker).
        let mut last_empty = false;
        while i < body.len() {
            let t = &body[i];
            if t.is("##") {
                paste_next = true;
                i += 1;
                continue;
            }
            let mut item: Vec<Token>;
            if t.is("#") && m.params.is_some() {
                match body.get(i + 1).and_then(param_index) {
                    Some(p) => {
                        item = vec![stringify(&args[p], t)];
                        i += 2;
                    }
                    None => {
                        self.diags
                            .error(t.pos, "`#` is not followed by a macro parameter");
                        i += 1;
                        continue;
                    }
                }
            } else if let Some(p) = param_index(t) {
                let raw = paste_next || body.get(i + 1).is_some_and(|n| n.is("##"));
                item = if raw {
                    args[p].clone()
                } else {
                    // Pre-expanding an argument is work proportional to its length:
                    // charge it, so that deeply nested calls (`F(F(F(…)))`) stay bounded.
                    if !self.bump_produced(args[p].len(), t.pos) {
                        return res;
                    }
                    self.expand(args[p].clone(), depth + 1)
                };
                i += 1;
            } else {
                item = vec![t.clone()];
                i += 1;
            }
            let empty = item.is_empty();
            if paste_next
                && !last_empty
                && !item.is_empty()
                && let Some(lhs) = res.pop()
            {
                {
                    let rhs = item.remove(0);
                    let text = format!("{}{}", lhs.spell(), rhs.spell());
                    let mut scratch = Diags::default();
                    let mut lexed = lex(&text, lhs.pos.file, &mut scratch);
                    if lexed.len() == 1 && !scratch.has_errors() {
                        let mut nt = lhs.clone();
                        nt.tok = lexed.remove(0).tok;
                        res.push(nt);
                    } else {
                        self.diags.error(
                            lhs.pos,
                            format!(
                                "pasting `{}` and `{}` does not give a valid token",
                                lhs.spell(),
                                rhs.spell()
                            ),
                        );
                        res.push(lhs);
                    }
                }
            }
            last_empty = empty && (paste_next || body.get(i).is_some_and(|n| n.is("##")));
            res.extend(item);
            paste_next = false;
        }
        res
    }
}

fn stringify(arg: &[Token], at: &Token) -> Token {
    let mut s = String::from("\"");
    for (k, t) in arg.iter().enumerate() {
        if k > 0 && t.space {
            s.push(' ');
        }
        let sp = t.spell();
        if matches!(t.tok, Tok::Str(_) | Tok::Char(_)) {
            for c in sp.chars() {
                if c == '"' || c == '\\' {
                    s.push('\\');
                }
                s.push(c);
            }
        } else {
            s.push_str(&sp);
        }
    }
    s.push('"');
    Token {
        tok: Tok::Str(s.into()),
        pos: at.pos,
        bol: false,
        space: at.space,
        hide: None,
    }
}
