// ternary_nested: conformance test (expected values verified against gcc, LP64)
// expect: 2099
int cls(int x) { return x < 0 ? -1 : x == 0 ? 0 : x < 10 ? 1 : 2; } int main() { return cls(-5) + cls(0) * 10 + cls(5) * 100 + cls(50) * 1000; }
