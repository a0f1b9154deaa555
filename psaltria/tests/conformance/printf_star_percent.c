// printf_star_percent: printf * width/precision and %% (expected values verified against gcc, LP64)
// expect: 0
// expect-output: [    42] [42    ] [3.14] [     2.718]
// expect-output: [1    ] [0009]
// expect-output: 100% done 50%
// expect-output: %|%|
#include <stdio.h>
int main() {
    printf("[%*d] [%-*d] [%.*f] [%*.*f]\n", 6, 42, 6, 42, 2, 3.14159, 10, 3, 2.71828);
    printf("[%*d] [%.*d]\n", -5, 1, 4, 9);
    printf("100%% done %d%%\n", 50);
    printf("%5%|%-5%|\n");
    return 0;
}
