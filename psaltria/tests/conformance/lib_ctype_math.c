// lib_ctype_math: <ctype.h> over every unsigned char and EOF, <math.h>'s ldexp, frexp and modf, <float.h> and <assert.h> (NDEBUG), checked against gcc
// expect: -1073
// expect-output: 1631566654 81 113 -1
// expect-output: 12 4.94066e-324 inf
// expect-output: 0.75 6
// expect-output: -0.5 -6
// expect-output: 0.5 -1073
// expect-output: -0.75 -3
// expect-output: 0 1e+300
// expect-output: 24 15 1024 2.22045e-16 3.40282e+38
// expect-output: 1
#include <stdio.h>
#include <ctype.h>
#include <math.h>
#include <float.h>
#define NDEBUG
#include <assert.h>

int main(void)
{
    int c, sum = 0, e;
    double whole, frac;
    for (c = -1; c < 256; c++)
    {
        sum = sum * 31 + (isalpha(c) != 0) + 2 * (isdigit(c) != 0) + 4 * (isalnum(c) != 0) +
              8 * (isspace(c) != 0) + 16 * (isupper(c) != 0) + 32 * (islower(c) != 0) +
              64 * (isprint(c) != 0) + 128 * (isgraph(c) != 0) + 256 * (ispunct(c) != 0) +
              512 * (iscntrl(c) != 0) + 1024 * (isxdigit(c) != 0) + toupper(c) + tolower(c);
    }
    printf("%d %d %d %d\n", sum, toupper('q'), tolower('Q'), toupper(EOF));
    printf("%g %g %g\n", ldexp(0.75, 4), ldexp(1.0, -1074), ldexp(1.0, 1024));
    frac = frexp(48.0, &e);
    printf("%g %d\n", frac, e);
    frac = frexp(-0.0078125, &e);
    printf("%g %d\n", frac, e);
    frac = frexp(4.9406564584124654e-324, &e);
    printf("%g %d\n", frac, e);
    frac = modf(-3.75, &whole);
    printf("%g %g\n", frac, whole);
    frac = modf(1e300, &whole);
    printf("%g %g\n", frac, whole);
    printf("%d %d %d %g %g\n", FLT_MANT_DIG, DBL_DIG, DBL_MAX_EXP, DBL_EPSILON, (double)FLT_MAX);
    printf("%d\n", 1.0 + DBL_EPSILON > 1.0 && 1.0 + DBL_EPSILON / 2 == 1.0);
    assert(1 == 2);
    return e;
}
