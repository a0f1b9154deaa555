// array_of_pointers_rows: array of pointers to rows (jagged array) (expected values verified against gcc, LP64)
// expect: 100120
int r0[1] = {1}, r1[2] = {2, 3}, r2[3] = {4, 5, 6};
int *rows[3] = {r0, r1, r2};
int lens[3] = {1, 2, 3};
int main() {
    int i, j, s = 0;
    for (i = 0; i < 3; i++) for (j = 0; j < lens[i]; j++) s = s * 2 + rows[i][j];
    rows[1][1] = 100;
    return s + r1[1] * 1000;
}
