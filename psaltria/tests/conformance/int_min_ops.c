// int_min_ops: conformance test (expected values verified against gcc, LP64)
// expect: 4
int main() { int m = -2147483647 - 1; int r = 0; r += (unsigned)m - 1 == 2147483647u; r += -(unsigned)m == (unsigned)m; r += m / 2 == -1073741824; unsigned int um = m; r += um == 2147483648u; return r; }
