//! [`ValType`] and [`Value`]: the scalar values that cross the host boundary.

use std::fmt;

/// Type of a value crossing the host boundary.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ValType {
    /// No value (function returning `void`).
    Void,
    /// `int`, `char`, `short`, `bool`, enums (sign-extended to 32 bits).
    I32,
    /// `unsigned int`, `unsigned char`, `unsigned short`.
    U32,
    /// `long`, `long long`.
    I64,
    /// `unsigned long`, `unsigned long long`, pointers (addresses in instance memory).
    U64,
    /// `float`.
    F32,
    /// `double`.
    F64,
}

impl fmt::Display for ValType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            ValType::Void => "void",
            ValType::I32 => "i32",
            ValType::U32 => "u32",
            ValType::I64 => "i64",
            ValType::U64 => "u64",
            ValType::F32 => "f32",
            ValType::F64 => "f64",
        };
        f.write_str(s)
    }
}

/// A scalar value crossing the host boundary.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Value {
    /// No value.
    Void,
    /// A signed 32-bit integer.
    I32(i32),
    /// An unsigned 32-bit integer.
    U32(u32),
    /// A signed 64-bit integer.
    I64(i64),
    /// An unsigned 64-bit integer.
    U64(u64),
    /// A single-precision float.
    F32(f32),
    /// A double-precision float.
    F64(f64),
}

impl Value {
    /// The value as a double (C conversion rules; `Void` is 0).
    pub fn as_f64(&self) -> f64 {
        match *self {
            Value::Void => 0.0,
            Value::I32(v) => f64::from(v),
            Value::U32(v) => f64::from(v),
            Value::I64(v) => v as f64,
            Value::U64(v) => v as f64,
            Value::F32(v) => f64::from(v),
            Value::F64(v) => v,
        }
    }

    /// The value as a 64-bit signed integer (floats truncate toward zero, saturating).
    pub fn as_i64(&self) -> i64 {
        match *self {
            Value::Void => 0,
            Value::I32(v) => i64::from(v),
            Value::U32(v) => i64::from(v),
            Value::I64(v) => v,
            Value::U64(v) => v as i64,
            Value::F32(v) => v as i64,
            Value::F64(v) => v as i64,
        }
    }

    /// The value's type.
    pub fn val_type(&self) -> ValType {
        match self {
            Value::Void => ValType::Void,
            Value::I32(_) => ValType::I32,
            Value::U32(_) => ValType::U32,
            Value::I64(_) => ValType::I64,
            Value::U64(_) => ValType::U64,
            Value::F32(_) => ValType::F32,
            Value::F64(_) => ValType::F64,
        }
    }

    /// Converts to `ty` following C's conversion rules (wrap for integers).
    pub fn convert(&self, ty: ValType) -> Value {
        let is_float = matches!(self, Value::F32(_) | Value::F64(_));
        let bits = match *self {
            Value::Void => 0u64,
            Value::I32(v) => v as i64 as u64,
            Value::U32(v) => u64::from(v),
            Value::I64(v) => v as u64,
            Value::U64(v) => v,
            Value::F32(_) | Value::F64(_) => 0,
        };
        let f = self.as_f64();
        match ty {
            ValType::Void => Value::Void,
            ValType::I32 => Value::I32(if is_float { f as i32 } else { bits as i32 }),
            ValType::U32 => Value::U32(if is_float { f as u32 } else { bits as u32 }),
            ValType::I64 => Value::I64(if is_float { f as i64 } else { bits as i64 }),
            ValType::U64 => Value::U64(if is_float { f as u64 } else { bits }),
            ValType::F32 => Value::F32(match *self {
                Value::F32(v) => v,
                Value::U64(v) => v as f32,
                Value::I64(v) => v as f32,
                _ => f as f32,
            }),
            ValType::F64 => Value::F64(match *self {
                Value::U64(v) => v as f64,
                Value::I64(v) => v as f64,
                _ => f,
            }),
        }
    }
}

impl fmt::Display for Value {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Value::Void => f.write_str("void"),
            Value::I32(v) => write!(f, "{v}"),
            Value::U32(v) => write!(f, "{v}"),
            Value::I64(v) => write!(f, "{v}"),
            Value::U64(v) => write!(f, "{v}"),
            Value::F32(v) => write!(f, "{v}"),
            Value::F64(v) => write!(f, "{v}"),
        }
    }
}
