/* math.h -- psaltria built-in header: these functions are VM intrinsics. */
#ifndef _PSALTRIA_MATH_H
#define _PSALTRIA_MATH_H
#define M_PI 3.14159265358979323846
#define M_E 2.7182818284590452354
#define HUGE_VAL (1.0/0.0)
double sin(double x);
double cos(double x);
double tan(double x);
double asin(double x);
double acos(double x);
double atan(double x);
double atan2(double y, double x);
double sinh(double x);
double cosh(double x);
double tanh(double x);
double sqrt(double x);
double pow(double x, double y);
double exp(double x);
double log(double x);
double log10(double x);
double floor(double x);
double ceil(double x);
double fabs(double x);
double fmod(double x, double y);
double ldexp(double x, int e);
double frexp(double x, int *e);
double modf(double x, double *whole);
/* C99 */
float ldexpf(float x, int e);
float expf(float x);
float logf(float x);
double round(double x);
float roundf(float x);
double trunc(double x);
float truncf(float x);
double rint(double x);
double fmin(double x, double y);
double fmax(double x, double y);
float fminf(float x, float y);
float fmaxf(float x, float y);
double fdim(double x, double y);
double hypot(double x, double y);
float hypotf(float x, float y);
double cbrt(double x);
double log2(double x);
double exp2(double x);
double log1p(double x);
double expm1(double x);
double copysign(double x, double y);
double fma(double x, double y, double z);
#define INFINITY (1.0f/0.0f)
#define NAN (0.0f/0.0f)
float sinf(float x);
float cosf(float x);
float tanf(float x);
float sqrtf(float x);
float fabsf(float x);
float floorf(float x);
float ceilf(float x);
float powf(float x, float y);
float atan2f(float y, float x);
float fmodf(float x, float y);
#endif
