// recursion_string_reverse: recursive string reversal in place and palindromes (expected values verified against gcc, LP64)
// expect: 10
// expect-output: noisrucer
#include <string.h>
#include <stdio.h>
void rev(char *s, int i, int j) { if (i >= j) return; { char t = s[i]; s[i] = s[j]; s[j] = t; } rev(s, i + 1, j - 1); }
int pal(const char *s, int i, int j) { return i >= j ? 1 : s[i] == s[j] && pal(s, i + 1, j - 1); }
int main() {
    char s[] = "recursion";
    rev(s, 0, (int)strlen(s) - 1);
    printf("%s\n", s);
    return pal("racecar", 0, 6) * 10 + pal("abca", 0, 3);
}
