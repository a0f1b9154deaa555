// compound_assign_types: compound assignment with conversions to narrow and unsigned types (expected values verified against gcc, LP64)
// expect: 35102462
int main() {
    unsigned char uc = 200;
    signed char sc = 100;
    unsigned u = 5;
    int i = -3;
    double d = 10;
    short s = 1;
    uc += 100;
    sc += 100;
    u -= 10;
    i *= -2.5;
    d /= 4;
    s <<= 15;
    uc >>= 1;
    i %= 4;
    return uc + sc * 10 + (u == 4294967291u) * 100000 + i * 1000 + (int)(d * 10) * 1000000 + (s == -32768) * 10000000;
}
