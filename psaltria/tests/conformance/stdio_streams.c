// stdio_streams: <stdio.h> streams as the sandbox has them: fprintf/vfprintf/fputs/fputc/putc/fwrite to stdout with their return values, fflush of a stream and of NULL, an empty stdin (getchar, fgetc, fgets, feof), no files (fopen is NULL, remove fails)
// expect: 25
// expect-output: 42-x| 3.14
// expect-output: fprintf returned 11
// expect-output: fputs line
// expect-output: fputs non-negative 1
// expect-output: Afputc 65 
// expect-output: putc 10
// expect-output: abcdeffwrite 3
// expect-output: report ok 3 z
// expect-output: vfprintf returned 14
// expect-output: fflush 0 0
// expect-output: getchar -1 fgetc -1 getc -1
// expect-output: fgets NULL
// expect-output: feof 1 ferror 0
// expect-output: fopen NULL
// expect-output: remove 1
#include <stdio.h>
#include <stdarg.h>

static int report(FILE *to, const char *fmt, ...)
{
    int n;
    va_list ap;
    va_start(ap, fmt);
    n = vfprintf(to, fmt, ap);
    va_end(ap);
    return n;
}

int main(void)
{
    char line[16];
    int n = fprintf(stdout, "%d-%s|%5.2f\n", 42, "x", 3.14159);
    int total = n;
    printf("fprintf returned %d\n", n);
    n = fputs("fputs line\n", stdout);
    printf("fputs non-negative %d\n", n >= 0);
    printf("fputc %d ", fputc('A', stdout));
    printf("putc %d\n", putc('\n', stdout));
    printf("fwrite %lu\n", (unsigned long)fwrite("abcdef", 2, 3, stdout));
    n = report(stdout, "report %s %d %c\n", "ok", 3, 'z');
    total += n;
    printf("vfprintf returned %d\n", n);
    printf("fflush %d %d\n", fflush(stdout), fflush(NULL));
    printf("getchar %d fgetc %d getc %d\n", getchar(), fgetc(stdin), getc(stdin));
    printf("fgets %s\n", fgets(line, sizeof line, stdin) == NULL ? "NULL" : "text");
    printf("feof %d ferror %d\n", feof(stdin) != 0, ferror(stdout));
    printf("fopen %s\n", fopen("/psaltria/no/such/file", "r") == NULL ? "NULL" : "a file");
    printf("remove %d\n", remove("/psaltria/no/such/file") != 0);
    return total;
}
