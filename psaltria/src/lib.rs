//! Psaltria: the Carmina C compiler and its metered, sandboxed register virtual machine.
//!
//! Carmina C is a language close to ANSI C 1989 in which Ultraport tabulae are
//! written. [`compile`] turns source into a [`Program`]; an [`Instance`] runs it
//! with its own bounds-checked linear memory, calling back into the embedder
//! through [`Host`] for every function that was declared but never defined
//! (see [`Program::imports`]). Every resource is bounded by [`Limits`].
//!
//! Pipeline: `front::lexer` → `front::preprocess` → `front::parser` (AST) →
//! `front::check` (types, conversions) → `compiler` (register IR) → `vm::exec`.

pub mod compiler;
mod error;
pub mod front;
mod instance;
mod jit;
mod limits;
mod program;
mod value;
pub mod vm;

pub use error::{CompileErrors, Diagnostic, HostError, Trap, TrapKind};
pub use instance::{Instance, NoHost};
pub use jit::JitError;
pub use limits::{Limits, Tier};
pub use program::{Import, Program};
pub use value::{ValType, Value};

/// Supplies the text of `#include`d files.
pub trait IncludeResolver {
    /// `system` = angle-bracket include. Returns (display path, source text).
    fn resolve(&self, name: &str, system: bool, including_file: &str) -> Option<(String, String)>;
}

/// A resolver that knows no files (only psaltria's built-in headers are available).
#[derive(Debug, Default, Clone, Copy)]
pub struct NoIncludes;

impl IncludeResolver for NoIncludes {
    fn resolve(&self, _: &str, _: bool, _: &str) -> Option<(String, String)> {
        None
    }
}

/// Options of one compilation.
pub struct CompileOptions<'a> {
    /// Budgets.
    pub limits: Limits,
    /// Where `#include` files come from (built-in headers are the fallback).
    pub resolver: &'a dyn IncludeResolver,
    /// Predefined object-like macros (name, replacement text).
    pub defines: Vec<(String, String)>,
    /// The dialect: C99 (the default) or strict C89, which refuses each C99 feature by name.
    pub std: Std,
}

/// The C dialect a program is compiled in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Std {
    /// C89 with the C99 features Carmina implements.
    #[default]
    C99,
    /// ANSI C89: each of these C99 constructs is an error naming it — designated initialisers,
    /// compound literals, `long long`, `_Bool`, `inline`, `restrict`, a declaration after a
    /// statement or in `for`, qualified array parameters, `__func__`. (Not yet refused: `//`
    /// comments, variadic macros, C99 library functions.)
    C89,
}

impl std::fmt::Debug for CompileOptions<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CompileOptions")
            .field("limits", &self.limits)
            .field("defines", &self.defines)
            .finish()
    }
}

impl Default for CompileOptions<'static> {
    fn default() -> Self {
        CompileOptions {
            limits: Limits::default(),
            resolver: &NoIncludes,
            defines: Vec::new(),
            std: Default::default(),
        }
    }
}

/// A function the embedder provides, called by import index.
pub trait Host {
    /// Calls import `import` (index into [`Program::imports`]) with converted arguments.
    fn call(&mut self, import: usize, args: &[Value]) -> Result<Value, HostError>;
}

/// Compiles one translation unit. Returns every error found.
pub fn compile(
    file_name: &str,
    source: &str,
    options: &CompileOptions<'_>,
) -> Result<Program, CompileErrors> {
    match compile_text(file_name, source, options, true) {
        Compiled::Program(r) => *r,
        // Library functions used as values: again, with their wrappers (`front::wrappers`); if
        // one has none, the unit's own errors say so.
        Compiled::Wrap(libs) => {
            if let Some(w) = front::wrappers::source(&libs)
                && let Compiled::Program(r) =
                    compile_text(file_name, &format!("{source}{w}"), options, false)
            {
                return *r;
            }
            match compile_text(file_name, source, options, false) {
                Compiled::Program(r) => *r,
                Compiled::Wrap(libs) => Err(CompileErrors {
                    diagnostics: vec![error::Diagnostic {
                        file: file_name.to_string(),
                        line: 1,
                        col: 1,
                        message: format!("library functions used as values: {libs:?}"),
                        excerpt: String::new(),
                    }],
                }),
            }
        }
    }
}

/// What one pass over a unit gave.
enum Compiled {
    Program(Box<Result<Program, CompileErrors>>),
    /// The unit checks, but uses these library functions as values without their wrappers.
    Wrap(Vec<std::rc::Rc<str>>),
}

/// One pass over `source`; with `wrap`, stops before code generation when library functions are
/// used as values.
fn compile_text(
    file_name: &str,
    source: &str,
    options: &CompileOptions<'_>,
    wrap: bool,
) -> Compiled {
    let limits = &options.limits;
    let mut diags = front::source::Diags::default();
    diags.max = limits.max_errors;
    let toks = front::preprocess::Preprocessor::new(
        &mut diags,
        options.resolver,
        limits,
        &options.defines,
    )
    .strict_c89(options.std == Std::C89)
    .run(file_name, source);
    if diags.full() {
        return Compiled::Program(Box::new(Err(diags.into_errors())));
    }
    let unit = front::parser::Parser::new(toks, &mut diags, limits.max_nesting)
        .strict_c89(options.std == Std::C89)
        .unit();
    let tunit = front::check::Checker::new(&mut diags, unit.types.clone(), limits.memory_bytes)
        .strict_c89(options.std == Std::C89)
        .check(&unit.items);
    if diags.has_errors() {
        return Compiled::Program(Box::new(Err(diags.into_errors())));
    }
    if wrap && !tunit.addressed_library.is_empty() {
        return Compiled::Wrap(tunit.addressed_library);
    }
    Compiled::Program(Box::new(
        match compiler::compile_unit(
            tunit,
            &unit.types,
            &mut diags,
            limits.max_function_registers,
        ) {
            Some(p) => Ok(p),
            None => Err(diags.into_errors()),
        },
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(src: &str) -> Value {
        let p = compile("t.c", src, &CompileOptions::default()).unwrap_or_else(|e| panic!("{e}"));
        let mut i = Instance::new(std::sync::Arc::new(p), Limits::default())
            .unwrap_or_else(|e| panic!("{e}"));
        i.call(&mut NoHost, "main", &[])
            .unwrap_or_else(|e| panic!("{e}"))
    }

    #[test]
    fn smoke() {
        assert_eq!(run("int main() { return 40 + 2; }"), Value::I32(42));
    }

    #[test]
    fn program_is_send_sync() {
        fn f<T: Send + Sync + Clone>() {}
        f::<Program>();
    }
}
