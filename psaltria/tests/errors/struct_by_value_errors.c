// Struct values passed and returned by value: misuse.
// expect-error: 17:39: incompatible types in return: expected `struct P`, found `struct Q`
// expect-error: 18:22: parameter has incomplete type `struct Undef`
// expect-error: 19:14: function `give` returns incomplete type `struct Undef`
// expect-error: 23:10: expression is not assignable (cannot assign to an rvalue)
// expect-error: 24:12: expression is not assignable (cannot assign to an rvalue)
// expect-error: 25:11: expression is not assignable (cannot increment an rvalue)
// expect-error: 26:5: cannot take the address of an rvalue
// expect-error: 27:10: incompatible types in argument 1 of `take`: expected `struct P`, found `struct Q`
// expect-error: 28:10: incompatible types in argument 1 of `take`: expected `struct P`, found `int`
// expect-error: 29:12: incompatible types in return: expected `int`, found `struct P`
struct P { int x, y; };
struct Q { int x, y; };
struct Undef;
struct P mk(void) { struct P p; p.x = 1; p.y = 2; return p; }
int take(struct P p) { return p.x; }
struct P bad_ret(struct Q q) { return q; }
int use(struct Undef u) { return 0; }
struct Undef give(void) { }
int main() {
    struct Q q;
    struct P p;
    mk() = p;
    mk().x = 3;
    mk().y++;
    &mk();
    take(q);
    take(1);
    return mk();
}
