// pp_rescan_line_pragma: a macro name produced by an expansion and called with arguments from the source (CAT(A,B)(x), Prosser's hide sets), #line and __LINE__, #pragma push_macro/pop_macro, __LP64__, qualified array parameters ([const 5], [static 5], [*]), checked against gcc
// expect: 68573
// expect-output: 68573
#include <stdio.h>
#define CAT2(a, b) a##b
#define CAT(a, b) CAT2(a, b)
#define AB(x) CAT(x, y)

static int sum(int v[static 3]) { return v[0] + v[1] + v[2]; }
static int first(const int v[const 2]);
static int first(const int v[const 2]) { return v[0]; }
int vm(int n, int v[*]);

int main(void)
{
    int xy = 42, r;
    int a[3] = {1, 2, 3};
    r = CAT(A, B)(x);
#define v 10
#pragma push_macro("v")
#undef v
#define v 20
    r += v;
#pragma pop_macro("v")
    r += v;
#line 500
    r += __LINE__;
#ifdef __LP64__
    r += (int)sizeof(long) * 1000;
#endif
    r += sum(a) * 10000 + first(a);
    printf("%d\n", r);
    return r;
}
