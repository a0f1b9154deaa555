// switch_fallthrough: conformance test (expected values verified against gcc, LP64)
// expect: 145723
int f(int x) { int r = 0; switch (x) { case 1: r += 1; case 2: r += 2; break; case 3: r += 3; default: r += 10; case 4: r += 4; } return r; } int main() { return f(1) + f(2) * 10 + f(3) * 100 + f(4) * 1000 + f(9) * 10000; }
