// Type errors in conversions, operators, calls and returns.
// expect-error: 13:15: incompatible types in initialization: expected `int`, found `struct S`
// expect-error: 14:11: invalid operands to binary `+`
// expect-error: 15:11: invalid operands to binary `*`
// expect-error: 16:12: incompatible types in return: expected `int`, found `struct S`
// expect-error: 17:5: called object of type `int` is not a function
// expect-error: 18:5: indirection requires a pointer operand (`int` invalid)
// expect-error: 19:9: assignment makes pointer from integer without a cast
struct S { int a; };
int take(int *p);
int f(int i, double d, int *p, int *q) {
    struct S s;
    int bad = s;
    i = p + q;
    d = p * 2;
    return s;
    i(3);
    *i = 1;
    p = i;
}
