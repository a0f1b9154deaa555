// typedef_function_pointer: typedef of function pointer types and function types (expected values verified against gcc, LP64)
// expect: 1641
typedef int (*binop)(int, int);
typedef int unop(int);
int add(int a, int b) { return a + b; }
int sub(int a, int b) { return a - b; }
int sq(int a) { return a * a; }
int fold(binop f, int *v, int n) { int acc = v[0]; int i; for (i = 1; i < n; i++) acc = f(acc, v[i]); return acc; }
int main() {
    int v[4] = {10, 3, 2, 1};
    binop ops[2] = {add, sub};
    unop *u = sq;
    return fold(ops[0], v, 4) * 100 + fold(ops[1], v, 4) * 10 + u(3) / 9;
}
