// ptr_to_function_in_array: array of function pointers selected by index (expected values verified against gcc, LP64)
// expect: -34
int inc(int x) { return x + 1; }
int dbl(int x) { return x * 2; }
int neg(int x) { return -x; }
int main() {
    int (*ops[3])(int) = {inc, dbl, neg};
    int prog[6] = {0, 1, 1, 0, 2, 1};
    int i, x = 3;
    for (i = 0; i < 6; i++) x = ops[prog[i]](x);
    return x;
}
