// pp_function_like_without_args: a function-like macro name without ( is not expanded (expected values verified against gcc, LP64)
// expect: 937
int max(int a, int b) { return a > b ? a : b; }
#define max(a, b) ((a) > (b) ? (b) : (a))
int main() {
    int (*f)(int, int) = max;
    return max(3, 7) * 10 + f(3, 7) + (max)(1, 9) * 100;
}
