/* fib: recursive calls (call/return cost). N = 30 by default. */
#ifndef N
#define N 30
#endif

int fib(int n)
{
    if (n < 2)
        return n;
    return fib(n - 1) + fib(n - 2);
}

int main(void)
{
    printf("%d\n", fib(N));
    return 0;
}
