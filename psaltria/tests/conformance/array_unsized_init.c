// array_unsized_init: conformance test (expected values verified against gcc, LP64)
// expect: 116
unsigned int u[] = { 10, 20, 30, 40 }; int main() { unsigned s = 0; for (unsigned i = 0; i < sizeof(u) / sizeof(u[0]); i++) s += u[i]; return s + sizeof(u); }
