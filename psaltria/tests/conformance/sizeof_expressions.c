// sizeof_expressions: sizeof of expressions is not evaluated; sizeof of types and arrays (expected values verified against gcc, LP64)
// expect: 111111144
struct S { int a[3]; char c; };
int calls = 0;
int f() { calls++; return 1; }
int main() {
    int i = 5;
    int a[7];
    char *p = 0;
    int r = 0;
    r += sizeof(i++) + sizeof(f()) * 10;
    r += (i == 5) * 100 + (calls == 0) * 1000;
    r += (sizeof a / sizeof a[0] == 7) * 10000;
    r += (sizeof *p == 1) * 100000;
    r += (sizeof(struct S) == 16) * 1000000;
    r += (sizeof(int[4][5]) == 80) * 10000000;
    r += (sizeof(short) + sizeof(long) == 10) * 100000000;
    return r;
}
