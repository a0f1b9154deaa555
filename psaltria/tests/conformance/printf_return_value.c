// printf_return_value: printf and sprintf return the number of characters (expected values verified against gcc, LP64)
// expect: 13101102
// expect-output: abc 12345
// expect-output: pi-003.1-ff|!
#include <stdio.h>
#include <string.h>
int main() {
    char buf[64];
    int n = printf("abc %d\n", 12345);
    int m = sprintf(buf, "%s-%05.1f-%x", "pi", 3.14159, 255);
    int k = sprintf(buf + m, "|%c", '!');
    printf("%s\n", buf);
    return n * 10000 + m * 100 + k + (int)strlen(buf) * 1000000;
}
