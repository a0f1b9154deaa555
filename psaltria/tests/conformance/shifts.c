// shifts: conformance test (expected values verified against gcc, LP64)
// expect: 5
int main() { int r = 0; r += (1 << 10) == 1024; r += (-16 >> 2) == -4; r += (0x80000000u >> 31) == 1; unsigned char c = 0xF0; r += (c << 4) == 0xF00; long l = 1L << 40; r += (l >> 38) == 4; return r; }
