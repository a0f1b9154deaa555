// pp_self_reference: a macro is not expanded inside its own expansion (expected values verified against gcc, LP64)
// expect: 1127
int foo = 100;
int bar = 7;
#define foo (foo + 1)
#define bar bar * 2
#define f(x) (x + f)
int f = 1000;
int g(int x) { return x * 3; }
#define g(x) g(x) + 1
int main() {
    return foo + bar + f(5) + g(2);
}
