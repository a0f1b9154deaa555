// Missing type specifiers (no implicit int), return value mismatches, void objects.
// expect-error: 7:1: expected a type, found `f`
// expect-error: 8:23: void function cannot return a value
// expect-error: 9:15: non-void function must return a value
// expect-error: 10:23: incompatible types in initialization: expected `int`, found `void`
// expect-error: 11:20: variable `vv` has incomplete type `void`
f(int x) { return x; }
void v(void) { return 1; }
int n(void) { return; }
int w(void) { int x = v(); return x; }
int k(void) { void vv; return 0; }
