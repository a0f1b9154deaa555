// string_memmove_overlap: memmove with overlapping regions in both directions (expected values verified against gcc, LP64)
// expect: 112346
// expect-output: ababcdehij defghighij
#include <string.h>
#include <stdio.h>
int main() {
    char s[16] = "abcdefghij";
    char t[16] = "abcdefghij";
    memmove(s + 2, s, 5);
    memmove(t, t + 3, 6);
    printf("%s %s\n", s, t);
    int v[6] = {1, 2, 3, 4, 5, 6};
    memmove(v + 1, v, 4 * sizeof(int));
    return v[0] * 100000 + v[1] * 10000 + v[2] * 1000 + v[3] * 100 + v[4] * 10 + v[5];
}
