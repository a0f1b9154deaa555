// pp_nested_args: arguments are fully expanded before substitution, nested calls (expected values verified against gcc, LP64)
// expect: 2132129
#define ADD(a, b) ((a) + (b))
#define MUL(a, b) ((a) * (b))
#define SQ(x) MUL(x, x)
#define TWICE(f, x) f(f(x, x), f(x, x))
#define APPLY(m, a, b) m(a, b)
#define COMMA ,
#define FIRST(a, b) a
int main() {
    int r = SQ(ADD(1, 2));
    r += TWICE(ADD, 3) * 10;
    r += APPLY(MUL, 4, 5) * 100;
    r += ADD(SQ(2), SQ(3)) * 10000;
    r += FIRST((1, 2), 3) * 1000000;
    return r;
}
