// compound_assign: conformance test (expected values verified against gcc, LP64)
// expect: 11
int main() { int x = 10; x += 5; x -= 3; x *= 4; x /= 6; x %= 5; x <<= 3; x >>= 1; x |= 1; x &= 13; x ^= 6; return x; }
