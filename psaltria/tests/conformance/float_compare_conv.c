// float_compare_conv: conformance test (expected values verified against gcc, LP64)
// expect: 7
int main() { float f = 0.5f; double d = 0.5; int r = 0; r += f == d; r += (f < 0.6); r += (1 / 2 == 0); r += (1 / 2.0 == 0.5); r += (int)(-0.5) == 0; r += (3 / 2) * 2.0 == 2.0; unsigned u = 3; r += (u / 2.0) == 1.5; return r; }
