// pp_nested_expansion: conformance test (expected values verified against gcc, LP64)
// expect: 12
#define f(x) (x + 1)
#define g f
#define h(x) g(x) * 2
int self = 5;
#define self self + 1
int main() { return h(f(1)) + self; }
