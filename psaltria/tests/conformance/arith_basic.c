// arith_basic: conformance test (expected values verified against gcc, LP64)
// expect: 30
int main() { int a = 7, b = 3; return a*b + a/b - a%b + (a-b)*2; }
