// Switch errors: duplicate cases and defaults, non-constant and non-integer cases.
// expect-error: 11:5: duplicate case value `3`
// expect-error: 12:5: multiple default labels in one switch
// expect-error: 13:10: expression is not an integer constant
// expect-error: 15:13: switch quantity is not an integer (`double`)
// expect-error: 16:28: duplicate case value `65`
int f(int x, double d) {
    switch (x) {
    case 1 + 2:
        break;
    case 3: default: x++;
    default: x--;
    case x: break;
    }
    switch (d) { case 1: break; }
    switch (x) { case 'A': case 65: break; }
    return x;
}
