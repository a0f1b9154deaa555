// pp_if_unsigned: #if arithmetic uses uintmax_t when an operand is unsigned (expected values verified against gcc, LP64)
// expect: 54321
#if -1 > 0u
int a = 1;
#else
int a = 0;
#endif
#if -1 > 0
int b = 10;
#else
int b = 20;
#endif
#if 0xFFFFFFFFFFFFFFFF == -1 && 18446744073709551615u / 2 == 9223372036854775807
int c = 300;
#else
int c = 0;
#endif
#if (-1 >> 1) == -1 && (-1u >> 63) == 1
int d = 4000;
#else
int d = 0;
#endif
#if 1 ? 2 : (1 / 0)
int e = 50000;
#endif
int main() { return a + b + c + d + e; }
