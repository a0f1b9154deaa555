//! Lexer: source text → preprocessing tokens, with line splicing and both comment styles.
//!
//! Numbers, character and string literals keep their spelling (pp-numbers); the
//! parser decodes them. Every token records whether it starts a line (`bol`) and
//! whether white space precedes it (`space`), which the preprocessor needs.

use super::source::{Diags, Pos};
use std::rc::Rc;

/// Kind of a preprocessing token.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Tok {
    /// Identifier or keyword.
    Ident(Rc<str>),
    /// pp-number spelling.
    Num(Rc<str>),
    /// Character literal spelling including quotes.
    Char(Rc<str>),
    /// String literal spelling including quotes.
    Str(Rc<str>),
    /// Punctuator.
    Punct(&'static str),
}

/// A token with position and spacing flags.
#[derive(Debug, Clone)]
pub struct Token {
    /// The kind and spelling.
    pub tok: Tok,
    /// Where it is (for macro expansions: the invocation site).
    pub pos: Pos,
    /// First token on a source line.
    pub bol: bool,
    /// Preceded by white space.
    pub space: bool,
    /// Macros that must not expand this token again (preprocessor hide set).
    pub hide: Option<Rc<Vec<Rc<str>>>>,
}

impl Token {
    /// Whether this is the punctuator `p`.
    pub fn is(&self, p: &str) -> bool {
        matches!(&self.tok, Tok::Punct(q) if *q == p)
    }
    /// The identifier name, if an identifier.
    pub fn ident(&self) -> Option<&Rc<str>> {
        match &self.tok {
            Tok::Ident(s) => Some(s),
            _ => None,
        }
    }
    /// Source spelling of the token.
    pub fn spell(&self) -> String {
        match &self.tok {
            Tok::Ident(s) | Tok::Num(s) | Tok::Char(s) | Tok::Str(s) => s.to_string(),
            Tok::Punct(p) => (*p).to_string(),
        }
    }
}

const PUNCTS: &[&str] = &[
    "...", "<<=", ">>=", "->", "++", "--", "<<", ">>", "<=", ">=", "==", "!=", "&&", "||", "+=",
    "-=", "*=", "/=", "%=", "&=", "^=", "|=", "##", "[", "]", "(", ")", "{", "}", ".", "&", "*",
    "+", "-", "~", "!", "/", "%", "<", ">", "^", "|", "?", ":", ";", "=", ",", "#",
];

struct Lexer<'a> {
    src: &'a [u8],
    i: usize,
    line: u32,
    col: u32,
    file: u32,
}

impl Lexer<'_> {
    fn skip_splices(&mut self) {
        loop {
            if self.src.get(self.i) == Some(&b'\\') {
                if self.src.get(self.i + 1) == Some(&b'\n') {
                    self.i += 2;
                } else if self.src.get(self.i + 1) == Some(&b'\r')
                    && self.src.get(self.i + 2) == Some(&b'\n')
                {
                    self.i += 3;
                } else {
                    return;
                }
                self.line += 1;
                self.col = 1;
            } else {
                return;
            }
        }
    }
    fn cur(&mut self) -> Option<u8> {
        self.skip_splices();
        self.src.get(self.i).copied()
    }
    /// Looks `n` characters ahead (splice-aware) without consuming.
    fn peek(&self, n: usize) -> Option<u8> {
        let mut j = self.i;
        let mut k = 0;
        loop {
            while self.src.get(j) == Some(&b'\\')
                && (self.src.get(j + 1) == Some(&b'\n')
                    || (self.src.get(j + 1) == Some(&b'\r') && self.src.get(j + 2) == Some(&b'\n')))
            {
                j += if self.src.get(j + 1) == Some(&b'\n') {
                    2
                } else {
                    3
                };
            }
            if k == n {
                return self.src.get(j).copied();
            }
            j += 1;
            k += 1;
        }
    }
    fn bump(&mut self) -> Option<u8> {
        let c = self.cur()?;
        self.i += 1;
        if c == b'\n' {
            self.line += 1;
            self.col = 1;
        } else {
            self.col += 1;
        }
        Some(c)
    }
    fn pos(&self) -> Pos {
        Pos {
            file: self.file,
            line: self.line,
            col: self.col,
        }
    }
}

fn is_ident_start(c: u8) -> bool {
    c.is_ascii_alphabetic() || c == b'_'
}
fn is_ident_char(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_'
}

/// Lexes a whole file into preprocessing tokens.
pub fn lex(text: &str, file: u32, diags: &mut Diags) -> Vec<Token> {
    lex_dialect(text, file, diags, false)
}

/// [`lex`], in strict C89 (`c89`) reporting each `//` comment as C99.
pub fn lex_dialect(text: &str, file: u32, diags: &mut Diags, c89: bool) -> Vec<Token> {
    let mut lx = Lexer {
        src: text.as_bytes(),
        i: 0,
        line: 1,
        col: 1,
        file,
    };
    let mut out = Vec::new();
    let mut bol = true;
    let mut space = false;
    while let Some(c) = lx.cur() {
        if c == b'\n' {
            lx.bump();
            bol = true;
            space = false;
            continue;
        }
        if c == b' ' || c == b'\t' || c == b'\r' || c == 0x0b || c == 0x0c {
            lx.bump();
            space = true;
            continue;
        }
        if c == b'/' && lx.peek(1) == Some(b'/') {
            if c89 {
                diags.error(lx.pos(), "a `//` comment is C99: `--std c89` refuses it");
            }
            while let Some(c) = lx.cur() {
                if c == b'\n' {
                    break;
                }
                lx.bump();
            }
            space = true;
            continue;
        }
        if c == b'/' && lx.peek(1) == Some(b'*') {
            let start = lx.pos();
            lx.bump();
            lx.bump();
            let mut closed = false;
            while let Some(c) = lx.bump() {
                if c == b'*' && lx.cur() == Some(b'/') {
                    lx.bump();
                    closed = true;
                    break;
                }
            }
            if !closed {
                diags.error(start, "unterminated comment");
            }
            space = true;
            continue;
        }
        let pos = lx.pos();
        let tok = if is_ident_start(c) {
            let mut s = String::new();
            while let Some(c) = lx.cur() {
                if !is_ident_char(c) {
                    break;
                }
                s.push(c as char);
                lx.bump();
            }
            if (s == "L" || s == "u8" || s == "u" || s == "U")
                && matches!(lx.cur(), Some(b'"') | Some(b'\''))
            {
                // Wide/unicode prefixes: treated as plain literals.
                let q = lx.cur().unwrap_or(b'"');
                match lex_quoted(&mut lx, q, pos, diags) {
                    Some(t) => t,
                    None => continue,
                }
            } else {
                Tok::Ident(s.into())
            }
        } else if c.is_ascii_digit()
            || (c == b'.' && lx.peek(1).is_some_and(|d| d.is_ascii_digit()))
        {
            let mut s = String::new();
            while let Some(c) = lx.cur() {
                if (c == b'+' || c == b'-')
                    && matches!(s.as_bytes().last(), Some(b'e' | b'E' | b'p' | b'P'))
                {
                    // exponent sign (not for hex digits 'e' in 0x1e+1, which C also lexes this way)
                } else if !(is_ident_char(c) || c == b'.') {
                    break;
                }
                s.push(c as char);
                lx.bump();
            }
            Tok::Num(s.into())
        } else if c == b'"' || c == b'\'' {
            match lex_quoted(&mut lx, c, pos, diags) {
                Some(t) => t,
                // Unterminated: reported, and (as in gcc) no token is produced.
                None => continue,
            }
        } else {
            let mut found = None;
            for p in PUNCTS {
                let pb = p.as_bytes();
                if (0..pb.len()).all(|k| lx.peek(k) == Some(pb[k])) {
                    found = Some(*p);
                    break;
                }
            }
            match found {
                Some(p) => {
                    for _ in 0..p.len() {
                        lx.bump();
                    }
                    Tok::Punct(p)
                }
                None => {
                    lx.bump();
                    diags.error(
                        pos,
                        format!("unexpected character `{}`", (c as char).escape_default()),
                    );
                    continue;
                }
            }
        };
        out.push(Token {
            tok,
            pos,
            bol,
            space,
            hide: None,
        });
        bol = false;
        space = false;
    }
    out
}

fn lex_quoted(lx: &mut Lexer<'_>, q: u8, pos: Pos, diags: &mut Diags) -> Option<Tok> {
    let mut s = String::new();
    s.push(q as char);
    lx.bump();
    let mut closed = false;
    while let Some(c) = lx.cur() {
        if c == b'\n' {
            break;
        }
        lx.bump();
        if c == b'\\' {
            s.push('\\');
            if let Some(d) = lx.cur()
                && d != b'\n'
            {
                lx.bump();
                s.push(d as char);
            }
            continue;
        }
        s.push(c as char);
        if c == q {
            closed = true;
            break;
        }
    }
    if !closed {
        diags.error(
            pos,
            if q == b'"' {
                "unterminated string literal"
            } else {
                "unterminated character literal"
            },
        );
        return None;
    }
    Some(if q == b'"' {
        Tok::Str(s.into())
    } else {
        Tok::Char(s.into())
    })
}

/// Decodes the escapes of a quoted literal's body (without quotes) into bytes.
pub fn unescape(body: &str) -> Result<Vec<u8>, String> {
    let b = body.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        i += 1;
        if c != b'\\' {
            out.push(c);
            continue;
        }
        let Some(&e) = b.get(i) else {
            return Err("bad escape at end of literal".into());
        };
        i += 1;
        let v = match e {
            b'n' => b'\n',
            b't' => b'\t',
            b'r' => b'\r',
            b'0'..=b'7' => {
                let mut v: u32 = u32::from(e - b'0');
                let mut n = 1;
                while n < 3 && i < b.len() && (b'0'..=b'7').contains(&b[i]) {
                    v = v * 8 + u32::from(b[i] - b'0');
                    i += 1;
                    n += 1;
                }
                (v & 0xff) as u8
            }
            b'x' => {
                let mut v: u32 = 0;
                let mut n = 0;
                while i < b.len() && b[i].is_ascii_hexdigit() {
                    v = v
                        .wrapping_mul(16)
                        .wrapping_add(char::from(b[i]).to_digit(16).unwrap_or(0));
                    i += 1;
                    n += 1;
                }
                if n == 0 {
                    return Err("\\x used with no following hex digits".into());
                }
                (v & 0xff) as u8
            }
            b'a' => 7,
            b'b' => 8,
            b'f' => 12,
            b'v' => 11,
            b'\\' => b'\\',
            b'\'' => b'\'',
            b'"' => b'"',
            b'?' => b'?',
            other => return Err(format!("unknown escape sequence `\\{}`", other as char)),
        };
        out.push(v);
    }
    Ok(out)
}
