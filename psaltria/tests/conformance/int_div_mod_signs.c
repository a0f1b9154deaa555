// int_div_mod_signs: integer division and remainder with negative operands (expected values verified against gcc, LP64)
// expect: 82286466
int main() {
    int a[8] = {7 / 2, -7 / 2, 7 / -2, -7 / -2, 7 % 3, -7 % 3, 7 % -3, -7 % -3};
    int i, r = 0;
    for (i = 0; i < 8; i++) r = r * 10 + (a[i] + 5);
    long b = -9000000000L / 7, c = -9000000000L % 7;
    return r + (b == -1285714285L) + (c == -5);
}
