// long_arith: conformance test (expected values verified against gcc, LP64)
// expect: 6
int main() { long a = 3000000000L; long b = a * 3; unsigned long c = 18446744073709551615UL; c += 2; long long d = -9223372036854775807LL - 1; int r = 0; r += b == 9000000000L; r += c == 1; r += d < 0; r += (unsigned long long)d - 1 > 0; r += (a >> 1) == 1500000000; r += (int)(b / 1000000) == 9000; return r; }
