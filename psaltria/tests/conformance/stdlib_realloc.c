// stdlib_realloc: realloc grows and shrinks blocks, keeping contents (expected values verified against gcc, LP64)
// expect: 1095078
#include <stdlib.h>
#include <string.h>
int main() {
    int *v = 0;
    int cap = 0, n = 0, i;
    long s = 0;
    for (i = 0; i < 100; i++) {
        if (n == cap) {
            cap = cap ? cap * 2 : 1;
            v = (int *)realloc(v, cap * sizeof(int));
            if (!v) return -1;
        }
        v[n++] = i;
    }
    for (i = 0; i < n; i++) s += v[i];
    v = realloc(v, 10 * sizeof(int));
    s += v[9] * 10000;
    char *c = realloc(0, 6);
    strcpy(c, "hello");
    c = realloc(c, 100);
    s += (strcmp(c, "hello") == 0) * 1000000;
    free(c);
    free(v);
    return (int)s + cap;
}
