// ptr_generic_swap: swapping through void pointers with memcpy (expected values verified against gcc, LP64)
// expect: 4393
#include <string.h>
void swap(void *a, void *b, unsigned long n) {
    char tmp[16];
    memcpy(tmp, a, n); memcpy(a, b, n); memcpy(b, tmp, n);
}
int main() {
    int x = 3, y = 4;
    double p = 1.5, q = 2.25;
    swap(&x, &y, sizeof x);
    swap(&p, &q, sizeof(double));
    return x * 1000 + y * 100 + (int)(p * 4) * 10 + (int)(q * 2);
}
