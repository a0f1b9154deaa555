// malloc_free: conformance test (expected values verified against gcc, LP64)
// expect: 285
#include <stdlib.h>
int main() { int *a = (int*)malloc(10 * sizeof(int)); for (int i = 0; i < 10; i++) a[i] = i * i; int s = 0; for (int i = 0; i < 10; i++) s += a[i]; free(a); int *b = calloc(4, sizeof(int)); s += b[3]; free(b); return s; }
