/* stdio.h -- psaltria built-in header: output goes to the instance's text buffers. */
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
/* Streams as the sandbox has them: stdout and stderr write to the instance's two text buffers,
   stdin is empty, and there are no files (fopen returns NULL). */
typedef struct __psaltria_FILE FILE;
#define stdin ((FILE *)1)
#define stdout ((FILE *)2)
#define stderr ((FILE *)3)
#define BUFSIZ 1024
#define FILENAME_MAX 256
int fprintf(FILE *stream, const char *format, ...);
int vfprintf(FILE *stream, const char *format, char *ap);
int fputs(const char *s, FILE *stream);
int fputc(int c, FILE *stream);
int putc(int c, FILE *stream);
unsigned long fwrite(const void *ptr, unsigned long size, unsigned long n, FILE *stream);
int fflush(FILE *stream);
int fclose(FILE *stream);
int ferror(FILE *stream);
void clearerr(FILE *stream);
int feof(FILE *stream);
int fgetc(FILE *stream);
int getc(FILE *stream);
int getchar(void);
char *fgets(char *s, int n, FILE *stream);
unsigned long fread(void *ptr, unsigned long size, unsigned long n, FILE *stream);
int ungetc(int c, FILE *stream);
FILE *fopen(const char *path, const char *mode);
int remove(const char *path);
int rename(const char *from, const char *to);
#endif
