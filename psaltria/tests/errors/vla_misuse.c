// Variable length arrays only as local variables (or parameters), first dimension only, uninitialised, never static, sized by an integer.
// expect-error: 9:7: a variable length array may only be declared as a local variable or a parameter
// expect-error: 10:18: a variable length array may only be declared as a local variable or a parameter
// expect-error: 12:16: variable length array `a` cannot be static or extern
// expect-error: 13:9: a variable length array cannot be initialized
// expect-error: 14:14: only the first dimension of a variable length array may vary (the array size is not a constant)
// expect-error: 17:11: the size of variable length array `d` has type `float`, not an integer type
int n = 4;
int g[n];
struct s { int m[n]; };
int f(int k) {
    static int a[k];
    int b[k] = { 1 };
    int (*p)[k];
    int ok[k];
    float z = 1.5f;
    int d[z];
    return ok[0];
}
int main(void) { return f(1); }
