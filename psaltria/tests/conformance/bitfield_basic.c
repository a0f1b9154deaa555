// bitfield_basic: bit-field members: truncation, sign extension, promotion, initialisers, globals
// expect: 3993
// expect-output: 1 5 -3 4000 1
// expect-output: 0 0 0 0 0
// expect-output: 7 7 1
// expect-output: 1 -8 1 1 0
// expect-output: 1 -2
// expect-output: -7 6
#include <stdio.h>

struct flags {
    unsigned ready : 1;
    unsigned mode : 3;
    int delta : 4;
    unsigned : 0;
    unsigned count : 12;
    _Bool on : 1;
};

struct flags g = {1, 5, -3, 4000, 1};
struct flags zero;

int main()
{
    struct flags f = {0, 7, 7, 1, 0};
    struct flags *p = &f;
    printf("%u %u %d %u %d\n", g.ready, g.mode, g.delta, g.count, g.on);
    printf("%u %u %d %u %d\n", zero.ready, zero.mode, zero.delta, zero.count, zero.on);
    printf("%u %d %u\n", f.mode, f.delta, f.count);
    f.mode = 9;            /* truncated to 3 bits: 1 */
    f.delta = 8;           /* 4-bit signed: -8 */
    p->count = 4097;       /* 12 bits: 1 */
    p->on = 5;             /* _Bool: 1 */
    printf("%u %d %u %d %u\n", f.mode, f.delta, f.count, f.on, f.ready);
    /* An unsigned bit-field narrower than int promotes to int. */
    printf("%d %d\n", f.mode - 5 < 0, (f.mode - 5) / 2);
    /* The value of an assignment is the field's new value. */
    printf("%d %u\n", f.delta = 9, f.mode = 14);
    return g.count + f.delta;
}
