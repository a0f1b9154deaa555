// for_loop_sum: conformance test (expected values verified against gcc, LP64)
// expect: 5050
int main() { int s = 0; for (int i = 1; i <= 100; i++) s += i; return s; }
