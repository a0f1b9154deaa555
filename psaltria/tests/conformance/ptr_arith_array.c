// ptr_arith_array: pointer arithmetic on arrays: p+i, p-q, i[p], comparisons (expected values verified against gcc, LP64)
// expect: 4154
int main() {
    int a[10];
    int *p, *q;
    int i, r = 0;
    for (i = 0; i < 10; i++) a[i] = i * i;
    p = a;
    q = &a[9];
    r += (int)(q - p);
    r += *(p + 3);
    r += 4[a];
    r += p[5] + q[-1];
    r += (p < q) + (q > p) * 2 + (p == a) * 4 + (p + 9 == q) * 8 + (p != q) * 16;
    p += 2;
    q -= 3;
    r += (int)(q - p) * 1000;
    return r;
}
