// array_2d_param: two-dimensional arrays passed to functions (expected values verified against gcc, LP64)
// expect: 15438
int trace(int m[][3], int n) { int i, s = 0; for (i = 0; i < n; i++) s += m[i][i]; return s; }
void transpose(int m[3][3]) { int i, j; for (i = 0; i < 3; i++) for (j = i + 1; j < 3; j++) { int t = m[i][j]; m[i][j] = m[j][i]; m[j][i] = t; } }
int main() {
    int m[3][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
    transpose(m);
    return trace(m, 3) * 1000 + m[0][1] * 100 + m[2][0] * 10 + m[1][2];
}
