// Designators that name nothing: a missing member, an index past the end, the wrong kind.
// expect-error: 7:18: `struct P` has no member named `w`
// expect-error: 8:16: array index 3 in initializer is out of bounds
// expect-error: 9:22: a member designator in an array initializer
// expect-error: 10:18: an index designator in a struct initializer
struct P { int x, y; };
struct P a = {1, .w = 2};
int b[3] = {0, [3] = 1};
int c[2] = {[0] = 1, .x = 2};
struct P d = {2, [1] = 3};
int main(void) { return 0; }
