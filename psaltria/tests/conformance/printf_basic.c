// printf_basic: conformance test (expected values verified against gcc, LP64)
// expect: 0
// expect-output: 1 squared is 1
// expect-output: 2 squared is 4
// expect-output: 3 squared is 9
// expect-output: pi=3.142
// expect-output: [  2.50] [ab   ] [007] [bee]
#include <stdio.h>
int main() { int i; for (i = 1; i <= 3; i++) printf("%d squared is %d\n", i, i * i); printf("%s=%.3f\n", "pi", 3.14159265); printf("[%6.2f] [%-5s] [%03d] [%x]\n", 2.5, "ab", 7, 3054); return 0; }
