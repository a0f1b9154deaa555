// conv_signed_unsigned_mix: usual arithmetic conversions between int, unsigned, long, unsigned long (expected values verified against gcc, LP64)
// expect: 1023
int main() {
    int r = 0;
    unsigned u = 1;
    long l = -1;
    unsigned long ul = 1;
    r += (-1 < u) == 0;
    r += (l < u) * 2;
    r += ((-1 < ul) == 0) * 4;
    r += (sizeof(u + l) == 8) * 8;
    r += ((u - 2) > 0) * 16;
    r += ((u - 2) == 4294967295u) * 32;
    r += ((long)(u - 2) == 4294967295L) * 64;
    r += ((l + u) == 0) * 128;
    r += ((int)(-5 / 2u) == 2147483645) * 256;
    r += ((-5 % 3u) == 2) * 512;
    return r;
}
