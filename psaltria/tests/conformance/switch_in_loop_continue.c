// switch_in_loop_continue: conformance test (expected values verified against gcc, LP64)
// expect: 4106
int main() { int s = 0; for (int i = 0; i < 5; i++) { switch (i) { case 1: continue; case 3: s += 100; break; default: s += i; } s += 1000; } return s; }
