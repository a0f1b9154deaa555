// varargs_structs: structs passed through `...` (copied into as many 8-byte slots as they need) and read back by va_arg beside scalars: small, odd-sized, double pairs, a large one, mixed order
// expect: 3
// expect-output: s1 Q
// expect-output: s9 ABCDEFGHI
// expect-output: d 2.5
// expect-output: pd 1.50 4.00
// expect-output: big 0 81
// expect-output: s1 Q
// expect-output: 528
// expect-output: pd 1.50 4.00
// expect-output: d -3.0
#include <stdio.h>
#include <stdarg.h>
struct s1 { char c; };
struct s9 { char x[9]; };
struct pd { double a, b; };
struct big { int v[10]; };
static int sum(int n, ...)
{
    va_list ap;
    int i, total = 0;
    va_start(ap, n);
    for (i = 0; i < n; i++) {
        int kind = va_arg(ap, int);
        if (kind == 1) {
            struct s1 s = va_arg(ap, struct s1);
            total += s.c;
            printf("s1 %c\n", s.c);
        } else if (kind == 9) {
            struct s9 s = va_arg(ap, struct s9);
            total += s.x[8];
            printf("s9 %.9s\n", s.x);
        } else if (kind == 2) {
            struct pd p = va_arg(ap, struct pd);
            total += (int)(p.a * p.b);
            printf("pd %.2f %.2f\n", p.a, p.b);
        } else if (kind == 10) {
            struct big g = va_arg(ap, struct big);
            int k;
            for (k = 0; k < 10; k++)
                total += g.v[k];
            printf("big %d %d\n", g.v[0], g.v[9]);
        } else {
            double d = va_arg(ap, double);
            total += (int)d;
            printf("d %.1f\n", d);
        }
    }
    va_end(ap);
    return total;
}
int main(void)
{
    struct s1 a = {'Q'};
    struct s9 b = {"ABCDEFGHI"};
    struct pd c = {1.5, 4.0};
    struct big g;
    int k;
    for (k = 0; k < 10; k++)
        g.v[k] = k * k;
    printf("%d\n", sum(6, 1, a, 9, b, 0, 2.5, 2, c, 10, g, 1, a));
    return sum(2, 2, c, 0, -3.0);
}
