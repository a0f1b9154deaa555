// struct_by_value_arrays: structs with arrays inside are copied on call and return (expected values verified against gcc, LP64)
// expect: 4559
// expect-output: 15 12 9 6 3 b5 r5 45
// expect-output: 3 72
#include <stdio.h>
struct Buf { int n; int v[8]; char name[6]; };
struct Buf fill(int n, int k) {
    struct Buf b;
    int i;
    b.n = n;
    for (i = 0; i < 8; i++) b.v[i] = i < n ? k * (i + 1) : 0;
    b.name[0] = 'b'; b.name[1] = (char)('0' + n); b.name[2] = 0;
    return b;
}
int sum(struct Buf b) { int s = 0, i; for (i = 0; i < b.n; i++) s += b.v[i]; b.v[0] = -1; return s; }
struct Buf rev(struct Buf b) {
    int i;
    for (i = 0; i < b.n / 2; i++) { int t = b.v[i]; b.v[i] = b.v[b.n - 1 - i]; b.v[b.n - 1 - i] = t; }
    b.name[0] = 'r';
    return b;
}
int main() {
    struct Buf a = fill(5, 3);
    struct Buf r = rev(a);
    int i;
    for (i = 0; i < r.n; i++) printf("%d ", r.v[i]);
    printf("%s %s %d\n", a.name, r.name, sum(a));
    printf("%d %d\n", a.v[0], sum(rev(fill(8, 2))));
    return sum(r) * 100 + r.v[0] + (int)sizeof(struct Buf);
}
