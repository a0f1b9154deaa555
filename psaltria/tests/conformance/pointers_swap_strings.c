// pointers_swap_strings: conformance test (expected values verified against gcc, LP64)
// expect: 1621
#include <string.h>
void swap(int *a, int *b) { int t = *a; *a = *b; *b = t; } int len(const char *s) { const char *p = s; while (*p) p++; return p - s; } int main() { int x = 1, y = 2; swap(&x, &y); char buf[16]; strcpy(buf, "abc"); strcat(buf, "def"); return x * 10 + y + len(buf) * 100 + (strcmp(buf, "abcdef") == 0) * 1000; }
