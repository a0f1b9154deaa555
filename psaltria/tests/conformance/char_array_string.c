// char_array_string: conformance test (expected values verified against gcc, LP64)
// expect: 1319
int main() { char s[] = "Hello, world"; int n = 0; while (s[n]) n++; return n * 100 + s[7]; }
