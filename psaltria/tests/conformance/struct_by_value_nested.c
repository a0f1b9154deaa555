// struct_by_value_nested: struct members that are structs, passed and returned by value (expected values verified against gcc, LP64)
// expect: 32
// expect-output: 3 4 25 -7
// expect-output: -1.5 -2 208
// expect-output: 7 4
#include <stdio.h>
struct V { double x, y; };
struct Seg { struct V a; struct V b; int id; };
struct V vsub(struct V p, struct V q) { struct V r; r.x = p.x - q.x; r.y = p.y - q.y; return r; }
struct V vscale(struct V p, double k) { p.x *= k; p.y *= k; return p; }
double len2(struct V v) { return v.x * v.x + v.y * v.y; }
struct Seg mkseg(double ax, double ay, double bx, double by, int id) {
    struct Seg s;
    s.a.x = ax; s.a.y = ay; s.b.x = bx; s.b.y = by; s.id = id;
    return s;
}
struct V dir(struct Seg s) { return vsub(s.b, s.a); }
struct Seg flip(struct Seg s) { struct V t = s.a; s.a = s.b; s.b = t; s.id = -s.id; return s; }
int main() {
    struct Seg s = mkseg(1.0, 2.0, 4.0, 6.0, 7);
    struct Seg f = flip(s);
    struct V d = dir(s);
    struct V e = vscale(dir(f), 0.5);
    printf("%g %g %g %d\n", d.x, d.y, len2(d), f.id);
    printf("%g %g %g\n", e.x, e.y, len2(vscale(s.b, 2.0)));
    printf("%g %g\n", mkseg(9, 8, 7, 6, 5).b.x, dir(mkseg(0, 0, 3, 4, 1)).y);
    return (int)len2(vsub(s.a, f.a)) + s.id;
}
