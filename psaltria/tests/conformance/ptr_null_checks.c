// ptr_null_checks: null pointers in conditions, !p, ternary (expected values verified against gcc, LP64)
// expect: 41931
#include <stddef.h>
int len(int *p) { return p ? *p : -1; }
int main() {
    int x = 42;
    int *p = NULL;
    int *q = &x;
    int r = 0;
    if (!p) r += 1;
    if (q) r += 2;
    if (p == 0) r += 4;
    if (q != NULL) r += 8;
    r += (p || q) * 16 + (p && q) * 32;
    return r + len(p) * 100 + len(q) * 1000;
}
