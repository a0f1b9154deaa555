// printf_unsigned_radix: printf %u %x %X %o with # and 0 flags (expected values verified against gcc, LP64)
// expect: 0
// expect-output: 3735928559 deadbeef DEADBEEF 10
// expect-output: [0xff] [0XFF] [010] [0] [0]
// expect-output: [0000beef] [BEEF    ] [0x0000beef] [000f] [    0010]
// expect-output: 18446744073709551615 123456789abcdef 1777 4294967295
// expect-output: 1 2345 1 ff
#include <stdio.h>
int main() {
    unsigned u = 3735928559u;
    printf("%u %x %X %o\n", u, u, u, 8u);
    printf("[%#x] [%#X] [%#o] [%#x] [%#o]\n", 255, 255, 8, 0, 0);
    printf("[%08x] [%-8X] [%#010x] [%.4x] [%8.4o]\n", 0xbeef, 0xbeef, 0xbeef, 0xf, 8);
    printf("%lu %lx %lo %u\n", 18446744073709551615UL, 0x123456789abcdefUL, 01777UL, -1);
    printf("%hu %hx %hhu %hhx\n", 65537, 0x12345, 257, 0x1ff);
    return 0;
}
