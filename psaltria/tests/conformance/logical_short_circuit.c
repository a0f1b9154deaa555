// logical_short_circuit: conformance test (expected values verified against gcc, LP64)
// expect: 52
int g = 0; int inc() { g++; return 1; } int main() { int r = 0; if (0 && inc()) r = 100; if (1 || inc()) r += 1; if (inc() && inc()) r += 2; r += !0 + !5 + !!7; return r * 10 + g; }
