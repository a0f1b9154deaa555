// void_new_style: conformance test (expected values verified against gcc, LP64)
// expect: 214
int state[3]; int calls; void _new_() { int i; for (i = 0; i < 3; i++) state[i] = i * 7; calls++; } int main() { _new_(); _new_(); return state[2] + calls * 100; }
