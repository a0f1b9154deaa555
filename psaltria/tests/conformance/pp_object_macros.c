// pp_object_macros: conformance test (expected values verified against gcc, LP64)
// expect: 50
#define N 10
#define M (N * 2)
#define EMPTY
int main() { int a[M] EMPTY; return M + N + sizeof(a) / sizeof(a[0]); }
