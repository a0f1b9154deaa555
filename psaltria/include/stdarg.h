/* stdarg.h -- psaltria built-in header: variable arguments of Carmina functions.
 *
 * A call of a variadic function stores each argument after the named ones, promoted (char
 * and short to int, float to double), in its own 8-byte slot of a block in the caller's
 * frame and passes the block's address as a hidden parameter; va_start yields it, va_arg
 * reads a slot and steps to the next. Struct arguments to `...` are not supported. */
#ifndef _PSALTRIA_STDARG_H
#define _PSALTRIA_STDARG_H
typedef char *va_list;
#define va_start(ap, last) ((void)((ap) = __builtin_va_start(last)))
#define va_arg(ap, type) (*(type *)(((ap) += 8) - 8))
#define va_end(ap) ((void)0)
#define va_copy(dst, src) ((void)((dst) = (src)))
#endif
