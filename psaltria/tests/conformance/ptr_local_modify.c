// ptr_local_modify: pointers to locals, pointer to pointer (expected values verified against gcc, LP64)
// expect: 1529
void set(int *p, int v) { *p = v; }
void redirect(int **pp, int *t) { *pp = t; }
int main() {
    int a = 1, b = 2;
    int *p = &a;
    int **pp = &p;
    set(p, 10);
    **pp += 5;
    redirect(pp, &b);
    *p *= 7;
    set(&b, *p + a);
    return a * 100 + b;
}
