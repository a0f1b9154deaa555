// union_sizeof_members: sizeof of unions, unions inside structs (expected values verified against gcc, LP64)
// expect: 8416457
union U1 { char c; int i; };
union U2 { char c[9]; double d; };
union U3 { short s; char c[3]; };
struct S { int tag; union { int i; float f; } val; };
int main() {
    struct S s;
    s.tag = 1;
    s.val.i = 7;
    int r = s.val.i;
    s.val.f = 2.5f;
    r += (int)(s.val.f * 2) * 10;
    return r + (int)sizeof(union U1) * 100 + (int)sizeof(union U2) * 1000 + (int)sizeof(union U3) * 100000 + (int)sizeof(struct S) * 1000000;
}
