// decl_c99_statement_scopes: C99 6.8.4p3 / 6.8.5p5: a selection or iteration statement is a block of its own, so an enumeration constant or tag declared in its controlling expression (inside sizeof or a cast) is not visible after it, and the outer one is seen again
// expect: 1148017
enum { a, b };
struct s { int x; };
int main() {
    int r = 0, k = 0;
    if (sizeof(enum { b, a }) == sizeof(int))
        r += a * 10;
    r += a * 100;
    while (sizeof(struct s { char c[8]; }) == 8 && k < 1) {
        r += (int)sizeof(struct s) * 1000;
        k++;
    }
    r += (int)sizeof(struct s) * 10000;
    switch (sizeof(enum { a = 7 })) {
    default:
        r += a;
    }
    r += a + b * 100000;
    do
        k++;
    while (sizeof(enum { b = 5 }) < 0);
    r += b * 1000000;
    return r;
}
