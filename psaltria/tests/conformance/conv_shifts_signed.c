// conv_shifts_signed: arithmetic right shift of negatives, shifts of long and unsigned (expected values verified against gcc, LP64)
// expect: 1023
int main() {
    int r = 0;
    int n = -16;
    unsigned un = 0x80000000u;
    long ln = 1;
    r += (n >> 2) == -4;
    r += ((n >> 31) == -1) * 2;
    r += ((un >> 31) == 1) * 4;
    r += ((ln << 40) == 1099511627776L) * 8;
    r += ((1u << 31) == 2147483648u) * 16;
    r += ((-1L >> 63) == -1) * 32;
    r += ((0xFFu << 24 >> 24) == 0xFF) * 64;
    r += (((unsigned char)0xF0 << 4) == 0xF00) * 128;
    r += ((7 >> 1 << 1) == 6) * 256;
    int k = 3;
    r += ((1 << k + 1) == 16) * 512;
    return r;
}
