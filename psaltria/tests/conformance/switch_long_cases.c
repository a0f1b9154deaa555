// switch_long_cases: switch on long and char with large and negative case values (expected values verified against gcc, LP64)
// expect: 654321
int f(long v) {
    switch (v) {
    case -5000000000L: return 1;
    case 5000000000L: return 2;
    case 0: return 3;
    case -1: return 4;
    case 'A': return 5;
    }
    return 6;
}
int main() {
    return f(-5000000000L) + f(5000000000L) * 10 + f(0) * 100 + f(-1) * 1000 + f(65) * 10000 + f(7) * 100000;
}
