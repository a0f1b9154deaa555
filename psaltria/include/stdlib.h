/* stdlib.h -- psaltria built-in header. malloc/free work inside the instance memory. */
#ifndef _PSALTRIA_STDLIB_H
#define _PSALTRIA_STDLIB_H
#ifndef NULL
#define NULL ((void*)0)
#endif
#define RAND_MAX 32767
#define EXIT_SUCCESS 0
#define EXIT_FAILURE 1
typedef unsigned long size_t;
int abs(int x);
long labs(long x);
void *malloc(unsigned long size);
void *calloc(unsigned long n, unsigned long size);
void *realloc(void *p, unsigned long size);
void free(void *p);
int rand(void);
void srand(unsigned int seed);
int atoi(const char *s);
long atol(const char *s);
double atof(const char *s);
long strtol(const char *s, char **end, int base);
unsigned long strtoul(const char *s, char **end, int base);
double strtod(const char *s, char **end);
/* Ends the program: `main`'s caller sees status `status` (the instance stops, as after a trap, but
 * it is not an error: `carmina run` exits with that status). */
void exit(int status);
/* Ends the program abnormally (a trap naming where it was called). */
void abort(void);

typedef struct { int quot; int rem; } div_t;
typedef struct { long quot; long rem; } ldiv_t;
static div_t div(int n, int d)
{
    div_t r;
    r.quot = n / d;
    r.rem = n % d;
    return r;
}
static ldiv_t ldiv(long n, long d)
{
    ldiv_t r;
    r.quot = n / d;
    r.rem = n % d;
    return r;
}

/* Byte-wise swap of two elements of `size` bytes. */
static void psaltria_swap_(char *a, char *b, unsigned long size)
{
    char t;
    while (size-- > 0)
    {
        t = *a;
        *a++ = *b;
        *b++ = t;
    }
}

/* qsort: heapsort (O(n log n) whatever the input, no recursion, no allocation). */
static void qsort(void *base, unsigned long n, unsigned long size,
                  int (*cmp)(const void *, const void *))
{
    char *b = (char *)base;
    unsigned long start, end, root, child;
    if (n < 2)
        return;
    start = n / 2;
    end = n;
    while (end > 1)
    {
        if (start > 0)
            start--;
        else
        {
            end--;
            psaltria_swap_(b, b + end * size, size);
        }
        root = start;
        while ((child = 2 * root + 1) < end)
        {
            if (child + 1 < end && cmp(b + child * size, b + (child + 1) * size) < 0)
                child++;
            if (cmp(b + root * size, b + child * size) < 0)
            {
                psaltria_swap_(b + root * size, b + child * size, size);
                root = child;
            }
            else
                break;
        }
    }
}

static void *bsearch(const void *key, const void *base, unsigned long n, unsigned long size,
                     int (*cmp)(const void *, const void *))
{
    const char *b = (const char *)base;
    unsigned long lo = 0, hi = n, mid;
    int c;
    while (lo < hi)
    {
        mid = lo + (hi - lo) / 2;
        c = cmp(key, b + mid * size);
        if (c == 0)
            return (void *)(b + mid * size);
        if (c < 0)
            hi = mid;
        else
            lo = mid + 1;
    }
    return NULL;
}
#endif
