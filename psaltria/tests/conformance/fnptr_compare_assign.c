// fnptr_compare_assign: function pointer equality, null, reassignment (expected values verified against gcc, LP64)
// expect: 2127
int a(void) { return 1; }
int b(void) { return 2; }
int main() {
    int (*p)(void) = 0;
    int (*q)(void) = a;
    int r = 0;
    r += p == 0;
    p = a;
    r += (p == q) * 2;
    q = &b;
    r += (p != q) * 4;
    r += (*q)() * 10 + p() * 100;
    p = q;
    r += p() * 1000;
    return r;
}
