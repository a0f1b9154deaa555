// array_2d_brace_elision: conformance test (expected values verified against gcc, LP64)
// expect: 531
int m[2][3] = { 1, 2, 3, 4, 5 }; int main() { return m[0][0] + m[0][2] * 10 + m[1][1] * 100 + m[1][2] * 1000; }
