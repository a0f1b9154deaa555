// printf_char_values: characters and escapes printed with %d and %c (expected values verified against gcc, LP64)
// expect: 0
// expect-output: a=97 b=98 c=99 d=100 e=101 
// expect-output: 10 9 92 0
// expect-output: "quoted" 'single' back\slash
// expect-output: ok
// expect-output: puts adds a newline
#include <stdio.h>
int main() {
    char c;
    for (c = 'a'; c <= 'e'; c++) printf("%c=%d ", c, c);
    printf("\n%d %d %d %d\n", '\n', '\t', '\\', '\0');
    printf("\"quoted\" 'single' back\\slash\n");
    putchar('o'); putchar('k'); putchar('\n');
    puts("puts adds a newline");
    return 0;
}
