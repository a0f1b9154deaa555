// string_escapes_all: all simple, octal and hex escape sequences (expected values verified against gcc, LP64)
// expect: 7839033
int main() {
    const char *s = "\a\b\f\n\r\t\v\\\"\'\?";
    int r = 0, i;
    for (i = 0; s[i]; i++) r = r * 3 + s[i];
    r += "\0abc"[2] + "\1234"[1] * 1000 + "\x41G"[1] * 100000;
    r += (sizeof("\0abc") == 5) + "\777"[0] * 0;
    return r;
}
