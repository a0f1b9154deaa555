// math_floor_ceil_fabs_fmod: floor ceil fabs fmod with negative operands (expected values verified against gcc, LP64)
// expect: -36
// expect-output: 2.0 -3.0 3.0 -2.0
// expect-output: -1.0 -0.0 3.0
// expect-output: 3.25 3.25 0.00
// expect-output: 1.50 -1.50 1.50 0.10
#include <math.h>
#include <stdio.h>
int main() {
    printf("%.1f %.1f %.1f %.1f\n", floor(2.7), floor(-2.7), ceil(2.2), ceil(-2.2));
    printf("%.1f %.1f %.1f\n", floor(-0.5), ceil(-0.5), floor(3.0));
    printf("%.2f %.2f %.2f\n", fabs(-3.25), fabs(3.25), fabs(-0.0));
    printf("%.2f %.2f %.2f %.2f\n", fmod(7.5, 2.0), fmod(-7.5, 2.0), fmod(7.5, -2.0), fmod(1.0, 0.3));
    return (int)floor(-3.5) * 10 + (int)ceil(3.5);
}
