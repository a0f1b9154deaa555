// array_2d_init: conformance test (expected values verified against gcc, LP64)
// expect: 158
int m[3][4] = { {1, 2, 3, 4}, {5, 6}, {9, 10, 11, 12} }; int main() { int s = 0; for (int i = 0; i < 3; i++) for (int j = 0; j < 4; j++) s += m[i][j] * (i + 1); return s; }
