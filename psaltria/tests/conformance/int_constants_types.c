// int_constants_types: types of integer constants: decimal, hex, suffixes (expected values verified against gcc, LP64)
// expect: 16383
int main() {
    int r = 0;
    r += sizeof(2147483647) == 4;
    r += (sizeof(2147483648) == 8) * 2;
    r += (sizeof(0x7FFFFFFF) == 4) * 4;
    r += (sizeof(0xFFFFFFFF) == 4) * 8;
    r += (sizeof(0x100000000) == 8) * 16;
    r += (sizeof(1L) == 8) * 32;
    r += (sizeof(1U) == 4) * 64;
    r += (sizeof(1UL) == 8) * 128;
    r += (sizeof('a') == 4) * 256;
    r += (0xFFFFFFFF > 0) * 512;
    r += (-0x80000000 > 0) * 1024;
    r += (-2147483648 < 0) * 2048;
    r += (sizeof(1.0f) == 4) * 4096 + (sizeof(1.0) == 8) * 8192;
    return r;
}
