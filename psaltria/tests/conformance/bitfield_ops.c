// bitfield_ops: compound assignment, increments, arrays of structs, copies and unions with bit-fields
// expect: 17
// expect-output: 0 0 31 -3 ffffffffff 31
// expect-output: 7 20 30 -1 1 15006
// expect-output: 18 54 29 0 fffffffffe 38621
// expect-output: 27 60 20 2 fffffffffc 57236
// expect-output: 27 54 1
// expect-output: abcd 1234 abcd1234
// expect-output: 54329234
#include <stdio.h>

struct px {
    unsigned r : 5, g : 6, b : 5;
    signed char tag : 4;
    unsigned long long wide : 40;
};

union word {
    unsigned all;
    struct { unsigned lo : 16, hi : 16; } half;
};

static unsigned pack(struct px p) { return p.r << 11 | p.g << 5 | p.b; }

int main()
{
    struct px img[4];
    union word w;
    int i, s = 0;
    for (i = 0; i < 4; i++) {
        img[i].r = i * 9;
        img[i].g = i * 20;
        img[i].b = 31 - i;
        img[i].tag = i - 2;
        img[i].wide = 0xFFFFFFFFFFULL - i;
    }
    img[1].r += 30;         /* 9 + 30 = 39 -> 7 */
    img[2].g -= 50;         /* 40 - 50 wraps mod 64 -> 54 */
    img[3].b *= 3;          /* 28 * 3 = 84 -> 20 */
    img[0].tag--;           /* -2 - 1 = -3 */
    s = img[3].tag++;       /* post-increment yields 1, field becomes 2 */
    ++img[2].wide;          /* 0xFFFFFFFFFD + 1 */
    img[1].wide += 3;       /* 0xFFFFFFFFFE + 3 wraps at 40 bits -> 1 */
    for (i = 0; i < 4; i++)
        printf("%u %u %u %d %llx %u\n", img[i].r, img[i].g, img[i].b, img[i].tag,
               img[i].wide, pack(img[i]));
    struct px copy = img[2];
    copy.g >>= 1;
    printf("%u %u %d\n", copy.g, img[2].g, s);
    w.all = 0;
    w.half.hi = 0xABCD;
    w.half.lo = 0x1234;
    printf("%x %x %x\n", w.half.hi, w.half.lo, w.all);
    w.half.lo |= 0x8000;
    w.half.hi ^= 0xFFFF;
    printf("%x\n", w.all);
    return img[0].tag + img[3].b;
}
