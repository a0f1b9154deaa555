// gcd_loop: conformance test (expected values verified against gcc, LP64)
// expect: 22
unsigned gcd(unsigned a, unsigned b) { while (b) { unsigned t = a % b; a = b; b = t; } return a; } int main() { return gcd(1071, 462) + gcd(17, 5); }
