// incdec: conformance test (expected values verified against gcc, LP64)
// expect: 5898
int main() { int i = 5; int a = i++; int b = ++i; int c = i--; int d = --i; double x = 1.5; x++; char ch = 'a'; ch++; return a + b * 10 + c * 100 + d * 1000 + (int)(x * 10) + ch; }
