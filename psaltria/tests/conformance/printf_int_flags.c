// printf_int_flags: printf %d %i with widths, precision and flags (expected values verified against gcc, LP64)
// expect: 0
// expect-output: [42] [-42] [   42] [42   ] [00042] [+42] [ 42]
// expect-output: [   +7] [+7   ] [007] [    -007] [007     ] [-0000123]
// expect-output: [] [     ] [2147483647] [-2147483648]
// expect-output: [4464] [44] [-1234567890123] [9000000000]
#include <stdio.h>
int main() {
    printf("[%d] [%i] [%5d] [%-5d] [%05d] [%+d] [% d]\n", 42, -42, 42, 42, 42, 42, 42);
    printf("[%+5d] [%-+5d] [%.3d] [%8.3d] [%-8.3d] [%08d]\n", 7, 7, 7, -7, 7, -123);
    printf("[%.0d] [%5.0d] [%d] [%d]\n", 0, 0, 2147483647, -2147483647 - 1);
    printf("[%hd] [%hhd] [%ld] [%lld]\n", 70000, 300, -1234567890123L, 9000000000LL);
    return 0;
}
