// library_function_pointers: the addresses of library functions taken and called through pointers (variadic printf family, string, math, ctype), at file scope, in a table beside a user function, compared for equality, and passed as arguments
// expect: 5
// expect-output: printf 42 2.50
// expect-output: fprintf 15
// expect-output: 00007|Q 7
// expect-output: 4.000
// expect-output: -32.000
// expect-output: 16.000
// expect-output: 9.0
// expect-output: 1 1
#include <stdio.h>
#include <string.h>
#include <math.h>
#include <ctype.h>
#include <stdlib.h>
int (*out)(FILE *, const char *, ...) = &fprintf;
static double twice(double x) { return 2 * x; }
static double apply(double (*f)(double), double x) { return f(x); }
int main(void)
{
    int (*p)(const char *, ...) = printf;
    int (*sp)(char *, const char *, ...) = sprintf;
    size_t (*len)(const char *) = strlen;
    int (*up)(int) = toupper;
    double (*table[3])(double) = { sqrt, twice, fabs };
    char buf[32];
    int n, i;
    n = p("%s %d %.2f\n", "printf", 42, 2.5);
    out(stdout, "fprintf %d\n", n);
    sp(buf, "%05d|%c", 7, up('q'));
    p("%s %d\n", buf, (int)len(buf));
    for (i = 0; i < 3; i++)
        p("%.3f\n", table[i](-16.0 < 0 && i == 0 ? 16.0 : -16.0));
    p("%.1f\n", apply(sqrt, 81.0));
    p("%d %d\n", p == printf, (void *)len == (void *)strlen);
    return abs(-3) + (int)(*len)("ab");
}
