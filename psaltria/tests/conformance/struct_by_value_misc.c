// struct_by_value_misc: address of struct parameters, arrays of struct results, large structs, mixed alignment (expected values verified against gcc, LP64)
// expect: 5654
// expect-output: 800688 465 664 199
// expect-output: x 6 32
#include <stdio.h>
struct M { char c; double d; short s; long l; };
struct Big { int a[200]; };
struct Ops { struct M (*mk)(char, double); int k; };
struct M mkm(char c, double d) { struct M m; m.c = c; m.d = d; m.s = (short)(c * 2); m.l = (long)c << 40; return m; }
long score(struct M m) { struct M *p = &m; p->l += 1; return p->l + m.s + (long)m.d + m.c; }
struct Big bump(struct Big b, int depth) {
    int i;
    for (i = 0; i < 200; i++) b.a[i] += depth;
    if (depth > 0) return bump(b, depth - 1);
    return b;
}
struct M pass_through(struct Ops o, char c) { return o.mk(c, o.k * 1.5); }
int main() {
    struct M arr[3];
    struct Big z;
    struct Big r;
    struct Ops ops;
    int i;
    long t = 0;
    for (i = 0; i < 3; i++) arr[i] = mkm((char)('a' + i), i + 0.25);
    for (i = 0; i < 200; i++) z.a[i] = i;
    r = bump(z, 30);
    ops.mk = mkm;
    ops.k = 4;
    for (i = 0; i < 3; i++) t += score(arr[i]);
    printf("%ld %d %d %d\n", t % 1000003, r.a[0], r.a[199], z.a[199]);
    printf("%c %g %d\n", pass_through(ops, 'x').c, pass_through(ops, 'y').d, (int)sizeof(struct M));
    return (int)(score(mkm('A', 2.5)) % 100000) + bump(z, 3).a[10];
}
