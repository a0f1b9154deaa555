// Struct, union and member errors.
// expect-error: 11:1: redefinition of `S`
// expect-error: 12:23: duplicate member `a`
// expect-error: 13:1: `S` defined as wrong kind of tag
// expect-error: 16:13: `.x` applied to non-struct type `int`
// expect-error: 17:13: `->` applied to non-struct-pointer type `struct S`
// expect-error: 18:18: variable `u` has incomplete type `struct Undef`
// expect-error: 19:6: no member named `b` in `struct S`
struct S { int a; };
int t;
struct S { int b; };
struct D { int a; int a; };
union S;
int f(int i) {
    struct S s;
    return i.x;
    return s->a;
    struct Undef u;
    s.b = 1;
}
