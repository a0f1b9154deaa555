// string_strchr: strchr finds characters and the terminator (expected values verified against gcc, LP64)
// expect: 704111
#include <string.h>
int main() {
    const char *s = "hello world";
    char *p = strchr(s, 'o');
    char *q = strchr(s, 'z');
    char *e = strchr(s, '\0');
    char *w = strchr(p + 1, 'o');
    return (int)(p - s) * 1000 + (q == 0) * 100 + (int)(e - s) + (int)(w - s) * 100000;
}
