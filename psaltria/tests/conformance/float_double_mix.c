// float_double_mix: conformance test (expected values verified against gcc, LP64)
// expect: 4
int main() { float f = 1.0f / 3.0f; double d = 1.0 / 3.0; int r = 0; r += (double)f != d; r += (float)d == f; r += sizeof(f * 2) == 4; r += sizeof(f * 2.0) == 8; return r; }
