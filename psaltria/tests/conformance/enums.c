// enums: conformance test (expected values verified against gcc, LP64)
// expect: 17652
enum Color { RED, GREEN = 5, BLUE }; enum { A = 1 << 4, B = A | 1 }; int main() { enum Color c = BLUE; int r = 0; switch (c) { case RED: r = 1; break; case BLUE: r = 2; break; default: r = 3; } return r + GREEN * 10 + BLUE * 100 + B * 1000; }
