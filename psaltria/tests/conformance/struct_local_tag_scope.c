// struct_local_tag_scope: struct tags declared inside blocks shadow outer tags (expected values verified against gcc, LP64)
// expect: 406165
struct S { int a; };
int main() {
    struct S o = {1};
    int r = (int)sizeof(struct S);
    {
        struct S { double x, y; };
        struct S in = {2.5, 3.5};
        r += (int)sizeof(struct S) * 10 + (int)(in.x + in.y) * 1000;
    }
    r += (int)sizeof(struct S) * 100000 + o.a;
    return r;
}
