// math_pow_exp_log: pow exp log sqrt (expected values verified against gcc, LP64)
// expect: 90
// expect-output: 1024.000000 1.414214 -8.000000 0.010000
// expect-output: 2.718282 1.000000 0.367879
// expect-output: 0.000000 2.302585 2.000000
// expect-output: 1.414214 12.000000 0.500000
#include <math.h>
#include <stdio.h>
int main() {
    printf("%.6f %.6f %.6f %.6f\n", pow(2.0, 10.0), pow(2.0, 0.5), pow(-2.0, 3.0), pow(10.0, -2.0));
    printf("%.6f %.6f %.6f\n", exp(1.0), exp(0.0), exp(-1.0));
    printf("%.6f %.6f %.6f\n", log(1.0), log(10.0), log(exp(2.0)));
    printf("%.6f %.6f %.6f\n", sqrt(2.0), sqrt(144.0), sqrt(0.25));
    return (int)pow(3, 4) + (int)sqrt(81);
}
