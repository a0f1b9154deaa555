// nested_break_continue: conformance test (expected values verified against gcc, LP64)
// expect: 31
int main() { int s = 0; for (int i = 0; i < 10; i++) { if (i == 7) break; if (i % 2) continue; for (int j = 0; j < 10; j++) { if (j > i) break; if (j == 1) continue; s += j; } } return s; }
