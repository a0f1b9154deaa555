// array_3d_init_partial: three-dimensional array with partial initialisers (expected values verified against gcc, LP64)
// expect: 3822394
int g[2][2][3] = {{{1, 2, 3}, {4}}, {{5, 6}}};
int main() {
    int l[2][3][2] = {{{1}, {2, 3}}, {{4, 5}, {6}, {7, 8}}};
    int i, j, k, s = 0, t = 0;
    for (i = 0; i < 2; i++) for (j = 0; j < 2; j++) for (k = 0; k < 3; k++) s = s * 3 % 1000003 + g[i][j][k];
    for (i = 0; i < 2; i++) for (j = 0; j < 3; j++) for (k = 0; k < 2; k++) t = t * 3 % 1000003 + l[i][j][k];
    return s * 10 + t % 10 + (int)sizeof(l) * 0;
}
