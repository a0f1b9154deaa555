// pp_if_arithmetic: #if with arithmetic, shifts, ternary, comparisons, char constants (expected values verified against gcc, LP64)
// expect: 15
#define A 10
#define B (A * 3)
#if B - 30
#error wrong
#endif
#if (1 << 4) == 16 && (A > 5 ? 1 : 0) && 'a' == 97 && -1 < 0 && (7 % 3 == 1) && ~0 == -1
int ok1 = 1;
#else
int ok1 = 0;
#endif
#if 0x10 + 010 == 24 && !0 && (2 || 1/0)
int ok2 = 2;
#else
int ok2 = 0;
#endif
#if UNDEFINED_NAME == 0 && UNDEFINED_NAME + 1 == 1
int ok3 = 4;
#else
int ok3 = 0;
#endif
#if (A, B) == 30
int ok4 = 8;
#else
int ok4 = 0;
#endif
int main() { return ok1 + ok2 + ok3 + ok4; }
