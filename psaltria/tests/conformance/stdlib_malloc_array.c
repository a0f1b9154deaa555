// stdlib_malloc_array: malloc an int array, fill and sum, free (expected values verified against gcc, LP64)
// expect: 328395
#include <stdlib.h>
int main() {
    int n = 100, i;
    long s = 0;
    int *a = (int *)malloc(n * sizeof(int));
    double *d = malloc(10 * sizeof *d);
    if (!a || !d) return -1;
    for (i = 0; i < n; i++) a[i] = i * i;
    for (i = 0; i < n; i++) s += a[i];
    for (i = 0; i < 10; i++) d[i] = i * 0.5;
    s += (long)(d[9] * 10);
    free(a);
    free(d);
    free(0);
    return (int)s;
}
