// for_empty_clauses: for loops with empty clauses, empty bodies and nested declarations (expected values verified against gcc, LP64)
// expect: 33555
int main() {
    int i = 0, s = 0;
    for (;;) { if (++i > 10) break; s += i; }
    for (i = 0; i < 5; i++) ;
    s += i * 100;
    for (int a = 0, b = 10; a < b; a += 3, b -= 1) s += 1000;
    int n = 0;
    for (; n < 3;) n++;
    return s + n * 10000;
}
