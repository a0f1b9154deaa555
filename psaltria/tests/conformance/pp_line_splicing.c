// pp_line_splicing: backslash-newline splices in directives, identifiers and strings (expected values verified against gcc, LP64)
// expect: 4534
#include <string.h>
#define LONG_MACRO(a, b) \
    ((a) * 10 + \
     (b))
int spl\
iced = 5;
int main() {
    const char *s = "ab\
cd";
    int r = LONG_MACRO(3, 4);
    r += spliced * 100;
    r += (int)strlen(s) * 1000;
    // a comment with a splice continues \
    r = 0;
    return r;
}
