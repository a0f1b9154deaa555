// printf_pointer: printf %p of known addresses (expected values verified against gcc, LP64)
// expect: 0
// expect-output: 0x1000 0xdeadbeef
// expect-output: [              0x1000] [0x1000              ]
#include <stdio.h>
int main() {
    printf("%p %p\n", (void *)4096, (void *)0xdeadbeef);
    printf("[%20p] [%-20p]\n", (void *)4096, (void *)4096);
    return 0;
}
