// printf_strings_chars: printf %s %c with width and precision (expected values verified against gcc, LP64)
// expect: 0
// expect-output: [hello] [     hello] [hello     ] [hel] [      he] [hell    ]
// expect-output: [x] [  y] [z  ] [ABC]
// expect-output: [] [] [tab	here]
#include <stdio.h>
int main() {
    const char *s = "hello";
    printf("[%s] [%10s] [%-10s] [%.3s] [%8.2s] [%-8.4s]\n", s, s, s, s, s, s);
    printf("[%c] [%3c] [%-3c] [%c%c%c]\n", 'x', 'y', 'z', 65, 66, 67);
    printf("[%s] [%.0s] [%s]\n", "", s, "tab\there");
    return 0;
}
