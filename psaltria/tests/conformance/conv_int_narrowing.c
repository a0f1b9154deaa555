// conv_int_narrowing: integer narrowing conversions keep the low bits (expected values verified against gcc, LP64)
// expect: 255
int main() {
    int r = 0;
    long big = 0x123456789ABCDEFL;
    r += (int)big == (int)0x89ABCDEF;
    r += ((short)big == (short)0xCDEF) * 2;
    r += ((signed char)big == (signed char)0xEF) * 4;
    r += ((unsigned short)-1 == 65535) * 8;
    r += ((short)32768 == -32768) * 16;
    r += ((unsigned)big == 0x89ABCDEFu) * 32;
    char c = 1000;
    short s = -70000;
    r += (c == -24) * 64 + (s == -4464) * 128;
    return r;
}
