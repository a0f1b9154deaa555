// variable_length_arrays: C99 variable length arrays as locals — sizeof of the size given, a loop and a goto loop over them in constant memory, recursion, a constant inner dimension, a parameter's decaying to a pointer, and a pointer to one kept across the block
// expect: 5
// expect-output: 0 5050
// expect-output: 23 48 10 40
// expect-output: 1000 10
#include <stdio.h>
#include <string.h>

static int depth(int n)
{
    char buf[n + 1];
    memset(buf, 'x', n);
    buf[n] = 0;
    if (n == 0)
        return 0;
    return (int)strlen(buf) + depth(n - 1);
}

static int sum(int n, int v[n])
{
    int i, s = 0;
    for (i = 0; i < n; i++)
        s += v[i];
    return s;
}

int main(void)
{
    int i, j, total = 0;
    long count = 5;
    /* 100 000 arrays of up to 64 ints and 8 doubles: the memory of one at a time. */
    for (i = 0; i < 100000; i++) {
        int a[i % 64 + 1];
        double d[i % 7 + 2];
        a[i % 64] = i;
        d[0] = i;
        total += a[i % 64] - (int)d[0] + (int)(sizeof a / sizeof a[0]) - (i % 64 + 1);
        total += (int)sizeof d - 8 * (i % 7 + 2);
    }
    printf("%d %d\n", total, depth(100));
    {
        int n = 3, m, c;
        int grid[n][4];
        short s[count];
        for (m = 0; m < n; m++)
            for (c = 0; c < 4; c++)
                grid[m][c] = m * 10 + c;
        for (m = 0; m < count; m++)
            s[m] = (short)(m + 1);
        total += s[4];
        printf("%d %d %d %d\n", grid[2][3], (int)sizeof grid, (int)sizeof s, sum(3, grid[2]) - grid[2][3]);
    }
    /* Growing to 4 000 bytes, 1 000 times over: 2 MB in all, in a memory of 1 MB. */
    j = 0;
again:
    {
        int k[j + 1];
        k[j] = j;
        if (++j < 1000)
            goto again;
    }
    {
        int w[4] = {1, 2, 3, 4};
        int n = 4;
        int copy[n];
        memcpy(copy, w, sizeof copy);
        printf("%d %d\n", j, sum(n, copy));
    }
    return total;
}
