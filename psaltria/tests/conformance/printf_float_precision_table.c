// printf_float_precision_table: table of values printed with several float formats (expected values verified against gcc, LP64)
// expect: 0
// expect-output:    0.500|  5.00e-01|0.5
// expect-output:    1.250|  1.25e+00|1.25
// expect-output:   -7.125| -7.12e+00|-7.125
// expect-output: 1234.568|  1.23e+03|1234.57
// expect-output:    0.001|  1.00e-03|0.001
// expect-output:    0.000|  1.00e-07|1e-07
// expect-output: 0.333333343 0.333333333
#include <stdio.h>
int main() {
    double v[6] = {0.5, 1.25, -7.125, 1234.5678, 0.001, 1e-7};
    int i;
    for (i = 0; i < 6; i++) printf("%8.3f|%10.2e|%g\n", v[i], v[i], v[i]);
    float f = 1.0f / 3.0f;
    printf("%.9f %.9f\n", f, 1.0 / 3.0);
    return 0;
}
