/* stdlib.h -- psaltria built-in header. malloc/free work inside the instance memory. */
#ifndef _PSALTRIA_STDLIB_H
#define _PSALTRIA_STDLIB_H
#ifndef NULL
#define NULL ((void*)0)
#endif
#define RAND_MAX 32767
typedef unsigned long size_t;
int abs(int x);
long labs(long x);
void *malloc(unsigned long size);
void *calloc(unsigned long n, unsigned long size);
void *realloc(void *p, unsigned long size);
void free(void *p);
int rand(void);
void srand(unsigned int seed);
#endif
