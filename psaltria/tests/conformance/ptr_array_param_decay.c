// ptr_array_param_decay: array parameters decay to pointers; sizeof inside callee (expected values verified against gcc, LP64)
// expect: 4008074
int f(int a[10]) { return (int)sizeof(a); }
int g(int *a, int n) { int s = 0; while (n--) s += *a++; return s; }
int main() {
    int v[10] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
    return f(v) * 1000 + g(v, 10) + g(v + 8, 2) * 100000 / 100000 + (int)sizeof(v) * 100000;
}
