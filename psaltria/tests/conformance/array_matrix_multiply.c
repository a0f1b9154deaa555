// array_matrix_multiply: matrix multiplication with nested loops (expected values verified against gcc, LP64)
// expect: 539010
int main() {
    int a[3][4], b[4][2], c[3][2], i, j, k, r = 0;
    for (i = 0; i < 3; i++) for (j = 0; j < 4; j++) a[i][j] = i + j;
    for (i = 0; i < 4; i++) for (j = 0; j < 2; j++) b[i][j] = i * 2 - j;
    for (i = 0; i < 3; i++) for (j = 0; j < 2; j++) { c[i][j] = 0; for (k = 0; k < 4; k++) c[i][j] += a[i][k] * b[k][j]; }
    for (i = 0; i < 3; i++) for (j = 0; j < 2; j++) r = r * 7 + c[i][j];
    return r;
}
