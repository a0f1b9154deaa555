//! Evaluator of `#if` constant expressions (after `defined` and macro expansion).
//!
//! Arithmetic is done in `intmax_t`/`uintmax_t` (64 bit) with the usual
//! arithmetic conversions: a value is unsigned when it has a `u` suffix, does
//! not fit `i64`, or comes from an operation with an unsigned operand.
//! Identifiers left after expansion are 0 (except `true` = 1), as in C.
//! Operands that are not evaluated (`0 && x`, `1 || x`, the other arm of
//! `?:`) may divide by zero. A comma operator is accepted inside parentheses.

use super::lexer::{Tok, Token};
use super::source::Pos;

/// A value and whether it is unsigned.
type V = (i64, bool);
type R = Result<V, (Option<Pos>, String)>;

struct P<'a> {
    t: &'a [Token],
    i: usize,
    depth: u32,
    /// > 0 while parsing an operand that is not evaluated.
    skip: u32,
}

/// Evaluates an `#if` expression.
pub fn eval(toks: &[Token]) -> Result<i64, (Option<Pos>, String)> {
    let mut p = P {
        t: toks,
        i: 0,
        depth: 0,
        skip: 0,
    };
    if toks.is_empty() {
        return Err((None, "#if with no expression".into()));
    }
    let (v, _) = p.cond()?;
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
    fn enter(&mut self) -> Result<(), (Option<Pos>, String)> {
        self.depth += 1;
        if self.depth > 200 {
            return self.err("#if expression nested too deeply");
        }
        Ok(())
    }
    /// Parses an operand, not evaluating it when `eval` is false.
    fn operand(&mut self, eval: bool, f: impl FnOnce(&mut Self) -> R) -> R {
        if !eval {
            self.skip += 1;
        }
        let r = f(self);
        if !eval {
            self.skip -= 1;
        }
        r
    }
    fn cond(&mut self) -> R {
        self.enter()?;
        let c = self.binary(0)?;
        let r = if self.eat("?") {
            let a = self.operand(c.0 != 0, |p| p.cond())?;
            if !self.eat(":") {
                return self.err("expected `:` in #if expression");
            }
            let b = self.operand(c.0 == 0, |p| p.cond())?;
            let v = if c.0 != 0 { a.0 } else { b.0 };
            (v, a.1 || b.1)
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
            let eval = match op {
                "||" => l.0 == 0,
                "&&" => l.0 != 0,
                _ => true,
            };
            let r = self.operand(eval, |p| p.binary(prec))?;
            let uns = l.1 || r.1;
            let (a, b) = (l.0, r.0);
            let (ua, ub) = (a as u64, b as u64);
            let flag = |c: bool| (i64::from(c), false);
            l = match op {
                "||" => flag(a != 0 || b != 0),
                "&&" => flag(a != 0 && b != 0),
                "|" => (a | b, uns),
                "^" => (a ^ b, uns),
                "&" => (a & b, uns),
                "==" => flag(a == b),
                "!=" => flag(a != b),
                "<" => flag(if uns { ua < ub } else { a < b }),
                ">" => flag(if uns { ua > ub } else { a > b }),
                "<=" => flag(if uns { ua <= ub } else { a <= b }),
                ">=" => flag(if uns { ua >= ub } else { a >= b }),
                "<<" => (a.wrapping_shl(b as u32), l.1),
                ">>" if l.1 => (ua.wrapping_shr(b as u32) as i64, true),
                ">>" => (a.wrapping_shr(b as u32), false),
                "+" => (a.wrapping_add(b), uns),
                "-" => (a.wrapping_sub(b), uns),
                "*" => (a.wrapping_mul(b), uns),
                "/" | "%" => {
                    if b == 0 {
                        if self.skip > 0 {
                            (0, uns)
                        } else {
                            return self.err("division by zero in #if");
                        }
                    } else if uns {
                        let v = if op == "/" { ua / ub } else { ua % ub };
                        (v as i64, true)
                    } else if op == "/" {
                        (a.wrapping_div(b), false)
                    } else {
                        (a.wrapping_rem(b), false)
                    }
                }
                _ => l,
            };
        }
        Ok(l)
    }
    fn unary(&mut self) -> R {
        self.enter()?;
        let r = self.unary_inner();
        self.depth -= 1;
        r
    }
    fn unary_inner(&mut self) -> R {
        if self.eat("-") {
            let (v, u) = self.unary()?;
            return Ok((v.wrapping_neg(), u));
        }
        if self.eat("+") {
            return self.unary();
        }
        if self.eat("!") {
            return Ok((i64::from(self.unary()?.0 == 0), false));
        }
        if self.eat("~") {
            let (v, u) = self.unary()?;
            return Ok((!v, u));
        }
        if self.eat("(") {
            let mut v = self.cond()?;
            while self.eat(",") {
                v = self.cond()?;
            }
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
                Some((v, (uns, _, _))) => Ok((v as i64, uns || v > i64::MAX as u64)),
                None => Err((Some(t.pos), format!("invalid integer `{s}` in #if"))),
            },
            Tok::Char(s) => Ok((crate::front::parser::char_value(s).unwrap_or(0), false)),
            Tok::Ident(s) => Ok((i64::from(&**s == "true"), false)),
            _ => Err((
                Some(t.pos),
                format!("unexpected `{}` in #if expression", t.spell()),
            )),
        }
    }
}
