// unsigned_wrap: conformance test (expected values verified against gcc, LP64)
// expect: 3
int main() { unsigned int u = 0; u = u - 1; unsigned int v = 4294967295u; v += 2; return (u == 4294967295u) + (v == 1) * 2; }
