// Type errors.
// expect-error: 10:9: makes pointer from integer without a cast
// expect-error: 11:9: makes integer from pointer without a cast
// expect-error: 12:11: invalid operands to binary `%`
// expect-error: 13:13: subscripted value of type `int` is neither array nor pointer
// expect-error: 15:33: incompatible types in argument 1 of `takes_ptr`
struct S { int a; };
void takes_ptr(int *p);
int f(int *p, int i, double d) {
    p = 5;
    i = p;
    d = d % 2;
    return i[3];
}
void g(struct S *s) { takes_ptr(*s); }
