// conv_unsigned_wrap_ops: unsigned wrap-around in +, -, *, negation and shifts (expected values verified against gcc, LP64)
// expect: 255
int main() {
    unsigned a = 4000000000u;
    unsigned b = a + a;
    unsigned c = 0u - 1u;
    unsigned d = a * 3u;
    unsigned e = -a;
    unsigned long f = 0UL - 1;
    unsigned short g = 0;
    g--;
    unsigned char h = 255;
    h += 2;
    return (b == 3705032704u) + (c == 4294967295u) * 2 + (d == 3410065408u) * 4 + (e == 294967296u) * 8
         + (f == 18446744073709551615UL) * 16 + (g == 65535) * 32 + (h == 1) * 64 + ((a << 1) == b) * 128;
}
