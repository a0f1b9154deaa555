// while_loop: conformance test (expected values verified against gcc, LP64)
// expect: 111
int main() { int n = 27, steps = 0; while (n != 1) { if (n % 2) n = 3 * n + 1; else n /= 2; steps++; } return steps; }
