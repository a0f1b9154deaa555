// short_promotion: conformance test (expected values verified against gcc, LP64)
// expect: 7
int main() { short s = 32767; s = s + 1; unsigned short us = 65535; int x = us * us; unsigned short w = us + 1; return (s == -32768) + (x == -131071) * 2 + (w == 0) * 4; }
