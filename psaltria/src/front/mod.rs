//! The front end: lexer → preprocessor → parser → checker.

pub mod ast;
pub mod check;
pub mod headers;
pub mod intrinsic_sigs;
pub mod lexer;
pub mod parser;
pub mod pp_expr;
pub mod preprocess;
pub mod source;
pub mod typed;
pub mod types;
pub mod wrappers;
