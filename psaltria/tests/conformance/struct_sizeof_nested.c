// struct_sizeof_nested: sizeof and member offsets of nested structs (expected values verified against gcc, LP64)
// expect: 5164008
struct C { char a, b, c; };
struct E { int i; struct C c; long l; };
struct F { struct E e[2]; char t; };
int main() {
    struct E e;
    int off_l = (int)((char *)&e.l - (char *)&e);
    int off_c = (int)((char *)&e.c.b - (char *)&e);
    return (int)sizeof(struct E) * 10000 + (int)sizeof(struct F) * 100 + off_l + off_c * 1000000;
}
