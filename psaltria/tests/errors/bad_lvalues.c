// Assignments, increments and address-of applied to things that are not lvalues.
// expect-error: 10:11: expression is not assignable (cannot assign to an rvalue)
// expect-error: 11:12: expression is not assignable (cannot increment an rvalue)
// expect-error: 12:5: expression is not assignable (cannot decrement an rvalue)
// expect-error: 13:5: cannot take the address of an rvalue
// expect-error: 14:9: cannot assign to an array
int g(void);
int f(int a, int b) {
    int arr[3], other[3];
    a + b = 3;
    (a + 1)++;
    --g();
    &(a + b);
    arr = other;
    return a;
}
