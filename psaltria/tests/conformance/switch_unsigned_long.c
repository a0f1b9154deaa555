// switch_unsigned_long: conformance test (expected values verified against gcc, LP64)
// expect: 11
int main() { unsigned long v = 5000000000UL; int r = 0; switch (v) { case 5000000000UL: r = 1; break; case 1: r = 2; break; } unsigned int u = 4294967295u; switch (u) { case 4294967295u: r += 10; break; default: r += 20; } return r; }
