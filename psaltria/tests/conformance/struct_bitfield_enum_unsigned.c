// struct_bitfield_enum_unsigned: a bit-field of an enumeration type with no negative enumerator is unsigned (gcc's choice; C leaves it to the implementation), one with a negative enumerator signed, whether the enumeration is named by its tag or defined in place
// expect: 11111
enum code { SMALL = 1, BIG = 150 };
enum sign { MINUS = -1, PLUS = 100 };
struct s {
    enum code c : 8;
    enum sign d : 8;
    enum { LO = 3, HI = 200 } e : 8;
};
int main() {
    struct s v;
    int r = 0;
    v.c = BIG;
    v.d = PLUS;
    v.e = HI;
    r += v.c == BIG;
    r += (v.d == PLUS) * 10;
    r += (v.e == HI) * 100;
    v.d = 200;
    r += (v.d < 0) * 1000;
    v.c = 255;
    r += (v.c > 0) * 10000;
    return r;
}
