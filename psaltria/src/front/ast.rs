//! Untyped abstract syntax tree produced by the parser.

use super::source::Pos;
use super::types::{FuncSig, Type};
use std::rc::Rc;

/// Binary operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Shl,
    Shr,
    Lt,
    Gt,
    Le,
    Ge,
    Eq,
    Ne,
    BitAnd,
    BitXor,
    BitOr,
    LogAnd,
    LogOr,
}

/// Unary operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)]
pub enum UnOp {
    Neg,
    Plus,
    Not,
    BitNot,
    Deref,
    AddrOf,
}

/// An expression with its position.
#[derive(Debug, Clone)]
pub struct Expr {
    /// What it is.
    pub kind: ExprKind,
    /// Where it is (operator position for operators).
    pub pos: Pos,
}

/// Expression kinds.
#[derive(Debug, Clone)]
#[allow(missing_docs)]
pub enum ExprKind {
    Int(u64, Type),
    Float(f64, Type),
    Str(Vec<u8>),
    Ident(Rc<str>),
    Unary(UnOp, Box<Expr>),
    IncDec {
        pre: bool,
        inc: bool,
        e: Box<Expr>,
    },
    Binary(BinOp, Box<Expr>, Box<Expr>),
    Assign(Option<BinOp>, Box<Expr>, Box<Expr>),
    Cond(Box<Expr>, Box<Expr>, Box<Expr>),
    Comma(Box<Expr>, Box<Expr>),
    Call(Box<Expr>, Vec<Expr>),
    Index(Box<Expr>, Box<Expr>),
    Member(Box<Expr>, Rc<str>, bool),
    Cast(Type, Box<Expr>),
    /// `(type-name){ initializer-list }` (C99 6.5.2.5): an unnamed object, an lvalue.
    CompoundLit(Type, Box<Init>),
    SizeofExpr(Box<Expr>),
    SizeofType(Type),
}

/// Storage class of a declaration.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[allow(missing_docs)]
pub enum Storage {
    #[default]
    None,
    Typedef,
    Extern,
    Static,
}

/// An initializer.
#[derive(Debug, Clone)]
pub enum Init {
    /// `= expr`
    Expr(Expr),
    /// `= { ... }`
    List(Vec<Init>, Pos),
    /// `.field = init` or `[index] = init` in a brace list (C99 6.7.8), designators outermost first.
    Designated(Vec<Designator>, Box<Init>, Pos),
}

/// One step of a designation.
#[derive(Debug, Clone)]
pub enum Designator {
    /// `.name`
    Field(Rc<str>),
    /// `[constant-expression]`, evaluated by the parser.
    Index(i64),
}

/// A declaration of one name.
#[derive(Debug, Clone)]
pub struct Decl {
    /// Declared name.
    pub name: Rc<str>,
    /// Declared type.
    pub ty: Type,
    /// Initializer.
    pub init: Option<Init>,
    /// Storage class.
    pub storage: Storage,
    /// Position of the name.
    pub pos: Pos,
    /// A variable length array's size expression (C99; `ty` is then the incomplete array).
    pub vla: Option<Expr>,
}

/// A statement with its position.
#[derive(Debug, Clone)]
pub struct Stmt {
    /// What it is.
    pub kind: StmtKind,
    /// Where it starts.
    pub pos: Pos,
}

/// Statement kinds.
#[derive(Debug, Clone)]
#[allow(missing_docs)]
pub enum StmtKind {
    Expr(Expr),
    Decl(Vec<Decl>),
    Block(Vec<Stmt>),
    If(Expr, Box<Stmt>, Option<Box<Stmt>>),
    While(Expr, Box<Stmt>),
    DoWhile(Box<Stmt>, Expr),
    For(Option<Box<Stmt>>, Option<Expr>, Option<Expr>, Box<Stmt>),
    Switch(Expr, Box<Stmt>),
    Case(i64, Box<Stmt>),
    Default(Box<Stmt>),
    Break,
    Continue,
    Return(Option<Expr>),
    Goto(Rc<str>),
    Label(Rc<str>, Box<Stmt>),
    Empty,
}

/// A function definition.
#[derive(Debug, Clone)]
pub struct FuncDef {
    /// Name.
    pub name: Rc<str>,
    /// Signature.
    pub sig: Rc<FuncSig>,
    /// Parameter names and positions.
    pub params: Vec<(Option<Rc<str>>, Pos)>,
    /// Body block.
    pub body: Stmt,
    /// Position of the name.
    pub pos: Pos,
}

/// A top-level item.
#[derive(Debug, Clone)]
pub enum Item {
    /// Function definition.
    Func(FuncDef),
    /// Declarations (variables, prototypes, typedefs).
    Decl(Vec<Decl>),
}
