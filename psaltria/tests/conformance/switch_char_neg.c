// switch_char_neg: conformance test (expected values verified against gcc, LP64)
// expect: 4321
int f(char c) { switch (c) { case 'a': return 1; case 'b': return 2; case -1: return 3; case '\n': return 4; } return 0; } int main() { return f('a') + f('b') * 10 + f(-1) * 100 + f('\n') * 1000 + f('z'); }
