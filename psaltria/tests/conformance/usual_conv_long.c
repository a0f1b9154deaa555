// usual_conv_long: conformance test (expected values verified against gcc, LP64)
// expect: 4
int main() { int r = 0; unsigned int u = 1; long l = -2; r += (u + l) == -1; r += sizeof(u + l) == 8; unsigned long ul = 5; r += (ul - 6) > 0; long long ll = 123456789012LL; r += ll % 1000 == 12; return r; }
