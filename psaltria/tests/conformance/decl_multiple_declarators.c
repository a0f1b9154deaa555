// decl_multiple_declarators: several declarators of different kinds in one declaration (expected values verified against gcc, LP64)
// expect: 398613
int g1 = 1, *gp = &g1, garr[3] = {4, 5, 6}, (*gfp)(int);
int sq(int x) { return x * x; }
int main() {
    int a = 2, *p = &a, arr[2] = {7, 8}, **pp = &p;
    double d = 1.5, *dp = &d;
    gfp = sq;
    **pp += 1;
    return a + *gp * 10 + garr[2] * 100 + arr[1] * 1000 + gfp(3) * 10000 + (int)(*dp * 2) * 100000;
}
