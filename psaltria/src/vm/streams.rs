//! `<stdio.h>`'s streams as a sandbox allows them: `stdout` and `stderr` write to the instance's
//! two text buffers (what `printf` writes, and the error text `carmina run` prints on its standard
//! error); `stdin` is empty (at end of file from the start); there are no files, so `fopen`
//! returns `NULL` and `remove`/`rename` fail. A stream is a handle the header defines (`stdin`,
//! `stdout`, `stderr` are `(FILE *)1`, `2`, `3`); any other pointer passed as a stream — `NULL`
//! included, which C leaves undefined — traps naming the function.

use super::intrinsics::{IntrCtx, emit, emit_error};
use super::printf;
use crate::error::TrapKind;

/// The functions of this module.
const NAMES: &[&str] = &[
    "fprintf", "vfprintf", "fputs", "fputc", "putc", "fwrite", "fflush", "fclose", "ferror",
    "clearerr", "feof", "fgetc", "getc", "getchar", "fgets", "fread", "ungetc", "fopen", "remove",
    "rename",
];

/// C's `EOF` as an `int` register.
const EOF: u64 = u32::MAX as u64;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Stream {
    In,
    Out,
    Err,
}

fn stream(name: &str, handle: u64) -> Result<Stream, TrapKind> {
    match handle {
        1 => Ok(Stream::In),
        2 => Ok(Stream::Out),
        3 => Ok(Stream::Err),
        h => Err(TrapKind::Other(format!(
            "{name}: {h:#x} is not a stream (the sandbox has stdin, stdout and stderr, and no files)"
        ))),
    }
}

/// Writes `bytes` to `s`; `false` for `stdin`, which cannot be written.
fn write(ctx: &mut IntrCtx<'_>, s: Stream, bytes: &[u8]) -> bool {
    let text = String::from_utf8_lossy(bytes).into_owned();
    match s {
        Stream::In => return false,
        Stream::Out => emit(ctx, &text),
        Stream::Err => emit_error(ctx, &text),
    }
    true
}

/// The stream intrinsic `name` with raw argument registers `a`; `None` when `name` is not one.
pub(crate) fn call(name: &str, a: &[u64], ctx: &mut IntrCtx<'_>) -> Option<Result<u64, TrapKind>> {
    if !NAMES.contains(&name) {
        return None;
    }
    let arg = |k: usize| a.get(k).copied().unwrap_or(0);
    let r = (|| -> Result<u64, TrapKind> {
        Ok(match name {
            "fprintf" | "vfprintf" => {
                let s = stream(name, arg(0))?;
                let text = if name == "fprintf" {
                    printf::format(&ctx.space(), arg(1), &a[2.min(a.len())..])?
                } else {
                    let args = ctx.va_slots(arg(1), arg(2))?;
                    printf::format(&ctx.space(), arg(1), &args)?
                };
                if write(ctx, s, &text) {
                    text.len() as u64 & 0xffff_ffff
                } else {
                    EOF
                }
            }
            "fputs" => {
                let s = stream(name, arg(1))?;
                let text = ctx.cstr(arg(0))?.to_vec();
                if write(ctx, s, &text) { 0 } else { EOF }
            }
            "fputc" | "putc" => {
                let s = stream(name, arg(1))?;
                let c = arg(0) as u8;
                if write(ctx, s, &[c]) {
                    u64::from(c)
                } else {
                    EOF
                }
            }
            "fwrite" => {
                let s = stream(name, arg(3))?;
                let (size, count) = (arg(1), arg(2));
                let Some(n) = size.checked_mul(count) else {
                    return Err(TrapKind::Other(format!(
                        "fwrite: {size} x {count} bytes overflow"
                    )));
                };
                let i = ctx.range(arg(0), n)?;
                let bytes = ctx.mem[i..i + n as usize].to_vec();
                if write(ctx, s, &bytes) { count } else { 0 }
            }
            // fflush(NULL) flushes every stream; nothing is buffered here.
            "fflush" => {
                if arg(0) != 0 {
                    stream(name, arg(0))?;
                }
                0
            }
            "fclose" | "ferror" | "clearerr" => {
                stream(name, arg(0))?;
                0
            }
            "feof" => u64::from(stream(name, arg(0))? == Stream::In),
            "fgetc" | "getc" => {
                stream(name, arg(0))?;
                EOF
            }
            "getchar" => EOF,
            "fgets" => {
                stream(name, arg(2))?;
                0
            }
            "fread" => {
                stream(name, arg(3))?;
                0
            }
            "ungetc" => {
                stream(name, arg(1))?;
                EOF
            }
            "fopen" => {
                // The arguments must be strings all the same.
                ctx.cstr(arg(0))?;
                ctx.cstr(arg(1))?;
                0
            }
            "remove" => {
                ctx.cstr(arg(0))?;
                EOF
            }
            "rename" => {
                ctx.cstr(arg(0))?;
                ctx.cstr(arg(1))?;
                EOF
            }
            other => {
                return Err(TrapKind::Other(format!(
                    "`{other}` is not a stream function"
                )));
            }
        })
    })();
    Some(r)
}
