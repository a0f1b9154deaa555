// pp_function_macros: conformance test (expected values verified against gcc, LP64)
// expect: 52
#define SQ(x) ((x) * (x))
#define ADD3(a, b, c) ((a) + (b) + (c))
#define UM_UNIT_M(x) ((float)(x))
#define CALL(f, v) f(v)
int main() { return SQ(3 + 1) + ADD3(1, SQ(2), 3) + (int)(UM_UNIT_M(2) * 1.5f) + CALL(SQ, 5); }
