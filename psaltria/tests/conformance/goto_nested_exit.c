// goto_nested_exit: goto out of nested loops and into a cleanup label (expected values verified against gcc, LP64)
// expect: 1230
int find(int m[4][4], int target, int *ri, int *ci) {
    int i, j;
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            if (m[i][j] == target) goto found;
    return 0;
found:
    *ri = i; *ci = j;
    return 1;
}
int main() {
    int m[4][4], i, j, r = 0, ri = -1, ci = -1;
    for (i = 0; i < 4; i++) for (j = 0; j < 4; j++) m[i][j] = i * 4 + j;
    r += find(m, 11, &ri, &ci) * 1000 + ri * 100 + ci * 10;
    r += find(m, 99, &ri, &ci);
    return r;
}
