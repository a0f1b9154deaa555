// int_div_trunc: conformance test (expected values verified against gcc, LP64)
// expect: 4
int main() { int r = 0; r += (-7)/2 == -3; r += (-7)%2 == -1; r += 7/(-2) == -3; r += 7%(-2) == 1; return r; }
