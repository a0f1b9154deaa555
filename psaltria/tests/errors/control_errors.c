// Misplaced control statements and duplicate labels.
// expect-error: 8:5: `break` statement not within a loop or switch
// expect-error: 9:5: `continue` statement not within a loop
// expect-error: 12:9: duplicate case value `1`
// expect-error: 14:5: `case` label not within a switch statement
// expect-error: 15:5: label `nowhere` used but not defined
int main(int x) {
    break;
    continue;
    switch (x) {
    case 1: x++;
        case 1: x--;
    }
    case 2: x = 0;
    goto nowhere;
    return x;
}
