// varargs_kinds: pointers, longs and doubles through `...`, va_copy, and a call through a pointer
// expect: 68
// expect-output: 10 400
// expect-output: 8999999999
// expect-output: 102
// expect-output: 0.75
#include <stdarg.h>
#include <stdio.h>

struct pt { int x, y; };

long pick(int which, ...)
{
    va_list ap, again;
    long r = 0;
    int i;
    va_start(ap, which);
    va_copy(again, ap);
    for (i = 0; i <= which; i++)
        r = va_arg(ap, long);
    va_end(ap);
    r += va_arg(again, long);
    va_end(again);
    return r;
}

int sum_points(int n, ...)
{
    va_list ap;
    int s = 0;
    va_start(ap, n);
    while (n-- > 0) {
        struct pt *p = va_arg(ap, struct pt *);
        s += p->x * 10 + p->y;
    }
    va_end(ap);
    return s;
}

double weigh(const char *tag, ...)
{
    va_list ap;
    double w = 0;
    int k;
    va_start(ap, tag);
    for (k = 0; tag[k]; k++)
        w += tag[k] == 'd' ? va_arg(ap, double) : (double)va_arg(ap, int);
    va_end(ap);
    return w;
}

int main()
{
    struct pt a = {1, 2}, b = {3, 4}, c = {5, 6};
    long (*fp)(int, ...) = pick;
    printf("%ld %ld\n", pick(0, 5L, 6L), pick(2, 100L, 200L, 300L));
    printf("%ld\n", fp(1, -1L, 9000000000L));
    printf("%d\n", sum_points(3, &a, &b, &c));
    printf("%.2f\n", weigh("didi", 0.5, 2, 1.25, -3));
    return sum_points(2, &c, &a);
}
