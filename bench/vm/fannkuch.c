/* fannkuch: the Benchmarks Game's fannkuch-redux: every permutation of 1..N in the order of
 * its counting algorithm, the flips of each; R runs, prints the checksum and the most flips.
 * N = 9. */
#ifndef N
#define N 9
#endif
#define R 3

static int max_flips;

static int fannkuch(int n)
{
    int perm[16], perm1[16], count[16];
    int i, r = n, checksum = 0, permutations = 0;
    max_flips = 0;
    for (i = 0; i < n; i++)
        perm1[i] = i;
    for (;;) {
        int flips = 0, k;
        while (r != 1) {
            count[r - 1] = r;
            r--;
        }
        for (i = 0; i < n; i++)
            perm[i] = perm1[i];
        k = perm[0];
        while (k != 0) {
            int lo = 0, hi = k;
            while (lo < hi) {
                int t = perm[lo];
                perm[lo] = perm[hi];
                perm[hi] = t;
                lo++;
                hi--;
            }
            flips++;
            k = perm[0];
        }
        if (flips > max_flips)
            max_flips = flips;
        checksum += permutations % 2 == 0 ? flips : -flips;
        for (;;) {
            int first;
            if (r == n)
                return checksum;
            first = perm1[0];
            for (i = 0; i < r; i++)
                perm1[i] = perm1[i + 1];
            perm1[r] = first;
            count[r]--;
            if (count[r] > 0)
                break;
            r++;
        }
        permutations++;
    }
}

int main(void)
{
    int rep, checksum = 0;
    for (rep = 0; rep < R; rep++)
        checksum = fannkuch(N);
    printf("%d %d\n", checksum, max_flips);
    return 0;
}
