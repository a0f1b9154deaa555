// ptr_struct_member: pointers to struct members and nested arrays (expected values verified against gcc, LP64)
// expect: 2964112
struct P { int x; int y; int v[3]; };
int main() {
    struct P s;
    struct P *ps = &s;
    int *px = &s.x;
    int *pv = s.v;
    int *py = &ps->y;
    *px = 3;
    *py = 4;
    pv[0] = 1; pv[1] = 2; *(pv + 2) = 9;
    ps->v[1] += 10;
    (*ps).x *= 2;
    return s.x * 10000 + s.y * 1000 + s.v[0] * 100 + s.v[1] + s.v[2] * 100000 + (int)(&s.v[2] - &s.v[0]) * 1000000;
}
