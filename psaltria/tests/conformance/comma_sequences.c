// comma_sequences: comma operator in for loops, arguments and conditions (expected values verified against gcc, LP64)
// expect: 105032
int add(int a, int b) { return a + b; }
int main() {
    int i, j, r = 0, x;
    for (i = 0, j = 10; i < j; i++, j--) r += j - i;
    x = (r++, r++, r);
    r = add((x, 2), 3) * 1000 + r;
    while (x = x - 1, x > 30) r += 100000;
    return r;
}
