// varargs_sum: a variadic Carmina function: counts, promotions, nested calls
// expect: 15
// expect-output: 0 42 -2
// expect-output: -205
// expect-output: 2.500 1.375
#include <stdarg.h>
#include <stdio.h>

int sum(int n, ...)
{
    va_list ap;
    int s = 0, i;
    va_start(ap, n);
    for (i = 0; i < n; i++)
        s += va_arg(ap, int);
    va_end(ap);
    return s;
}

double mean(int n, ...)
{
    va_list ap;
    double s = 0;
    int i;
    va_start(ap, n);
    for (i = 0; i < n; i++)
        s += va_arg(ap, double);
    va_end(ap);
    return n ? s / n : 0.0;
}

int main()
{
    char c = 'A';
    short h = -300;
    float f = 2.5f;
    printf("%d %d %d\n", sum(0), sum(1, 42), sum(4, 1, -2, 3, -4));
    printf("%d\n", sum(3, c, h, sum(2, 10, 20)));
    printf("%.3f %.3f\n", mean(3, 1.0, 2.0, 4.5), mean(2, f, 0.25));
    return sum(5, 1, 2, 3, 4, 5);
}
