//! Typed decoding of ALI arguments, driven by the signature table ([`ALI_FUNCTIONS`]): before any
//! ALI body runs, its arguments are checked against the function's declared parameters — their
//! number and each one's type — and a call that does not match is refused with an [`AliArgError`]
//! naming the function and the parameter. The bodies then read them by name through [`AliArgs`]
//! (or by position, which the check makes safe).
//!
//! Psaltria converts a call's arguments to the import's declared types when it binds a program to
//! the table, so a mismatch here means a host or binding fault, never a guest's choice; it is still
//! an error, not a panic.

use psaltria::{ValType, Value};

use crate::ali_table::{ALI_FUNCTIONS, AliFn, AliSignature};

/// Why the arguments of an ALI call do not match its signature.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AliArgError {
    #[error("{function} takes {expected} argument(s), got {got}")]
    Arity {
        function: &'static str,
        expected: usize,
        got: usize,
    },
    #[error("{function}: argument `{param}` must be {expected:?}, got {got:?}")]
    Type {
        function: &'static str,
        param: &'static str,
        expected: ValType,
        got: Value,
    },
    #[error("ALI function {0:?} has no signature in the table")]
    Unknown(AliFn),
}

/// The arguments of one ALI call, checked against its signature.
#[derive(Debug, Clone, Copy)]
pub struct AliArgs<'a> {
    signature: &'static AliSignature,
    values: &'a [Value],
}

/// Whether `v` has type `t`.
fn has_type(v: &Value, t: ValType) -> bool {
    matches!(
        (v, t),
        (Value::I32(_), ValType::I32)
            | (Value::U32(_), ValType::U32)
            | (Value::I64(_), ValType::I64)
            | (Value::U64(_), ValType::U64)
            | (Value::F32(_), ValType::F32)
            | (Value::F64(_), ValType::F64)
    )
}

impl<'a> AliArgs<'a> {
    /// Checks `values` against `function`'s signature.
    pub fn decode(function: AliFn, values: &'a [Value]) -> Result<AliArgs<'a>, AliArgError> {
        let signature = ALI_FUNCTIONS
            .iter()
            .find(|s| s.function == function)
            .ok_or(AliArgError::Unknown(function))?;
        Self::check(signature, values)
    }

    /// Checks `values` against `signature` (already looked up).
    pub fn check(
        signature: &'static AliSignature,
        values: &'a [Value],
    ) -> Result<AliArgs<'a>, AliArgError> {
        if values.len() != signature.params.len() {
            return Err(AliArgError::Arity {
                function: signature.name,
                expected: signature.params.len(),
                got: values.len(),
            });
        }
        for (v, &(t, param)) in values.iter().zip(signature.params) {
            if !has_type(v, t) {
                return Err(AliArgError::Type {
                    function: signature.name,
                    param,
                    expected: t,
                    got: *v,
                });
            }
        }
        Ok(AliArgs { signature, values })
    }

    /// The function's name.
    pub fn name(&self) -> &'static str {
        self.signature.name
    }

    fn at(&self, param: &str) -> &Value {
        let i = self
            .signature
            .params
            .iter()
            .position(|(_, n)| *n == param)
            .unwrap_or(usize::MAX);
        self.values.get(i).unwrap_or(&Value::Void)
    }

    /// Parameter `param` as an `f64` (an `f32` or `f64` parameter).
    pub fn f64(&self, param: &str) -> f64 {
        self.at(param).as_f64()
    }

    /// Parameter `param` as a `u32` (an integer parameter).
    pub fn u32(&self, param: &str) -> u32 {
        self.at(param).as_i64() as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calls_are_checked_against_their_signatures() {
        let ok = [Value::U32(3), Value::U32(7), Value::F64(2.5)];
        let a = AliArgs::decode(AliFn::SendMessage, &ok).expect("matches");
        assert_eq!(
            (a.u32("instance"), a.u32("kind"), a.f64("value")),
            (3, 7, 2.5)
        );
        assert_eq!(
            AliArgs::decode(AliFn::SendMessage, &ok[..2])
                .expect_err("refused")
                .to_string(),
            "ALI_SendMessage takes 3 argument(s), got 2"
        );
        let wrong = [Value::U32(3), Value::F32(1.0), Value::F64(2.5)];
        assert_eq!(
            AliArgs::decode(AliFn::SendMessage, &wrong)
                .expect_err("refused")
                .to_string(),
            "ALI_SendMessage: argument `kind` must be U32, got F32(1.0)"
        );
        // Every function of the table decodes a call of its own declared types.
        for s in ALI_FUNCTIONS {
            let values: Vec<Value> = s
                .params
                .iter()
                .map(|(t, _)| match t {
                    ValType::I32 => Value::I32(0),
                    ValType::U32 => Value::U32(0),
                    ValType::I64 => Value::I64(0),
                    ValType::U64 => Value::U64(0),
                    ValType::F32 => Value::F32(0.0),
                    _ => Value::F64(0.0),
                })
                .collect();
            assert!(AliArgs::decode(s.function, &values).is_ok(), "{}", s.name);
        }
    }
}
