// pp_variadic_forms: __VA_ARGS__ with zero and many arguments, #__VA_ARGS__ (expected values verified against gcc, LP64)
// expect: 66
// expect-output: 1-2-x
// expect-output: a, b, c
#include <stdio.h>
#define SHOW(fmt, ...) printf(fmt, __VA_ARGS__)
#define S(...) #__VA_ARGS__
#define CALL(f, ...) f(__VA_ARGS__)
int sum3(int a, int b, int c) { return a + b + c; }
int main() {
    SHOW("%d-%d-%s\n", 1, 2, "x");
    printf("%s\n", S(a, b,  c));
    return CALL(sum3, 1, 2, 3) + CALL(sum3, 10, 20, 30);
}
