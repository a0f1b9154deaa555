// stdlib_malloc_reuse: many malloc/free cycles stay within memory (expected values verified against gcc, LP64)
// expect: 64800
#include <stdlib.h>
int main() {
    int round, i;
    long total = 0;
    for (round = 0; round < 200; round++) {
        int *blocks[8];
        for (i = 0; i < 8; i++) {
            blocks[i] = malloc((i + 1) * 100);
            if (!blocks[i]) return -1;
            blocks[i][0] = round + i;
        }
        for (i = 0; i < 8; i++) { total += blocks[i][0]; free(blocks[i]); }
    }
    return (int)(total % 100000);
}
