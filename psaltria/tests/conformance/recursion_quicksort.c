// recursion_quicksort: recursive quicksort of a pseudo-random array (expected values verified against gcc, LP64)
// expect: 1001992
void qs(int *a, int lo, int hi) {
    int i = lo, j = hi, p = a[(lo + hi) / 2];
    if (lo >= hi) return;
    while (i <= j) {
        while (a[i] < p) i++;
        while (a[j] > p) j--;
        if (i <= j) { int t = a[i]; a[i] = a[j]; a[j] = t; i++; j--; }
    }
    qs(a, lo, j);
    qs(a, i, hi);
}
int main() {
    int a[50], i, sorted = 1;
    unsigned seed = 12345;
    for (i = 0; i < 50; i++) { seed = seed * 1103515245u + 12345u; a[i] = (int)((seed >> 16) % 1000); }
    qs(a, 0, 49);
    for (i = 1; i < 50; i++) if (a[i - 1] > a[i]) sorted = 0;
    return sorted * 1000000 + a[0] * 1000 + a[49];
}
