// Every error in the file must be reported, with its line:col.
// expect-error: 7:18: use of undeclared identifier `y`
// expect-error: 8:11: call to undeclared function `nothere`
// expect-error: 9:18: too many arguments to function `two`
// expect-error: 10:13: expression is not assignable
int two(int a, int b) { return a + b; }
int f() { return y; }
int g() { nothere(); return 0; }
int h() { return two(1, 2, 3); }
int k() { 3 = 4; return 0; }
