// va_start outside a variadic function, with the wrong parameter, and a struct to a library `...`.
// expect-error: 11:5: `va_start` used in a function with fixed arguments
// expect-error: 17:5: the second argument of `va_start` must be the last named parameter (`b`)
// expect-error: 24:18: struct arguments to the `...` of library function `printf` are not supported
#include <stdarg.h>
#include <stdio.h>
struct s { int v; };
int fixed(int a)
{
    va_list ap;
    va_start(ap, a);
    return a;
}
int two(int a, int b, ...)
{
    va_list ap;
    va_start(ap, a);
    return b;
}
int user(void)
{
    struct s x = {1};
    two(1, 2, x);
    printf("%d", x);
    return fixed(1);
}
