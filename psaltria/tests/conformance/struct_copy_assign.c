// struct_copy_assign: struct assignment copies arrays inside structs (expected values verified against gcc, LP64)
// expect: 921104
struct V { int n; int data[4]; };
int main() {
    struct V a = {2, {1, 2, 3, 4}};
    struct V b;
    struct V *pb = &b;
    b = a;
    a.data[0] = 100;
    *pb = *pb;
    struct V c = b;
    c.n = 9;
    return a.data[0] + b.data[0] * 1000 + b.n * 10000 + c.n * 100000 + c.data[3];
}
