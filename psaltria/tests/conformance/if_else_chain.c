// if_else_chain: conformance test (expected values verified against gcc, LP64)
// expect: 3210
int f(int x) { if (x > 10) return 3; else if (x > 5) return 2; else if (x > 0) return 1; else return 0; } int main() { return f(11) * 1000 + f(6) * 100 + f(1) * 10 + f(-1); }
