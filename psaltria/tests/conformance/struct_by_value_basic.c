// struct_by_value_basic: structs passed to and returned from functions by value (expected values verified against gcc, LP64)
// expect: 8132410
struct P { int x; int y; };
struct P make(int x, int y) { struct P p; p.x = x; p.y = y; return p; }
struct P add(struct P a, struct P b) { struct P r; r.x = a.x + b.x; r.y = a.y + b.y; return r; }
int dot(struct P a, struct P b) { return a.x * b.x + a.y * b.y; }
void clobber(struct P p) { p.x = 999; p.y = 999; }
int main() {
    struct P a = make(3, 4);
    struct P b;
    struct P c;
    b = make(10, 20);
    clobber(a);
    c = add(a, b);
    return c.x * 10000 + c.y * 100 + dot(a, b) % 100 + make(7, 8).y * 1000000;
}
