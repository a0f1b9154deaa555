// recursion_fib: conformance test (expected values verified against gcc, LP64)
// expect: 6765
int fib(int n) { return n < 2 ? n : fib(n - 1) + fib(n - 2); } int main() { return fib(20); }
