// char_signedness: plain char is signed, unsigned char wraps, hex/octal char constants (expected values verified against gcc, LP64)
// expect: 93012731
int main() {
    char c = '\xff';
    unsigned char u = '\xff';
    signed char s = '\200';
    int r = 0;
    r += c == -1;
    r += (u == 255) * 2;
    r += (s == -128) * 4;
    r += ('\377' < 0) * 8;
    r += (c < u) * 16;
    return r + (int)'\x7f' * 100 + 'ab' % 1000 * 100000;
}
