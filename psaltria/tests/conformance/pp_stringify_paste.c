// pp_stringify_paste: conformance test (expected values verified against gcc, LP64)
// expect: 348
#include <string.h>
#define STR(x) #x
#define XSTR(x) STR(x)
#define CAT(a, b) a##b
#define VAL 42
int CAT(my, var) = 5;
int main() { int CAT(x, 1) = 3; return strlen(STR(hello world)) + strlen(XSTR(VAL)) * 10 + myvar + x1 * 100 + CAT(1, 2); }
