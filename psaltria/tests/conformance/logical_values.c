// logical_values: logical operators yield 0 or 1 and short-circuit side effects (expected values verified against gcc, LP64)
// expect: 3259
int n = 0;
int t() { n++; return 1; }
int f() { n += 10; return 0; }
int main() {
    int r = 0;
    r += (5 && 3) + (0 || -2) * 2 + !7 * 4 + !!9 * 8;
    if (f() && t()) r += 1000;
    if (t() || f()) r += 16;
    r += (f() || f() || t()) * 32;
    return r + n * 100;
}
