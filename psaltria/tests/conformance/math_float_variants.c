// math_float_variants: float variants sqrtf fabsf floorf powf (expected values verified against gcc, LP64)
// expect: 79514142
#include <math.h>
int main() {
    float a = sqrtf(2.0f);
    float b = fabsf(-1.5f);
    float c = floorf(-1.5f);
    float d = powf(2.0f, 3.0f);
    return (int)(a * 10000) + (int)(b * 10) * 100000 + (int)c * 1000000 + (int)d * 10000000;
}
