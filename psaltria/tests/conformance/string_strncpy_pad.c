// string_strncpy_pad: strncpy pads with NULs and does not terminate when truncating (expected values verified against gcc, LP64)
// expect: 11028
#include <string.h>
int main() {
    char a[8];
    char b[4];
    int r = 0, i;
    memset(a, 'x', 8);
    strncpy(a, "abc", 6);
    for (i = 0; i < 8; i++) r = r * 2 + (a[i] == 0);
    memset(b, 'y', 4);
    strncpy(b, "abcdef", 4);
    r += (b[3] == 'd') * 1000 + (b[0] == 'a') * 10000;
    return r;
}
