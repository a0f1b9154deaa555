// Undeclared identifiers, unknown type names and missing members.
// expect-error: 10:12: use of undeclared identifier `missing`
// expect-error: 11:5: use of undeclared identifier `alsomissing`
// expect-error: 12:6: no member named `z` in `struct P`
// expect-error: 13:5: unknown type name `Undefined`
// expect-error: 14:12: call to undeclared function `gone`
struct P { int x, y; };
int f(void) {
    struct P p;
    return missing + 1;
    alsomissing = 3;
    p.z = 1;
    Undefined u = 0;
    return gone(1);
}
