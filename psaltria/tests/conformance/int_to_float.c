// int_to_float: conformance test (expected values verified against gcc, LP64)
// expect: 5
int main() { int r = 0; float f = 16777217; r += f == 16777216.0f; double d = 16777217; r += d == 16777217.0; int i = (int)3.99; r += i == 3; i = (int)-3.99; r += i == -3; unsigned u = (unsigned)4e9; r += u == 4000000000u; return r; }
