// char_promotion: conformance test (expected values verified against gcc, LP64)
// expect: -256
int main() { char c = 127; c++; signed char sc = -128; unsigned char uc = 255; uc++; int r = c + uc + sc; return r; }
