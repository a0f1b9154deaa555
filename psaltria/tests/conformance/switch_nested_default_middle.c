// switch_nested_default_middle: nested switches, default in the middle with fall-through (expected values verified against gcc, LP64)
// expect: 12139
int classify(int a, int b) {
    int r = 0;
    switch (a) {
    case 1:
        switch (b) {
        case 1: r += 1; break;
        default: r += 2;
        case 3: r += 3;
        }
        r += 10;
        break;
    default:
        r += 100;
    case 2:
        r += 1000;
        break;
    case 3:
        r += 10000;
    }
    return r;
}
int main() {
    return classify(1, 1) + classify(1, 2) + classify(1, 3) + classify(2, 0) + classify(3, 0) + classify(9, 9);
}
