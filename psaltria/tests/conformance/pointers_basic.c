// pointers_basic: conformance test (expected values verified against gcc, LP64)
// expect: 81
int g = 5; int main() { int x = 10; int *p = &x; *p += 5; int *q = &g; *q = *p * 2; int a[4] = { 1, 2, 3, 4 }; int *e = a; e += 2; *e = 30; return x + g + a[2] + *(a + 3) + (int)(e - a); }
