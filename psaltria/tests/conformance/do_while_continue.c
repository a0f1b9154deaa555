// do_while_continue: continue in do-while jumps to the condition (expected values verified against gcc, LP64)
// expect: 37101
int main() {
    int i = 0, s = 0, n = 0;
    do {
        i++;
        if (i % 3 == 0) continue;
        s += i;
    } while (i < 10);
    do { n++; if (n > 100) break; } while (1);
    return s * 1000 + n;
}
