// comma_operator: conformance test (expected values verified against gcc, LP64)
// expect: 713
int main() { int a, b; int c = (a = 3, b = 4, a + b); int i, s = 0; for (i = 0, s = 10; i < 3; i++, s++) ; return c * 100 + s; }
