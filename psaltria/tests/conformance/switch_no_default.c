// switch_no_default: conformance test (expected values verified against gcc, LP64)
// expect: 121
int main() { int r = 0; for (int i = 0; i < 6; i++) { switch (i) { case 0: r += 1; break; case 2: case 3: r += 10; break; case 5: r += 100; } } return r; }
