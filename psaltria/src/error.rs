//! Error types: compile diagnostics ([`CompileErrors`]), run-time [`Trap`]s and [`HostError`].

use std::fmt;

/// One compile error with its position and a source excerpt.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Diagnostic {
    /// Display path of the file the error is in.
    pub file: String,
    /// 1-based line.
    pub line: u32,
    /// 1-based column (bytes).
    pub col: u32,
    /// What is wrong.
    pub message: String,
    /// The source line and a caret line under the column.
    pub excerpt: String,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{}:{}:{}: error: {}",
            self.file, self.line, self.col, self.message
        )?;
        if !self.excerpt.is_empty() {
            write!(f, "\n{}", self.excerpt)?;
        }
        Ok(())
    }
}

/// Every error found by one compilation.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct CompileErrors {
    /// All diagnostics, in source order of discovery.
    pub diagnostics: Vec<Diagnostic>,
}

impl fmt::Display for CompileErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, d) in self.diagnostics.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{d}")?;
        }
        Ok(())
    }
}

/// An error reported by a host function; it becomes [`TrapKind::Host`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct HostError(pub String);

/// Why execution stopped abnormally.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum TrapKind {
    /// The call executed more than `Limits::instructions_per_call` instructions.
    #[error("instruction budget of {limit} exhausted")]
    InstructionBudget {
        /// The budget.
        limit: u64,
    },
    /// Script calls nested deeper than `Limits::max_call_depth`.
    #[error("call depth limit of {limit} exceeded")]
    CallDepth {
        /// The limit.
        limit: u32,
    },
    /// Integer division or remainder by zero.
    #[error("division by zero")]
    DivisionByZero,
    /// `INT_MIN / -1` (or `% -1`): the result is not representable.
    #[error("integer overflow in division")]
    IntegerOverflow,
    /// A memory access outside the instance's linear memory.
    #[error("out-of-bounds memory access at address {address} (size {size})")]
    OutOfBounds {
        /// Effective address.
        address: i64,
        /// Access size in bytes.
        size: u32,
    },
    /// An array subscript outside the array's declared bounds.
    #[error("array index {index} out of bounds (length {len})")]
    IndexOutOfBounds {
        /// The index.
        index: i64,
        /// The array length.
        len: u32,
    },
    /// Dereference of a null (or near-null) pointer.
    #[error("null pointer dereference")]
    NullPointer,
    /// Memory stack or heap exhausted.
    #[error("instance memory exhausted")]
    MemoryExhausted,
    /// A variable length array declared with a size below zero.
    #[error("variable length array of {bytes} bytes: its size is below zero")]
    VlaSize {
        /// The size asked for, in bytes.
        bytes: i64,
    },
    /// A scalar access whose address is not a multiple of its size.
    #[error("misaligned {size}-byte access at address {address:#x}")]
    Misaligned {
        /// Effective address.
        address: u64,
        /// Access size in bytes.
        size: u32,
    },
    /// An access to the free memory between the stack and the heap: stack memory of a call
    /// that has returned (a dangling pointer to a local) or a stray pointer.
    #[error(
        "access to {address:#x}, in free memory above the stack (a pointer to a local of a function that has returned, or a stray pointer)"
    )]
    DeadStack {
        /// Effective address.
        address: u64,
    },
    /// An access to a heap block after it was freed.
    #[error("use after free: access to {address:#x}, in a freed heap block")]
    UseAfterFree {
        /// Effective address.
        address: u64,
    },
    /// An access outside every live heap block (past the end of one, or into allocator data).
    #[error("heap buffer overflow: {size}-byte access at {address:#x} is outside every live block")]
    HeapOverflow {
        /// Effective address.
        address: u64,
        /// Access size in bytes.
        size: u32,
    },
    /// `free`/`realloc` of a block that is already free.
    #[error("double free of {address:#x}")]
    DoubleFree {
        /// The pointer passed.
        address: u64,
    },
    /// `free`/`realloc` of a pointer that `malloc` did not return.
    #[error("free() of invalid pointer {address:#x}")]
    InvalidFree {
        /// The pointer passed.
        address: u64,
    },
    /// `Instance::call` named a function the program does not define.
    #[error("unknown function `{0}`")]
    UnknownFunction(String),
    /// `Instance::call` arguments do not fit the function.
    #[error("bad arguments: {0}")]
    BadArguments(String),
    /// A host function returned an error.
    #[error("host error: {0}")]
    Host(String),
    /// A call through an invalid function pointer.
    #[error("call through invalid function pointer")]
    BadFunctionPointer,
    /// The program called `exit(status)`: it ended, normally or not as its status says.
    #[error("exit({status}) called")]
    Exit {
        /// The status passed.
        status: i32,
    },
    /// The program called `abort()`.
    #[error("abort() called")]
    Abort,
    /// `longjmp` through a `jmp_buf` that names no live jump point: never set by `setjmp`, or
    /// set by a function that has since returned.
    #[error(
        "longjmp to a jmp_buf that no running function set (never set by setjmp, or its function has returned)"
    )]
    LongJmpTarget,
    /// More live `setjmp` points than the VM keeps.
    #[error("more than {limit} live setjmp points")]
    JumpPoints {
        /// The limit.
        limit: usize,
    },
    /// Compiled code went deeper into the native stack than the compiling tier allows (a
    /// recursion of large functions; the interpreter would have gone on).
    #[error("native stack exhausted (compiled tier): too deep a recursion of large functions")]
    NativeStack,
    /// The program could not be compiled to native code (`Tier::Compiled`).
    #[error("{0}")]
    Jit(Box<crate::jit::JitError>),
    /// Control reached the end of a non-void function and its value was used by the host.
    #[error("{0}")]
    Other(String),
}

/// A run-time fault with the function and position of the faulting expression.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct Trap {
    /// What happened.
    pub kind: TrapKind,
    /// Script function executing when it happened (empty when outside any).
    pub function: String,
    /// File of the faulting expression.
    pub file: String,
    /// Line of the faulting expression (0 if unknown).
    pub line: u32,
    /// Column of the faulting expression (0 if unknown).
    pub col: u32,
}

impl Trap {
    /// A trap that happened outside script code (bad arguments, unknown function...).
    pub fn outside(kind: TrapKind, function: &str) -> Trap {
        Trap {
            kind,
            function: function.to_string(),
            file: String::new(),
            line: 0,
            col: 0,
        }
    }
}

impl fmt::Display for Trap {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.file.is_empty() {
            write!(f, "in `{}`: {}", self.function, self.kind)
        } else {
            write!(
                f,
                "{}:{}:{}: in `{}`: {}",
                self.file, self.line, self.col, self.function, self.kind
            )
        }
    }
}
