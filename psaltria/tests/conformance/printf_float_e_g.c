// printf_float_e_g: printf %e %E %g %G (expected values verified against gcc, LP64)
// expect: 0
// expect-output: 1.234568e+04 1.230000e-04 0.000000e+00 -1.500000E-300
// expect-output: [9.99e+00] [   1.234e+03] [5.0E-01     ] [+5e+00]
// expect-output: 100000 1e+06 0.0001 1e-05 123.456 0.333333
// expect-output: 1E-10 0 -2.5 3.14 0.6666666667 1.00000
// expect-output: [       1.5] [2.25      ] [-000000003] [1e+02] [1e+100]
#include <stdio.h>
int main() {
    printf("%e %e %e %E\n", 12345.678, 0.000123, 0.0, -1.5e-300);
    printf("[%.2e] [%12.3e] [%-12.1E] [%+.0e]\n", 9.995, 1234.5, 0.5, 5.0);
    printf("%g %g %g %g %g %g\n", 100000.0, 1000000.0, 0.0001, 0.00001, 123.456, 1.0 / 3.0);
    printf("%G %g %g %.3g %.10g %#g\n", 1e-10, 0.0, -2.5, 3.14159, 2.0 / 3.0, 1.0);
    printf("[%10g] [%-10g] [%010g] [%.0g] [%g]\n", 1.5, 2.25, -3.0, 123.0, 1e100);
    return 0;
}
