/* string.h -- psaltria built-in header: these functions are VM intrinsics. */
#ifndef _PSALTRIA_STRING_H
#define _PSALTRIA_STRING_H
#ifndef NULL
#define NULL ((void*)0)
#endif
typedef unsigned long size_t;
unsigned long strlen(const char *s);
int strcmp(const char *a, const char *b);
int strncmp(const char *a, const char *b, unsigned long n);
char *strcpy(char *d, const char *s);
char *strncpy(char *d, const char *s, unsigned long n);
char *strcat(char *d, const char *s);
void *memset(void *d, int c, unsigned long n);
void *memcpy(void *d, const void *s, unsigned long n);
void *memmove(void *d, const void *s, unsigned long n);
int memcmp(const void *a, const void *b, unsigned long n);
char *strchr(const char *s, int c);
#endif
