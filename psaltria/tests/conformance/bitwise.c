// bitwise: conformance test (expected values verified against gcc, LP64)
// expect: 747
int main() { int a = 0x5A, b = 0x3C; return (a & b) + (a | b) * 2 + (a ^ b) * 3 + (~a & 0xFF); }
