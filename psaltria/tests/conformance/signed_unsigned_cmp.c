// signed_unsigned_cmp: conformance test (expected values verified against gcc, LP64)
// expect: 14
int main() { int r = 0; if (-1 < 0u) r += 1; if (-1 > 0u) r += 2; long l = -1; if (l < 0u) r += 4; unsigned short s = 1; if (-1 < s) r += 8; return r; }
