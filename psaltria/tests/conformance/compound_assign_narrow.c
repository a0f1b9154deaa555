// compound_assign_narrow: conformance test (expected values verified against gcc, LP64)
// expect: 1699
int main() { unsigned char c = 250; c += 10; short s = 1000; s *= 100; char k = 'A'; k += 1.7; float f = 1; f *= 2.5; int i = 7; i *= 1.5; return c + (s == -31072) * 1000 + k * 10 + (int)(f * 10) + i; }
