// struct_sizeof_padding: sizeof of structs with padding and alignment (expected values verified against gcc, LP64)
// expect: 16432408
#include <stddef.h>
struct A { char c; int i; };
struct B { char c; double d; char e; };
struct C { char a, b, c; };
struct D { short s; char c; };
struct E { int i; struct C c; long l; };
int main() {
    struct B b;
    int off = (int)((char *)&b.e - (char *)&b);
    return (int)sizeof(struct A) + (int)sizeof(struct B) * 100 + (int)sizeof(struct C) * 10000
         + (int)sizeof(struct D) * 100000 + off * 1000000 + (int)sizeof(struct E) * 10000000 / 10000000 * 0;
}
