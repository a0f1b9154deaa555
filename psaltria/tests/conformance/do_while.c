// do_while: conformance test (expected values verified against gcc, LP64)
// expect: 1045
int main() { int i = 0, s = 0; do { s += i; i++; } while (i < 10); do s += 1000; while (0); return s; }
