// Bad bit-field declarations and uses.
// expect-error: 8:29: width of bit-field `big` (33 bits) exceeds the width of its type (32 bits)
// expect-error: 9:23: bit-field `none` has zero width
// expect-error: 10:23: bit-field `f` has non-integer type `float`
// expect-error: 11:22: bit-field `neg` has negative width (-1)
// expect-error: 17:9: cannot take the address of a bit-field
// expect-error: 18:12: invalid application of sizeof to a bit-field
struct bad { unsigned big : 33; };
struct z { int none : 0; };
struct fl { float f : 3; };
struct n { int neg : -1; };
struct ok { unsigned a : 3, b : 5; };
int use(void)
{
    struct ok s;
    unsigned *p;
    p = &s.a;
    return sizeof s.b + (int)*p;
}
