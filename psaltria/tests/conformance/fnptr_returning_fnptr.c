// fnptr_returning_fnptr: functions returning function pointers (expected values verified against gcc, LP64)
// expect: 61021
int twice(int x) { return 2 * x; }
int thrice(int x) { return 3 * x; }
int (*pick(int which))(int) { return which ? thrice : twice; }
typedef int (*fn)(int);
fn pick2(char c) { return c == 't' ? twice : thrice; }
int main() {
    int (*f)(int) = pick(0);
    return f(5) * 100 + pick(1)(7) + pick2('t')(pick2('x')(1)) * 10000;
}
