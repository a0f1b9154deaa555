// while_break_continue: conformance test (expected values verified against gcc, LP64)
// expect: 147
int main() { int i = 0, s = 0; while (1) { i++; if (i > 20) break; if (i % 3 == 0) continue; s += i; } return s; }
