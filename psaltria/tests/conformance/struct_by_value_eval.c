// struct_by_value_eval: argument copies are independent; results chain through nested calls (expected values verified against gcc, LP64)
// expect: 464
// expect-output: 1 100 211 112 121
// expect-output: 200 211
#include <stdio.h>
struct C { int a, b, c; };
static struct C g;
struct C mk(int a, int b, int c) { struct C r; r.a = a; r.b = b; r.c = c; return r; }
struct C rot(struct C x) { return mk(x.b, x.c, x.a); }
int touch_g(struct C x) { g.a = 100; return x.a; }
struct C sum3(struct C x, struct C y, struct C z) { return mk(x.a + y.a + z.a, x.b + y.b + z.b, x.c + y.c + z.c); }
struct C pick(int w, struct C *arr) { return arr[w]; }
struct C ident(struct C x) { return x; }
int main() {
    struct C arr[3];
    struct C s;
    int i;
    for (i = 0; i < 3; i++) arr[i] = mk(i, i * 10, i * 100);
    g = mk(1, 2, 3);
    i = touch_g(g);
    s = sum3(rot(arr[1]), rot(rot(arr[2])), pick(1, arr));
    printf("%d %d %d %d %d\n", i, g.a, s.a, s.b, s.c);
    s = ident(ident(ident(s)));
    arr[0] = ident(arr[2]);
    printf("%d %d\n", arr[0].c, rot(s).c);
    mk(5, 6, 7);
    return s.a + s.b + s.c + arr[0].b;
}
