// string_cmp_ncmp: strcmp and strncmp signs (expected values verified against gcc, LP64)
// expect: 74062
#include <string.h>
int sgn(int x) { return (x > 0) - (x < 0); }
int main() {
    int r = 0;
    r = r * 3 + sgn(strcmp("abc", "abc")) + 1;
    r = r * 3 + sgn(strcmp("abc", "abd")) + 1;
    r = r * 3 + sgn(strcmp("abd", "abc")) + 1;
    r = r * 3 + sgn(strcmp("ab", "abc")) + 1;
    r = r * 3 + sgn(strcmp("abc", "ab")) + 1;
    r = r * 3 + sgn(strcmp("", "")) + 1;
    r = r * 3 + sgn(strcmp("\xff", "a")) + 1;
    r = r * 3 + sgn(strncmp("abcdef", "abcxyz", 3)) + 1;
    r = r * 3 + sgn(strncmp("abcdef", "abcxyz", 4)) + 1;
    r = r * 3 + sgn(strncmp("ab", "abc", 5)) + 1;
    r = r * 3 + sgn(strncmp("zzz", "aaa", 0)) + 1;
    return r;
}
