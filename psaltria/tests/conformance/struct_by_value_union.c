// struct_by_value_union: unions and structs containing unions by value, function pointers (expected values verified against gcc, LP64)
// expect: 4127
// expect-output: 12345678 18 4 91a2b3c0
// expect-output: 1
#include <stdio.h>
union U { int i; float f; unsigned char b[4]; };
struct Tagged { int tag; union U u; };
union U from_int(int i) { union U u; u.i = i; return u; }
unsigned hi_byte(union U u) { return u.b[3]; }
struct Tagged tag_it(int tag, union U u) { struct Tagged t; t.tag = tag; t.u = u; return t; }
struct Tagged twice(struct Tagged t) { t.u.i *= 2; t.tag++; return t; }
typedef struct Tagged (*Op)(struct Tagged);
struct Tagged apply(Op op, struct Tagged t, int n) { while (n-- > 0) t = op(t); return t; }
int main() {
    union U u = from_int(0x12345678);
    struct Tagged t = tag_it(1, u);
    struct Tagged r = apply(twice, t, 3);
    Op op = twice;
    printf("%x %u %d %x\n", u.i, hi_byte(u), r.tag, r.u.i);
    printf("%d\n", op(op(t)).u.i == t.u.i * 4);
    return hi_byte(from_int(0x7f000000)) + r.tag * 1000;
}
