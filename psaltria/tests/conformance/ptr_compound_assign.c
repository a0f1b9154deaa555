// ptr_compound_assign: compound assignment and ++/-- on pointers (expected values verified against gcc, LP64)
// expect: 44535
int main() {
    long a[8] = {0, 1, 2, 3, 4, 5, 6, 7};
    long *p = a;
    int r = 0;
    p += 5; r += *p;
    p -= 2; r += *p * 10;
    p++; ++p; r += *p * 100;
    p--; r += *p * 1000;
    r += (int)(p - a) * 10000;
    return r;
}
