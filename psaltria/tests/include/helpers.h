#ifndef HELPERS_H
#define HELPERS_H
#define SQUARE(x) ((x) * (x))
#define MAX(a, b) ((a) > (b) ? (a) : (b))
static int helper_add(int a, int b) { return a + b; }
#endif
