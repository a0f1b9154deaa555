// pp_undef_redefine: #undef and redefinition, macros defined later (expected values verified against gcc, LP64)
// expect: 40321
#define V 1
int a = V;
#undef V
#define V 2
int b = V;
#undef V
#ifdef V
int c = 100;
#else
int c = 3;
#endif
#define LATE() EARLY
#define EARLY 40
int d = LATE();
#undef NEVER_DEFINED
int main() { return a + b * 10 + c * 100 + d * 1000; }
