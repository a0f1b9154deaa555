/* sieve: Eratosthenes over a byte array, repeated R times. N = 1000000. */
#ifndef N
#define N 1000000
#endif
#define R 2

char flags[N + 1];

int sieve(int n)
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
    for (r = 0; r < R; r++)
        total += sieve(N);
    printf("%d\n", total);
    return 0;
}
