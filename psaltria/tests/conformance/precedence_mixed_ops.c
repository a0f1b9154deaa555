// precedence_mixed_ops: precedence of bitwise, relational, equality and shifts (expected values verified against gcc, LP64)
// expect: 6212461
int main() {
    int a = 6, b = 3, c = 1;
    int r = 0;
    r += (a & b == 3);
    r += (a & b) == 2;
    r += (a | b ^ c) * 10;
    r += (a << 1 + c) * 100;
    r += (a > b == c) * 10000;
    r += (-a % b + ~b * 2 - !a) * 100000;
    r += (a ? b ? 7 : 8 : 9) * 1000000;
    return r;
}
