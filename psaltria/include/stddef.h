/* stddef.h -- psaltria built-in header. */
#ifndef _PSALTRIA_STDDEF_H
#define _PSALTRIA_STDDEF_H
#ifndef NULL
#define NULL ((void*)0)
#endif
typedef unsigned long size_t;
typedef long ptrdiff_t;
#endif
