// math_intrinsics: conformance test (expected values verified against gcc, LP64)
// expect: 10557
#include <math.h>
int main() { double r = sqrt(16.0) + pow(2, 10) + floor(2.7) + ceil(2.1) + fabs(-3.5) + fmod(10, 3); r += sin(0) + cos(0) + atan2(0, 1) + exp(0) + log(1); return (int)(r * 10) + abs(-5) + (int)labs(-7L) + (int)(sqrtf(2.25f) * 100); }
