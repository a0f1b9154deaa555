// ptr_difference_types: pointer difference scaled by element size, sizeof of differences (expected values verified against gcc, LP64)
// expect: 168546
struct S { char c; double d; };
int main() {
    double d[8];
    struct S s[5];
    short h[6];
    long r = 0;
    r += &d[7] - &d[1];
    r += (&s[4] - &s[0]) * 10;
    r += (&h[5] - h) * 100;
    r += sizeof(&d[1] - &d[0]) * 1000;
    r += ((char *)&s[1] - (char *)&s[0]) * 10000;
    return (int)r;
}
