// union_type_pun: union of float and int bits, bytes of an int (expected values verified against gcc, LP64)
// expect: 11431411
union FI { float f; unsigned int u; };
union BI { unsigned char b[4]; int i; };
int main() {
    union FI x;
    union BI y;
    x.f = 1.0f;
    int r = x.u == 0x3f800000u;
    x.u = 0x40490fdbu;
    r += (int)(x.f * 1000) * 10;
    y.i = 0x01020304;
    r += y.b[0] * 100000 + y.b[3] * 1000000;
    y.b[1] = 0;
    r += (y.i == 0x01020004) * 10000000;
    return r;
}
