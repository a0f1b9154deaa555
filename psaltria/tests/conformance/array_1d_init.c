// array_1d_init: conformance test (expected values verified against gcc, LP64)
// expect: 12300
int a[5] = {1, 2, 3}; int main() { int s = 0; for (int i = 0; i < 5; i++) s = s * 10 + a[i]; return s; }
