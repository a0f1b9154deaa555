// bool_semantics: conformance test (expected values verified against gcc, LP64)
// expect: 103
int main() { bool b = 256; bool c = 0.1; bool d = 0; int r = b + c + d; b++; r += b; b = !b; r += b * 10; return r + sizeof(bool) * 100; }
