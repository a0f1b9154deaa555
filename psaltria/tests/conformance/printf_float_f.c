// printf_float_f: printf %f with precision, width and flags (expected values verified against gcc, LP64)
// expect: 0
// expect-output: 3.141593 -2.500000 0.000000
// expect-output: [2] [0.1] [1.00] [0.667] [0.1428571429]
// expect-output: [     3.142] [2.50      ] [+1.00] [ 1.00] [-000003.50] [+10.0     ]
// expect-output: 10000000000.000000 123456789.12 1000000000000000 0.100000
// expect-output: -0.001 0.001 3.
#include <stdio.h>
int main() {
    printf("%f %f %f\n", 3.14159265, -2.5, 0.0);
    printf("[%.0f] [%.1f] [%.2f] [%.3f] [%.10f]\n", 2.5, 0.05, 1.005, 2.0 / 3.0, 1.0 / 7.0);
    printf("[%10.3f] [%-10.2f] [%+.2f] [% .2f] [%010.2f] [%-+10.1f]\n", 3.14159, 2.5, 1.0, 1.0, -3.5, 9.99);
    printf("%f %.2f %.0f %f\n", 1e10, 123456789.125, 1e15, 0.1f);
    printf("%.3f %.3f %#.0f\n", -0.0005, 0.0005, 3.0);
    return 0;
}
