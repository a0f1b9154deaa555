/* loop: nested integer loops with arithmetic and bit operations. N = 2000. */
#ifndef N
#define N 2000
#endif

int main(void)
{
    int s = 0;
    int i, j;
    for (i = 0; i < N; i++) {
        for (j = 0; j < N; j++) {
            s = (s * 31 + (i ^ j) + (j & 7)) & 0xffffff;
        }
    }
    printf("%d\n", s);
    return 0;
}
