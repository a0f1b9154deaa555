// Wrong argument counts for script, library and declared host functions.
// expect-error: 11:12: too few arguments to function `two`
// expect-error: 12:12: too many arguments to function `two`
// expect-error: 13:12: too many arguments to function `none`
// expect-error: 14:17: too few arguments to function `strlen`
// expect-error: 15:5: too few arguments to function `host`
int two(int a, int b) { return a + b; }
int none(void) { return 0; }
void host(int a, float b);
int f(void) {
    return two(1);
    return two(1, 2, 3);
    return none(1);
    return (int)strlen();
    host(1);
}
