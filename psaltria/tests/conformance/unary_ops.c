// unary_ops: conformance test (expected values verified against gcc, LP64)
// expect: 94
int main() { int x = 5; int r = -x + +x + ~x + !x; unsigned u = 1; u = -u; return r + (u == 4294967295u) * 100; }
