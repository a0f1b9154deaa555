// struct_by_value_recursion: recursive functions taking and returning structs by value (expected values verified against gcc, LP64)
// expect: 4035480
struct R { long lo; long hi; int depth; };
struct R fib2(int n) {
    struct R r;
    if (n == 0) { r.lo = 0; r.hi = 1; r.depth = 0; return r; }
    r = fib2(n - 1);
    {
        long t = r.lo + r.hi;
        r.lo = r.hi;
        r.hi = t;
    }
    r.depth++;
    return r;
}
struct R walk(struct R acc, int n) {
    if (n == 0) return acc;
    acc.lo += n;
    acc.hi *= 2;
    acc.depth++;
    return walk(acc, n - 1);
}
int count(struct R a, int n) { if (n == 0) return a.depth; a.depth += n; return count(a, n - 1) + a.depth; }
int main() {
    struct R f = fib2(40);
    struct R w;
    struct R z;
    z.lo = 1; z.hi = 1; z.depth = 0;
    w = walk(z, 20);
    return (int)(f.lo % 100000) + f.depth * 100000 + (int)w.lo + (int)(w.hi >> 10) + w.depth + count(z, 5);
}
