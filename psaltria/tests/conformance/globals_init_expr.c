// globals_init_expr: conformance test (expected values verified against gcc, LP64)
// expect: 171
int a = 3 * 4 + 1; double d = 1.0 / 4; unsigned u = -1; char c = 'x' + 1; int arr[3] = { 1 << 3, sizeof(double), -5 }; int main() { return a + (int)(d * 100) + (u == 4294967295u) + c + arr[0] + arr[1] + arr[2]; }
