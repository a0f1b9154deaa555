/* stdarg.h -- psaltria built-in header: variable arguments of Carmina functions.
 *
 * A call of a variadic function stores each argument after the named ones, promoted (char
 * and short to int, float to double), in its own 8-byte slot of a block in the caller's
 * frame and passes the block's address as a hidden parameter; va_start yields it, va_arg
 * reads a slot and steps to the next. A struct argument is copied into as many consecutive
 * slots as its size needs, and va_arg of a struct type steps over them all. */
#ifndef _PSALTRIA_STDARG_H
#define _PSALTRIA_STDARG_H
typedef char *va_list;
#define va_start(ap, last) ((void)((ap) = __builtin_va_start(last)))
#define __psaltria_va_slots(type) ((sizeof(type) + 7) / 8 * 8)
#define va_arg(ap, type) (*(type *)(((ap) += __psaltria_va_slots(type)) - __psaltria_va_slots(type)))
#define va_end(ap) ((void)0)
#define va_copy(dst, src) ((void)((dst) = (src)))
#endif
