// string_memset_memcpy_memcmp: memset memcpy memcmp (expected values verified against gcc, LP64)
// expect: 2101123
#include <string.h>
int sgn(int x) { return (x > 0) - (x < 0); }
int main() {
    int a[5], b[5], i, r = 0;
    unsigned char c[6];
    memset(a, 0, sizeof a);
    for (i = 0; i < 5; i++) r += a[i];
    memset(c, 0xab, 6);
    r += c[5] == 0xab;
    memset(a, 0xff, sizeof a);
    r += (a[2] == -1) * 2;
    for (i = 0; i < 5; i++) b[i] = i * 3;
    memcpy(a, b, sizeof b);
    r += a[4] * 10;
    r += (memcmp(a, b, sizeof a) == 0) * 1000;
    b[3] = 100;
    r += (sgn(memcmp(a, b, sizeof a)) + 1) * 10000;
    r += (memcmp("abc", "abd", 2) == 0) * 100000;
    r += (sgn(memcmp("\x80", "\x01", 1)) + 1) * 1000000;
    return r;
}
