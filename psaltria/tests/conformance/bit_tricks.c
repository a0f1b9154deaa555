// bit_tricks: popcount, bit reversal, power-of-two tests with unsigned ops (expected values verified against gcc, LP64)
// expect: 1113216
int popcount(unsigned x) { int n = 0; while (x) { x &= x - 1; n++; } return n; }
unsigned rev(unsigned x) { unsigned r = 0; int i; for (i = 0; i < 32; i++) { r = (r << 1) | (x & 1); x >>= 1; } return r; }
int main() {
    int r = popcount(0xF0F0F0F0u) + popcount(0) * 100 + popcount(0xFFFFFFFFu) * 100;
    r += (rev(1) == 0x80000000u) * 10000;
    r += ((64 & 63) == 0) * 100000 + ((96 & 95) != 0) * 1000000;
    return r;
}
