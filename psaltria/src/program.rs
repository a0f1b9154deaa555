//! [`Program`]: the immutable result of compilation (code, data image,
//! function table, imports), shareable between instances and threads.

use crate::front::types::Type;
use crate::value::{ValType, Value};
use crate::vm::ir::Instr;
use std::collections::HashMap;

/// A host function the program needs: a prototype that was declared but never defined.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Import {
    /// Function name as declared.
    pub name: String,
    /// Parameter types (after C conversions; pointers are `U64` addresses).
    pub params: Vec<ValType>,
    /// Return type.
    pub ret: ValType,
}

/// Exact C scalar type of a value crossing the host boundary.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum Scalar {
    Void,
    Bool,
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    I64,
    U64,
    F32,
    F64,
    Ptr,
}

impl Scalar {
    /// From a C type (aggregates are not allowed across the boundary).
    pub fn of(t: &Type) -> Option<Scalar> {
        Some(match t {
            Type::Void => Scalar::Void,
            Type::Bool => Scalar::Bool,
            Type::I8 => Scalar::I8,
            Type::U8 => Scalar::U8,
            Type::I16 => Scalar::I16,
            Type::U16 => Scalar::U16,
            Type::I32 => Scalar::I32,
            Type::U32 => Scalar::U32,
            Type::I64 => Scalar::I64,
            Type::U64 => Scalar::U64,
            Type::F32 => Scalar::F32,
            Type::F64 => Scalar::F64,
            Type::Ptr(_) => Scalar::Ptr,
            _ => return None,
        })
    }
    /// The boundary type.
    pub fn val_type(self) -> ValType {
        match self {
            Scalar::Void => ValType::Void,
            Scalar::Bool | Scalar::I8 | Scalar::I16 | Scalar::I32 => ValType::I32,
            Scalar::U8 | Scalar::U16 | Scalar::U32 => ValType::U32,
            Scalar::I64 => ValType::I64,
            Scalar::U64 | Scalar::Ptr => ValType::U64,
            Scalar::F32 => ValType::F32,
            Scalar::F64 => ValType::F64,
        }
    }
    /// Register bits of a value converted to this type.
    #[inline]
    pub fn encode(self, v: &Value) -> u64 {
        // A value of this very type, as a host usually returns: its bits (read in place: a copy
        // of the whole value the host has just written in parts stalls store forwarding).
        match *v {
            Value::I32(x) if self == Scalar::I32 => return u64::from(x as u32),
            Value::U32(x) if self == Scalar::U32 => return u64::from(x),
            Value::I64(x) if self == Scalar::I64 => return x as u64,
            Value::U64(x) if matches!(self, Scalar::U64 | Scalar::Ptr) => return x,
            Value::F64(x) if self == Scalar::F64 => return x.to_bits(),
            Value::F32(x) if self == Scalar::F32 => return u64::from(x.to_bits()),
            _ if self == Scalar::Void => return 0,
            _ => {}
        }
        self.encode_converted(v)
    }

    /// [`Scalar::encode`] of a value of another type: converted as C converts.
    #[inline(never)]
    fn encode_converted(self, v: &Value) -> u64 {
        let c = v.convert(self.val_type());
        match (self, c) {
            (Scalar::Bool, _) => u64::from(v.as_f64() != 0.0 || v.as_i64() != 0),
            (Scalar::I8, Value::I32(x)) => u64::from(x as i8 as i32 as u32),
            (Scalar::U8, Value::U32(x)) => u64::from(x as u8),
            (Scalar::I16, Value::I32(x)) => u64::from(x as i16 as i32 as u32),
            (Scalar::U16, Value::U32(x)) => u64::from(x as u16),
            (_, Value::I32(x)) => u64::from(x as u32),
            (_, Value::U32(x)) => u64::from(x),
            (_, Value::I64(x)) => x as u64,
            (_, Value::U64(x)) => x,
            (_, Value::F32(x)) => u64::from(x.to_bits()),
            (_, Value::F64(x)) => x.to_bits(),
            (_, Value::Void) => 0,
        }
    }
    /// Value from register bits.
    pub fn decode(self, b: u64) -> Value {
        match self {
            Scalar::Void => Value::Void,
            Scalar::Bool | Scalar::I8 | Scalar::I16 | Scalar::I32 => Value::I32(b as u32 as i32),
            Scalar::U8 | Scalar::U16 | Scalar::U32 => Value::U32(b as u32),
            Scalar::I64 => Value::I64(b as i64),
            Scalar::U64 | Scalar::Ptr => Value::U64(b),
            Scalar::F32 => Value::F32(f32::from_bits(b as u32)),
            Scalar::F64 => Value::F64(f64::from_bits(b)),
        }
    }
}

/// A compiled function.
#[derive(Debug, Clone)]
pub(crate) struct FuncInfo {
    pub name: String,
    pub entry: u32,
    pub nregs: u32,
    pub frame_size: u32,
    pub params: Vec<Scalar>,
    pub ret: Scalar,
}

/// Source position of an instruction.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct IPos {
    pub file: u32,
    pub line: u32,
    pub col: u32,
}

/// A compiled Carmina C program. Cheap to share (`Arc<Program>`), `Send + Sync`.
#[derive(Debug, Clone)]
pub struct Program {
    pub(crate) code: Vec<Instr>,
    pub(crate) pos: Vec<IPos>,
    pub(crate) files: Vec<String>,
    pub(crate) funcs: Vec<FuncInfo>,
    pub(crate) by_name: HashMap<String, u32>,
    pub(crate) imports: Vec<Import>,
    pub(crate) import_sigs: Vec<(Vec<Scalar>, Scalar)>,
    pub(crate) consts: Vec<u64>,
    /// Per instruction: the fuel charged when control enters it as a block leader.
    pub(crate) fuel: Vec<u32>,
    pub(crate) data: Vec<u8>,
    pub(crate) init_func: Option<u32>,
    /// Native code of the compiling tier, made on first use.
    pub(crate) jit: crate::jit::JitCache,
}

impl Program {
    /// Host functions the program calls, in import-index order.
    pub fn imports(&self) -> &[Import] {
        &self.imports
    }
    /// Whether the program defines function `name`.
    pub fn has_function(&self, name: &str) -> bool {
        self.by_name.contains_key(name)
    }
    /// Names of all defined functions.
    pub fn functions(&self) -> impl Iterator<Item = &str> {
        self.funcs
            .iter()
            .filter(|f| !f.name.starts_with('<'))
            .map(|f| f.name.as_str())
    }
    /// Parameter and return types of a defined function.
    pub fn signature(&self, name: &str) -> Option<(Vec<ValType>, ValType)> {
        let f = self.funcs.get(*self.by_name.get(name)? as usize)?;
        Some((
            f.params.iter().map(|p| p.val_type()).collect(),
            f.ret.val_type(),
        ))
    }
    /// Size of the initial data segment (null guard + globals + string literals).
    pub fn data_size(&self) -> usize {
        self.data.len()
    }
    /// Number of IR instructions (for diagnostics and tests).
    pub fn code_len(&self) -> usize {
        self.code.len()
    }
    /// A listing of the register IR, function by function: `pc  fuel  instruction  line:col`
    /// (fuel is what entering that instruction as a block leader charges). For compiler work
    /// and `ultraport carmina ir`; the format is not stable.
    pub fn disassemble(&self) -> String {
        use std::fmt::Write;
        let mut out = String::new();
        for (k, f) in self.funcs.iter().enumerate() {
            let end = self
                .funcs
                .get(k + 1)
                .map_or(self.code.len(), |g| g.entry as usize);
            let _ = writeln!(
                out,
                "{}: regs {} frame {} bytes",
                f.name, f.nregs, f.frame_size
            );
            for pc in f.entry as usize..end {
                let fuel = self.fuel.get(pc).copied().unwrap_or(0);
                let pos = self.pos.get(pc).copied().unwrap_or_default();
                let fuel = if fuel > 0 {
                    fuel.to_string()
                } else {
                    String::new()
                };
                let ins = self
                    .code
                    .get(pc)
                    .map(|i| format!("{i:?}"))
                    .unwrap_or_default();
                let _ = writeln!(out, "{pc:6} {fuel:>4}  {ins:<40} {}:{}", pos.line, pos.col);
            }
        }
        out
    }
}
