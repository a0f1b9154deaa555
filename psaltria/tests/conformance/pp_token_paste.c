// pp_token_paste: ## pasting identifiers and numbers, paste with empty args (expected values verified against gcc, LP64)
// expect: 1233627
#define CAT(a, b) a##b
#define CAT3(a, b, c) a##b##c
#define XCAT(a, b) CAT(a, b)
#define VAR(n) var_##n
#define ONE 1
int var_1 = 10, var_2 = 20, xy = 5, ONE2 = 7;
int main() {
    int CAT(lo, cal) = 3;
    int r = VAR(1) + VAR(2) + CAT(x, y) * 100 + local * 1000;
    r += CAT3(1, 2, 3) * 10000;
    r += CAT(ONE, 2) + XCAT(ONE, 2) * 0 + CAT(, 9) * 10;
    return r;
}
