// string_concat_sizeof: adjacent string literal concatenation, sizeof of literals and arrays (expected values verified against gcc, LP64)
// expect: 9914408
char a[] = "abc" "def";
char b[10] = "xy";
char c[3] = "xyz";
int main() {
    int r = (int)sizeof(a) + (int)sizeof(b) * 10 + (int)sizeof(c) * 100 + (int)sizeof("ab" "c") * 1000;
    r += b[5] == 0;
    r += (c[2] == 'z') * 10000;
    r += ("con" "cat")[3] * 100000;
    return r;
}
