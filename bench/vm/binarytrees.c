/* binarytrees: the Benchmarks Game's allocation kernel. Trees of depth 4..N are built with
 * malloc, checked (node count) and freed; a long-lived tree of depth N stays alive meanwhile.
 * Prints the sum of every check. N = 16. */
#ifndef N
#define N 16
#endif

#include <stdlib.h>

struct node {
    struct node *left, *right;
};

static struct node *make(int depth)
{
    struct node *t = malloc(sizeof *t);
    if (depth > 0) {
        t->left = make(depth - 1);
        t->right = make(depth - 1);
    } else {
        t->left = 0;
        t->right = 0;
    }
    return t;
}

static int check(const struct node *t)
{
    if (!t->left)
        return 1;
    return 1 + check(t->left) + check(t->right);
}

static void release(struct node *t)
{
    if (t->left) {
        release(t->left);
        release(t->right);
    }
    free(t);
}

int main(void)
{
    int min_depth = 4, max_depth = N < 6 ? 6 : N, d, i;
    long total = 0;
    struct node *stretch = make(max_depth + 1), *long_lived;
    total += check(stretch);
    release(stretch);
    long_lived = make(max_depth);
    for (d = min_depth; d <= max_depth; d += 2) {
        int iterations = 1 << (max_depth - d + min_depth);
        for (i = 0; i < iterations; i++) {
            struct node *t = make(d);
            total += check(t);
            release(t);
        }
    }
    total += check(long_lived);
    release(long_lived);
    printf("%ld\n", total);
    return 0;
}
