// stdlib_setjmp_longjmp: <setjmp.h>: longjmp out of nested calls and recursion, a value of 0 read as 1, nested handlers with several jmp_bufs, a buffer set again in a loop, a jump back within one function, globals and volatile locals across the jump
// expect: 15
// expect-output: first 42 stage 1 trace 547
// expect-output: zero becomes 1
// expect-output: loop 490000
// expect-output: guarded 303 1
// expect-output: switch 15
#include <setjmp.h>
#include <stdio.h>

static jmp_buf outer, inner;
static int trace = 0;

static void deep(int n, int val)
{
    if (n == 0)
        longjmp(outer, val);
    trace = trace * 3 + n;
    deep(n - 1, val);
    trace = -1000000; /* never reached */
}

static int recurse(int n)
{
    if (n == 0)
        longjmp(inner, 7);
    return recurse(n - 1) + 1;
}

static int guarded(int n)
{
    jmp_buf here;
    volatile int tries = 0;
    int r = setjmp(here);
    if (r < 3) {
        tries++;
        if (n > 0)
            longjmp(here, r + 1);
    }
    return r * 100 + tries;
}

int main(void)
{
    volatile int stage = 0;
    int r, k, sum = 0;
    r = setjmp(outer);
    if (r == 0) {
        stage = 1;
        deep(5, 42);
    }
    printf("first %d stage %d trace %d\n", r, stage, trace);
    if (setjmp(outer) == 0)
        deep(2, 0);
    else
        printf("zero becomes 1\n");
    for (k = 0; k < 20000; k++) {
        if (setjmp(inner) == 0)
            recurse(k % 50);
        else
            sum += k % 50;
    }
    printf("loop %d\n", sum);
    printf("guarded %d %d\n", guarded(1), guarded(0));
    switch (setjmp(outer)) {
    case 0:
        stage = 10;
        longjmp(outer, 2);
    case 2:
        stage += 5;
        break;
    default:
        stage = -1;
    }
    printf("switch %d\n", stage);
    return stage + sum % 1000;
}
