// pp_conditionals: conformance test (expected values verified against gcc, LP64)
// expect: 2221
#define A 1
#define B 0
#if A && !B
int x = 1;
#else
int x = 2;
#endif
#ifdef C
int y = 10;
#elif defined(A) && A + 1 == 2
int y = 20;
#else
int y = 30;
#endif
#ifndef B
int z = 100;
#else
int z = 200;
#endif
#if 0
#error not here
#endif
#undef A
#ifdef A
int w = 1000;
#else
int w = 2000;
#endif
int main() { return x + y + z + w; }
