// conv_uchar_promotion: unsigned char and short promote to int before arithmetic (expected values verified against gcc, LP64)
// expect: 511
int main() {
    unsigned char a = 200, b = 100;
    unsigned short s = 65535;
    int r = 0;
    r += (a + b == 300);
    r += (a * b == 20000) * 2;
    r += (~a == -201) * 4;
    r += (s + 1 == 65536) * 8;
    r += ((unsigned char)(a + b) == 44) * 16;
    r += (-a == -200) * 32;
    r += (sizeof(a + b) == 4) * 64;
    r += (sizeof(+a) == 4) * 128;
    r += (sizeof(a) == 1) * 256;
    return r;
}
