// enum_negative_values: enums with negative, repeated and computed values (expected values verified against gcc, LP64)
// expect: 4526688
enum E { A = -3, B, C, D = 10, E2 = D * 2, F = A + E2, G = 'z' - 'a' };
enum Flag { F1 = 1, F2 = 2, F4 = 4, ALL = F1 | F2 | F4 };
int main() {
    enum E e = B;
    enum Flag fl = F2;
    int r = 0;
    r += e;
    e = C;
    r += e * 10;
    r += F * 100 + G * 1000;
    r += (ALL & ~fl) * 100000;
    r += sizeof(enum E) * 1000000;
    return r;
}
