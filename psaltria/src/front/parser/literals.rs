//! Literal spellings: integer literals with suffixes, floating literals and
//! character constants.

use super::super::ast::ExprKind;
use super::super::lexer::unescape;
use super::super::types::Type;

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

pub(super) fn number(s: &str) -> Option<ExprKind> {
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
