// nested_calls_args: conformance test (expected values verified against gcc, LP64)
// expect: 1234
int f(int a, int b, int c, int d) { return a * 1000 + b * 100 + c * 10 + d; } int g(int x) { return x + 1; } int main() { return f(g(0), g(g(0)), f(0, 0, 0, 3), g(3)); }
