// ptr_global: pointers to globals and global arrays, address-constant initialisers (expected values verified against gcc, LP64)
// expect: 21064107
int g = 5;
int arr[4] = {10, 20, 30, 40};
int *gp = &g;
int *ap = &arr[2];
int *base = arr;
char msg[] = "hello";
char *mp = msg + 1;
int main() {
    *gp += 1;
    ap[1] += 1;
    *base = 7;
    return g * 10000 + arr[3] * 100 + arr[0] + (*mp == 'e') * 1000000 + (ap - base) * 10000000;
}
