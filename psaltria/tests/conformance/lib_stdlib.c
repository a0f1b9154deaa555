// lib_stdlib: <stdlib.h> conversions (atoi, atol, atof, strtol, strtoul, strtod), div/ldiv, qsort and bsearch, checked against gcc
// expect: 500
// expect-output: -123 7 0
// expect-output: 9000000000
// expect-output: 350 -0.125
// expect-output: 31 z
// expect-output: 511 16 35
// expect-output: 0 1
// expect-output: 9223372036854775807 -9223372036854775808
// expect-output: 4294967296 18446744073709551615
// expect-output: 0.10000000000000001 []
// expect-output: -0.0025 [xyz]
// expect-output: inf inf
// expect-output: -3 -2 100000000000 7
// expect-output: -500 -7 -7 0 3 4 5 6 19 42 88 1000 
// expect-output: 8
// expect-output: 1
// expect-output: c a d b 
#include <stdio.h>
#include <stdlib.h>

static int by_value(const void *a, const void *b)
{
    int x = *(const int *)a, y = *(const int *)b;
    return x < y ? -1 : x > y;
}

struct item { char name[8]; double w; };

static int by_weight_desc(const void *a, const void *b)
{
    double x = ((const struct item *)a)->w, y = ((const struct item *)b)->w;
    return x < y ? 1 : x > y ? -1 : 0;
}

int main(void)
{
    char *end;
    int v[12] = {42, -7, 19, 0, 88, -7, 3, 1000, -500, 6, 5, 4};
    int key = 19, *found;
    struct item items[4] = {{"a", 2.5}, {"b", -1.0}, {"c", 9.75}, {"d", 0.0}};
    div_t q = div(-17, 5);
    ldiv_t lq = ldiv(1000000000007L, 10L);
    int i;
    printf("%d %d %d\n", atoi("  -123abc"), atoi("+7"), atoi("x"));
    printf("%ld\n", atol("9000000000"));
    printf("%g %g\n", atof("3.5e2"), atof("-0.125"));
    printf("%ld ", strtol("0x1Fz", &end, 16));
    printf("%s\n", end);
    printf("%ld %ld %ld\n", strtol("0777", NULL, 0), strtol("0x10", NULL, 0), strtol("z", NULL, 36));
    printf("%ld ", strtol("   ", &end, 10));
    printf("%d\n", *end == ' ');
    printf("%ld %ld\n", strtol("99999999999999999999", NULL, 10), strtol("-99999999999999999999", NULL, 10));
    printf("%lu %lu\n", strtoul("4294967296", NULL, 10), strtoul("-1", NULL, 10));
    printf("%.17g ", strtod("0.1", &end));
    printf("[%s]\n", end);
    printf("%g ", strtod(" -2.5e-3xyz", &end));
    printf("[%s]\n", end);
    printf("%g %g\n", strtod("1e400", NULL), strtod("inf", NULL));
    printf("%d %d %ld %ld\n", q.quot, q.rem, lq.quot, lq.rem);
    qsort(v, 12, sizeof v[0], by_value);
    for (i = 0; i < 12; i++)
        printf("%d ", v[i]);
    printf("\n");
    found = (int *)bsearch(&key, v, 12, sizeof v[0], by_value);
    printf("%d\n", found ? (int)(found - v) : -1);
    key = 2;
    printf("%d\n", bsearch(&key, v, 12, sizeof v[0], by_value) == NULL);
    qsort(items, 4, sizeof items[0], by_weight_desc);
    for (i = 0; i < 4; i++)
        printf("%s ", items[i].name);
    printf("\n");
    qsort(v, 0, sizeof v[0], by_value);
    return v[0] + v[11];
}
