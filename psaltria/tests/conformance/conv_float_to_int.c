// conv_float_to_int: float to integer conversion truncates toward zero (expected values verified against gcc, LP64)
// expect: 13002
int main() {
    double d[6] = {2.9, -2.9, 0.5, -0.5, 1e9, -1e9};
    int i, r = 0;
    for (i = 0; i < 6; i++) r += (int)d[i];
    r += (int)3.99f * 1000;
    r += (unsigned char)250.7 == 250;
    r += (long)-7.5 == -7;
    unsigned u = (unsigned)3e9;
    r += (u == 3000000000u) * 10000;
    r += (int)(float)16777217 - 16777216;
    return r;
}
