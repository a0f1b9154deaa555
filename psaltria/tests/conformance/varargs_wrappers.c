// varargs_wrappers: printf-style wrappers with vprintf and vsprintf, mixed argument types
// expect: 15
// expect-output: [1] x=-7
// expect-output: [2]  3.14|q   |4000000000|ff
// expect-output: [3] 1234567890123 end
// expect-output: <007:seven:0.5> 15 15
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

static int lines;

void logf_(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    printf("[%d] ", ++lines);
    vprintf(fmt, ap);
    va_end(ap);
}

int format(char *buf, const char *fmt, ...)
{
    va_list ap;
    int n;
    va_start(ap, fmt);
    n = vsprintf(buf, fmt, ap);
    va_end(ap);
    return n;
}

int main()
{
    char buf[64];
    long big = 1234567890123L;
    logf_("%s=%d\n", "x", -7);
    logf_("%5.2f|%-4c|%lu|%x\n", 3.14159, 'q', 4000000000UL, 255u);
    logf_("%ld %s\n", big, "end");
    int n = format(buf, "<%03d:%s:%g>", 7, "seven", 0.5);
    printf("%s %d %d\n", buf, n, (int)strlen(buf));
    return n;
}
