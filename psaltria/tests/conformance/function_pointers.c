// function_pointers: conformance test (expected values verified against gcc, LP64)
// expect: 4205
int add(int a, int b) { return a + b; } int mul(int a, int b) { return a * b; } int apply(int (*f)(int, int), int x, int y) { return f(x, y); } int main() { int (*ops[2])(int, int) = { add, mul }; int (*g)(int, int) = &mul; return apply(add, 2, 3) + ops[1](4, 5) * 10 + (*g)(2, 2) * 1000; }
