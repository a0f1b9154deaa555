// ptr_subscript_all_types: p[i] and *(p + i) through pointers of every scalar type (the fused pointer-subscript accesses): negative and char/short indices, sign and zero extension, stores and compound assignment through them, a pointer into the middle of a heap block
// expect: 814455
#include <stdlib.h>
int main() {
    signed char *sc = malloc(8);
    unsigned char *uc = malloc(8);
    short *ss = malloc(16);
    unsigned short *us = malloc(16);
    int *si = malloc(32);
    unsigned *ui = malloc(32);
    long *sl = malloc(64);
    float *f = malloc(32);
    double *d = malloc(64);
    double *mid = d + 4;
    signed char ci = 3;
    short hi = -2;
    int i, r = 0;
    long acc = 0;
    for (i = 0; i < 8; i++) {
        sc[i] = (signed char)(i * 40 - 120);
        uc[i] = (unsigned char)(i * 40 + 3);
        ss[i] = (short)(i * 9000 - 30000);
        us[i] = (unsigned short)(i * 9000 + 1);
        si[i] = i * 300000000 - 1000000000;
        ui[i] = 4000000000u - (unsigned)i * 7;
        sl[i] = (long)i * -3000000000L;
        f[i] = i * 0.5f - 1.25f;
        d[i] = i * 1.5 - 2.0;
    }
    acc += sc[ci] + uc[ci] + ss[ci] + us[ci];
    acc += si[7] / 1000 + (long)(ui[5] % 1000) + sl[6] / 1000000;
    acc += (long)(f[ci] * 100) + (long)(mid[hi] * 100) + (long)(mid[-4] * 10);
    acc += *(sc + 7) + *(uc + 7) + *(ss + hi + 4) + *(us + 1);
    mid[-1] += 10.0;
    si[ci] *= 3;
    ui[hi + 3] -= 5;
    uc[0] += 250;
    sc[1] -= 100;
    acc += (long)d[3] + si[3] / 1000 + (long)(ui[1] % 10000) + uc[0] + sc[1];
    r = (int)(acc % 1000000007L);
    free(sc); free(uc); free(ss); free(us); free(si); free(ui); free(sl); free(f); free(d);
    return r;
}
