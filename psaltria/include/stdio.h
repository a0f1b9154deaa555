/* stdio.h -- psaltria built-in header: output goes to the instance's text buffer. */
#ifndef _PSALTRIA_STDIO_H
#define _PSALTRIA_STDIO_H
#define EOF (-1)
#ifndef NULL
#define NULL ((void*)0)
#endif
int printf(const char *format, ...);
int sprintf(char *buf, const char *format, ...);
int vprintf(const char *format, char *ap);
int vsprintf(char *buf, const char *format, char *ap);
int snprintf(char *buf, unsigned long size, const char *format, ...);
int vsnprintf(char *buf, unsigned long size, const char *format, char *ap);
int puts(const char *s);
int putchar(int c);
#endif
