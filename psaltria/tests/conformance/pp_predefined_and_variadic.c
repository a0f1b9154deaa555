// pp_predefined_and_variadic: conformance test (expected values verified against gcc, LP64)
// expect: 6617
#define FIRST(a, ...) a
#define REST(a, ...) __VA_ARGS__
int sum3(int a, int b, int c) { return a + b + c; }
int main() { return TEST_DEFINE + FIRST(10, 20, 30) + sum3(REST(0, 1, 2, 3)) * 100 + __LINE__ * 1000; }
