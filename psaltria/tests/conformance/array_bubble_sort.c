// array_bubble_sort: conformance test (expected values verified against gcc, LP64)
// expect: 1023
int main() { int a[] = { 9, 3, 7, 1, 8, 2, 6, 4, 5, 0 }; int n = 10; for (int i = 0; i < n; i++) for (int j = 0; j + 1 < n - i; j++) if (a[j] > a[j + 1]) { int t = a[j]; a[j] = a[j + 1]; a[j + 1] = t; } int r = 0; for (int i = 0; i < n; i++) r = r * 2 + (a[i] == i); return r; }
