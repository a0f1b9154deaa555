// local_array_init: conformance test (expected values verified against gcc, LP64)
// expect: 146
int main() { int a[6] = { 5, 4, 3 }; double d[] = { 1.5, 2.5 }; char s[8] = "abc"; return a[0] + a[2] + a[5] + (int)(d[0] + d[1]) * 10 + s[1] + s[5]; }
