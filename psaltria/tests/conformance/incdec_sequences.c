// incdec_sequences: pre/post increment and decrement in well-defined sequences (expected values verified against gcc, LP64)
// expect: 323755587
int main() {
    int i = 5, j, k, r = 0;
    int a[5] = {10, 20, 30, 40, 50};
    int *p = a;
    j = i++;
    k = ++i;
    r += j * 100 + k * 10 + i;
    j = i--;
    k = --i;
    r += (j * 100 + k * 10 + i) * 1000;
    r += *p++;
    r += *++p * 100000;
    r += ++*p * 0;
    r += (*p)++ * 0;
    r += a[2] * 10000000;
    return r;
}
