// array_3d: conformance test (expected values verified against gcc, LP64)
// expect: 623
int main() { int a[2][3][4]; int n = 0; for (int i = 0; i < 2; i++) for (int j = 0; j < 3; j++) for (int k = 0; k < 4; k++) a[i][j][k] = n++; return a[1][2][3] + a[0][1][2] * 100; }
