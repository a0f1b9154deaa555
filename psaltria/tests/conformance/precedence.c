// precedence: conformance test (expected values verified against gcc, LP64)
// expect: 10
int main() { int r = 0; r += 2 + 3 * 4 == 14; r += (2 + 3) * 4 == 20; r += 1 << 2 + 1 == 8; r += (5 & 3 == 3) == 1; r += 10 - 4 - 3 == 3; r += 2 * 3 % 4 == 2; r += -2 * -3 == 6; int a, b; a = b = 4; r += a + b == 8; r += 1 ? 2 : 3 ? 4 : 5; return r; }
