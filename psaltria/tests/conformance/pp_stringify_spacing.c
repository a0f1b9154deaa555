// pp_stringify_spacing: # stringification normalises whitespace and escapes quotes (expected values verified against gcc, LP64)
// expect: 4
// expect-output: a + b|lead|"q\n"|'c'
// expect-output: NUM|42|12
// expect-output: f(1, 2)|
#include <stdio.h>
#define STR(x) #x
#define XSTR(x) STR(x)
#define NUM 42
int main() {
    printf("%s|%s|%s|%s\n", STR(a   +    b), STR( lead), STR("q\n"), STR('c'));
    printf("%s|%s|%s\n", STR(NUM), XSTR(NUM), XSTR(__LINE__));
    printf("%s|%s\n", STR(f(1, 2)), STR());
    return (int)sizeof(STR(abc));
}
