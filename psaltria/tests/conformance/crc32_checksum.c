// crc32_checksum: bitwise CRC-32 of a string (expected values verified against gcc, LP64)
// expect: 738169
unsigned crc32(const char *s) {
    unsigned c = 0xFFFFFFFFu;
    int k;
    while (*s) {
        c ^= (unsigned char)*s++;
        for (k = 0; k < 8; k++) c = c & 1 ? (c >> 1) ^ 0xEDB88320u : c >> 1;
    }
    return ~c;
}
int main() { return (int)(crc32("The quick brown fox jumps over the lazy dog") % 1000000); }
