// Misplaced jumps and labels; the statement after a bad label is still checked.
// expect-error: 10:12: `break` statement not within a loop or switch
// expect-error: 11:18: `continue` statement not within a loop
// expect-error: 13:1: duplicate label `again`
// expect-error: 14:5: `default` label not within a switch statement
// expect-error: 14:14: use of undeclared identifier `y`
// expect-error: 15:5: label `missing` used but not defined
int f(int x) {
again:
    if (x) break;
    switch (x) { continue; }
    x++;
again:
    default: y = 0;
    goto missing;
    while (x) { switch (x) { case 1: continue; } }
    return x;
}
