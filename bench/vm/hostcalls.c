/* hostcalls: a tabula-like kernel that spends its time calling into the host, as tabulae call
 * ALI: per step two host functions (`host_abs`, `host_max`, provided by the embedder: in Lua the
 * C functions `math.abs` and `math.max`). N = 2000000 steps. */
#ifndef N
#define N 2000000
#endif

int host_abs(int a);
int host_max(int a, int b);

int main(void)
{
    long sum = 0;
    int i;
    for (i = 0; i < N; i++) {
        int x = i % 1000 * 7919 % 1000 - 500;
        sum += host_max(host_abs(x), i & 255);
    }
    printf("%ld\n", sum);
    return 0;
}
