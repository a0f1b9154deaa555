// static_local: conformance test (expected values verified against gcc, LP64)
// expect: 103
int tick() { static int n = 100; n++; return n; } int main() { tick(); tick(); return tick(); }
