//! Typed AST produced by the checker: every conversion is explicit (`Cast`),
//! arrays have decayed, globals are memory accesses at fixed addresses.

use super::source::Pos;
use super::types::{FuncSig, Type};
use std::rc::Rc;

/// Typed binary operators (operands already converted to a common type).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum TBin {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Shl,
    Shr,
    And,
    Or,
    Xor,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
}

impl TBin {
    /// Comparison operator (result `int`).
    pub fn is_cmp(self) -> bool {
        matches!(
            self,
            TBin::Eq | TBin::Ne | TBin::Lt | TBin::Le | TBin::Gt | TBin::Ge
        )
    }
}

/// Typed unary operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum TUn {
    Neg,
    BitNot,
    LNot,
}

/// A typed expression.
#[derive(Debug, Clone)]
pub struct TExpr {
    /// What it is.
    pub kind: TK,
    /// Its type (of the value, after conversions).
    pub ty: Type,
    /// Source position for traps.
    pub pos: Pos,
}

/// Typed expression kinds.
#[derive(Debug, Clone)]
#[allow(missing_docs)]
pub enum TK {
    /// Constant: integers as normalised 64-bit patterns, floats as f64 bits.
    Const(u64),
    /// Local variable (lvalue).
    Local(u32),
    /// Memory object at the address given by the pointer operand (lvalue).
    Deref(Box<TExpr>),
    /// Function designator/pointer.
    FuncRef(u32),
    /// Address of an lvalue.
    AddrOf(Box<TExpr>),
    Unary(TUn, Box<TExpr>),
    /// Operands have a common type (`a.ty`); comparisons yield `int`.
    Bin(TBin, Box<TExpr>, Box<TExpr>),
    /// pointer + index (i64) * scale
    PtrAdd(Box<TExpr>, Box<TExpr>, u32),
    /// (a - b) / scale, as `long`
    PtrDiff(Box<TExpr>, Box<TExpr>, u32),
    LogAnd(Box<TExpr>, Box<TExpr>),
    LogOr(Box<TExpr>, Box<TExpr>),
    Cond(Box<TExpr>, Box<TExpr>, Box<TExpr>),
    Comma(Box<TExpr>, Box<TExpr>),
    /// Store (rhs already converted to the lvalue type).
    Assign(Box<TExpr>, Box<TExpr>),
    /// `lv = (lv.ty)((opty)lv op rhs)`; rhs already has type `opty`.
    CompoundAssign {
        op: TBin,
        lv: Box<TExpr>,
        rhs: Box<TExpr>,
        opty: Type,
    },
    /// `++`/`--`: delta is ±1, or ±element size for pointers.
    IncDec {
        lv: Box<TExpr>,
        pre: bool,
        delta: i64,
    },
    /// Direct call of function `id`.
    Call(u32, Vec<TExpr>),
    /// Call through a function pointer.
    CallPtr(Box<TExpr>, Vec<TExpr>, Rc<FuncSig>),
    /// Conversion from the operand's type to `ty`.
    Cast(Box<TExpr>),
    /// Array index checked against `len`; yields the index as `long`.
    Checked(Box<TExpr>, u32),
    /// Allocates this many bytes (a `u64` holding an `i64`) for a variable length array; yields
    /// its address. Traps on a negative size or when it does not fit.
    VlaAlloc(Box<TExpr>),
    /// Frees a variable length array (void; nothing for a null pointer).
    VlaFree(Box<TExpr>),
    /// Bit-field lvalue: bits `shift..shift + width` of the storage unit `unit` (a `Deref`
    /// lvalue of the field's declared type); sign-extended when that type is signed.
    BitField {
        unit: Box<TExpr>,
        shift: u8,
        width: u8,
    },
    /// Aggregate copy: `*dst = *src` of `ty`'s size; value is dst address.
    Copy(Box<TExpr>, Box<TExpr>),
}

/// A typed statement.
#[derive(Debug, Clone)]
#[allow(missing_docs)]
pub enum TStmt {
    Expr(TExpr),
    Block(Vec<TStmt>),
    If(TExpr, Box<TStmt>, Option<Box<TStmt>>),
    While(TExpr, Box<TStmt>),
    DoWhile(Box<TStmt>, TExpr),
    For(Option<Box<TStmt>>, Option<TExpr>, Option<TExpr>, Box<TStmt>),
    /// cases: (value as bits of cond type, case id)
    Switch {
        cond: TExpr,
        body: Box<TStmt>,
        cases: Vec<(u64, u32)>,
        default: Option<u32>,
    },
    Case(u32),
    Break,
    Continue,
    Return(Option<TExpr>, Pos),
    Goto(u32, Pos),
    Label(u32),
    /// Initialise local: optionally zero it (memory locals), then store items at offsets.
    InitLocal {
        local: u32,
        zero: bool,
        items: Vec<(u32, TExpr)>,
    },
    Empty,
}

/// A local variable of a function.
#[derive(Debug, Clone)]
pub struct LocalInfo {
    /// Name (for diagnostics).
    pub name: Rc<str>,
    /// Type.
    pub ty: Type,
    /// Lives in the memory stack frame (address taken, or aggregate).
    pub in_mem: bool,
}

/// A checked function body.
#[derive(Debug, Clone)]
pub struct TFunc {
    /// Parameters are locals `0..nparams`.
    pub nparams: u32,
    /// All locals.
    pub locals: Vec<LocalInfo>,
    /// Body.
    pub body: TStmt,
    /// Number of goto labels.
    pub nlabels: u32,
    /// Number of case labels.
    pub ncases: u32,
    /// Position of the definition.
    pub pos: Pos,
    /// The locals holding the function's variable length arrays, freed at every return.
    pub vla: Vec<u32>,
}

/// A function known to the program.
#[derive(Debug, Clone)]
pub struct FuncEntry {
    /// Name.
    pub name: Rc<str>,
    /// Signature.
    pub sig: Rc<FuncSig>,
    /// Body if defined.
    pub body: Option<TFunc>,
    /// Will be defined (seen in the pre-pass).
    pub defined: bool,
    /// Intrinsic id, if this is a built-in library function and not defined.
    pub intrinsic: Option<u16>,
    /// Referenced by a call or address-of.
    pub used: bool,
    /// Declaration position.
    pub pos: Pos,
}

/// The checked translation unit.
#[derive(Debug, Clone)]
pub struct TUnit {
    /// Functions.
    pub funcs: Vec<FuncEntry>,
    /// Initial image of the data segment (from address 0).
    pub data: Vec<u8>,
    /// Global initialisers that did not fold to constants, in order.
    pub global_init: Vec<TExpr>,
    /// Library functions the unit uses as values that have no wrapper yet.
    pub addressed_library: Vec<Rc<str>>,
}
