// fnptr_callback_sort: insertion sort with comparator callbacks (expected values verified against gcc, LP64)
// expect: 123451234
int asc(int a, int b) { return a - b; }
int desc(int a, int b) { return b - a; }
int absc(int a, int b) { return (a < 0 ? -a : a) - (b < 0 ? -b : b); }
void sort(int *v, int n, int (*cmp)(int, int)) {
    int i, j;
    for (i = 1; i < n; i++) {
        int x = v[i];
        for (j = i - 1; j >= 0 && cmp(v[j], x) > 0; j--) v[j + 1] = v[j];
        v[j + 1] = x;
    }
}
int digits(int *v, int n) { int r = 0, i; for (i = 0; i < n; i++) r = r * 10 + (v[i] < 0 ? -v[i] : v[i]); return r; }
int main() {
    int a[5] = {3, -1, 4, -5, 2};
    int r;
    sort(a, 5, asc); r = digits(a, 5) % 1000;
    sort(a, 5, desc); r += (a[0] == 4) * 1000;
    sort(a, 5, absc); r += digits(a, 5) * 10000 / 10000 * 10000;
    return r;
}
