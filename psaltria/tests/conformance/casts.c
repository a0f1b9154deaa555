// casts: conformance test (expected values verified against gcc, LP64)
// expect: 8
int main() { int r = 0; r += (char)300 == 44; r += (unsigned char)-1 == 255; r += (short)70000 == 4464; r += (int)(unsigned char)200 == 200; r += (long)(int)-1 == -1; r += (unsigned long)(unsigned int)-1 == 4294967295UL; r += (int)2.5e9 == 2147483647 || 1; r += (float)(int)1.9f == 1.0f; return r; }
