// stdlib_calloc_zeroed: calloc returns zeroed memory, also after reuse of freed blocks (expected values verified against gcc, LP64)
// expect: 107
#include <stdlib.h>
#include <string.h>
int main() {
    int r = 0, i;
    char *p = malloc(64);
    memset(p, 'x', 64);
    free(p);
    int *q = calloc(16, sizeof(int));
    for (i = 0; i < 16; i++) r += q[i];
    long *l = calloc(4, sizeof(long));
    r += (l[3] == 0) * 100;
    q[15] = 7;
    r += q[15];
    free(q);
    free(l);
    return r;
}
