/* sieve: Eratosthenes over a byte array allocated by the timed code (as the Lua version's
 * table is), repeated R times. N = 1000000. */
#ifndef N
#define N 1000000
#endif
#define R 10

#include <stdlib.h>

int sieve(char *flags, int n)
{
    int i, k, count = 0;
    for (i = 2; i <= n; i++)
        flags[i] = 1;
    for (i = 2; i <= n; i++) {
        if (flags[i]) {
            count++;
            for (k = i + i; k <= n; k += i)
                flags[k] = 0;
        }
    }
    return count;
}

int main(void)
{
    int r, total = 0;
    char *flags = malloc(N + 1);
    for (r = 0; r < R; r++)
        total += sieve(flags, N);
    free(flags);
    printf("%d\n", total);
    return 0;
}
