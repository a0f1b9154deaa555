//! Evaluator of `#if` constant expressions (after `defined` and macro expansion).
//!
//! Arithmetic is done in `i64`; identifiers left after expansion are 0
//! (except `true` = 1), as in C.

use super::lexer::{Tok, Token};
use super::source::Pos;

type R = Result<i64, (Option<Pos>, String)>;

struct P<'a> {
    t: &'a [Token],
    i: usize,
    depth: u32,
}

/// Evaluates an `#if` expression.
pub fn eval(toks: &[Token]) -> R {
    let mut p = P {
        t: toks,
        i: 0,
        depth: 0,
    };
    if toks.is_empty() {
        return Err((None, "#if with no expression".into()));
    }
    let v = p.cond()?;
    if let Some(t) = p.t.get(p.i) {
        return Err((
            Some(t.pos),
            format!("unexpected `{}` in #if expression", t.spell()),
        ));
    }
    Ok(v)
}

impl P<'_> {
    fn peek(&self, s: &str) -> bool {
        self.t.get(self.i).is_some_and(|t| t.is(s))
    }
    fn eat(&mut self, s: &str) -> bool {
        if self.peek(s) {
            self.i += 1;
            true
        } else {
            false
        }
    }
    fn err<T>(&self, m: &str) -> Result<T, (Option<Pos>, String)> {
        Err((
            self.t.get(self.i).or(self.t.last()).map(|t| t.pos),
            m.to_string(),
        ))
    }
    fn cond(&mut self) -> R {
        self.depth += 1;
        if self.depth > 200 {
            return self.err("#if expression nested too deeply");
        }
        let c = self.binary(0)?;
        let r = if self.eat("?") {
            let a = self.cond()?;
            if !self.eat(":") {
                return self.err("expected `:` in #if expression");
            }
            let b = self.cond()?;
            if c != 0 { a } else { b }
        } else {
            c
        };
        self.depth -= 1;
        Ok(r)
    }
    fn binary(&mut self, min: u8) -> R {
        let mut l = self.unary()?;
        while let Some(Tok::Punct(op)) = self.t.get(self.i).map(|t| &t.tok) {
            let prec = match *op {
                "||" => 1,
                "&&" => 2,
                "|" => 3,
                "^" => 4,
                "&" => 5,
                "==" | "!=" => 6,
                "<" | ">" | "<=" | ">=" => 7,
                "<<" | ">>" => 8,
                "+" | "-" => 9,
                "*" | "/" | "%" => 10,
                _ => break,
            };
            if prec <= min {
                break;
            }
            let op = *op;
            self.i += 1;
            let r = self.binary(prec)?;
            l = match op {
                "||" => i64::from(l != 0 || r != 0),
                "&&" => i64::from(l != 0 && r != 0),
                "|" => l | r,
                "^" => l ^ r,
                "&" => l & r,
                "==" => i64::from(l == r),
                "!=" => i64::from(l != r),
                "<" => i64::from(l < r),
                ">" => i64::from(l > r),
                "<=" => i64::from(l <= r),
                ">=" => i64::from(l >= r),
                "<<" => l.wrapping_shl(r as u32),
                ">>" => l.wrapping_shr(r as u32),
                "+" => l.wrapping_add(r),
                "-" => l.wrapping_sub(r),
                "*" => l.wrapping_mul(r),
                "/" | "%" => {
                    if r == 0 {
                        return self.err("division by zero in #if");
                    }
                    if op == "/" {
                        l.wrapping_div(r)
                    } else {
                        l.wrapping_rem(r)
                    }
                }
                _ => l,
            };
        }
        Ok(l)
    }
    fn unary(&mut self) -> R {
        if self.eat("-") {
            return Ok(self.unary()?.wrapping_neg());
        }
        if self.eat("+") {
            return self.unary();
        }
        if self.eat("!") {
            return Ok(i64::from(self.unary()? == 0));
        }
        if self.eat("~") {
            return Ok(!self.unary()?);
        }
        if self.eat("(") {
            let v = self.cond()?;
            if !self.eat(")") {
                return self.err("expected `)` in #if expression");
            }
            return Ok(v);
        }
        let Some(t) = self.t.get(self.i) else {
            return self.err("unexpected end of #if expression");
        };
        self.i += 1;
        match &t.tok {
            Tok::Num(s) => match crate::front::parser::parse_int_literal(s) {
                Some((v, _)) => Ok(v as i64),
                None => Err((Some(t.pos), format!("invalid integer `{s}` in #if"))),
            },
            Tok::Char(s) => Ok(crate::front::parser::char_value(s).unwrap_or(0)),
            Tok::Ident(s) => Ok(i64::from(&**s == "true")),
            _ => Err((
                Some(t.pos),
                format!("unexpected `{}` in #if expression", t.spell()),
            )),
        }
    }
}
