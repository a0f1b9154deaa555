// ternary_types: conditional operator: usual conversions between arms, pointer arms (expected values verified against gcc, LP64)
// expect: 911015
int main() {
    int x = 1;
    int a = 5, b = 6;
    int *p = x ? &a : &b;
    double d = x ? 1 : 2.5;
    unsigned u = 0;
    long r = 0;
    r += *p;
    r += (sizeof(x ? 1 : 2.0) == 8) * 10;
    r += (int)(d * 10) * 100;
    r += ((x ? -1 : u) > 0) * 10000;
    *(x ? &a : &b) = 9;
    r += a * 100000;
    return (int)r;
}
