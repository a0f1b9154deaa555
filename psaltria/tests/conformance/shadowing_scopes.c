// shadowing_scopes: conformance test (expected values verified against gcc, LP64)
// expect: 1232
int x = 1; int main() { int r = x; int x = 2; r = r * 10 + x; { int x = 3; r = r * 10 + x; } r = r * 10 + x; return r; }
