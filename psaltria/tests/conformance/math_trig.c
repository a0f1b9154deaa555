// math_trig: sin cos tan asin acos atan atan2 (expected values verified against gcc, LP64)
// expect: 1000
// expect-output: 0.500000 0.500000 1.000000
// expect-output: 0.523599 3.141593 0.785398
// expect-output: 0.785398 -2.356194 3.141593 1.570796
// expect-output: -0.909297 -0.839072
#include <math.h>
#include <stdio.h>
int main() {
    double pi = 3.14159265358979323846;
    printf("%.6f %.6f %.6f\n", sin(pi / 6), cos(pi / 3), tan(pi / 4));
    printf("%.6f %.6f %.6f\n", asin(0.5), acos(-1.0), atan(1.0));
    printf("%.6f %.6f %.6f %.6f\n", atan2(1.0, 1.0), atan2(-1.0, -1.0), atan2(0.0, -1.0), atan2(1.0, 0.0));
    printf("%.6f %.6f\n", sin(-2.0), cos(10.0));
    return (int)(sin(pi / 2) * 1000 + 0.5);
}
