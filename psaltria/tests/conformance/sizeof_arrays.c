// sizeof_arrays: conformance test (expected values verified against gcc, LP64)
// expect: 184
int a[10]; double m[3][4]; int main() { char s[] = "hello"; return sizeof(a) + sizeof(m) + sizeof(m[0]) + sizeof(s) + sizeof a / sizeof a[0]; }
