// decl_mixed_stmts: conformance test (expected values verified against gcc, LP64)
// expect: 1014
int main() { int a = 1; a *= 3; int b = a + 1; for (int i = 0; i < 2; i++) { int c = i * b; a += c; } int d = a; { int a = 1000; d += a; } return d + a; }
