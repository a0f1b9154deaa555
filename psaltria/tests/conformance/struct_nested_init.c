// struct_nested_init: nested struct initialisers and brace elision (expected values verified against gcc, LP64)
// expect: 1086461
struct In { int a; short b[2]; };
struct Out { char c; struct In in; double d; struct In arr[2]; };
struct Out g = {'x', {1, {2, 3}}, 4.5, {{5, {6, 7}}, 8, 9, 10}};
int main() {
    struct Out l = {'y', {11, {12}}, 1.25};
    return g.in.a + g.in.b[1] * 10 + (int)g.d * 100 + g.arr[0].b[0] * 1000 + g.arr[1].a * 10000
         + g.arr[1].b[1] * 100000 + (l.c == 'y') + l.in.b[0] * 2 + l.in.b[1] + l.arr[1].a + (int)(l.d * 4);
}
