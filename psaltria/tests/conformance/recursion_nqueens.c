// recursion_nqueens: eight queens by backtracking (expected values verified against gcc, LP64)
// expect: 9204
int cols[8];
int ok(int row, int c) {
    int i;
    for (i = 0; i < row; i++) {
        int d = cols[i] - c;
        if (d == 0 || d == row - i || d == i - row) return 0;
    }
    return 1;
}
int solve(int row, int n) {
    int c, count = 0;
    if (row == n) return 1;
    for (c = 0; c < n; c++)
        if (ok(row, c)) { cols[row] = c; count += solve(row + 1, n); }
    return count;
}
int main() { return solve(0, 8) * 100 + solve(0, 6); }
