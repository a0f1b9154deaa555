// nested_loops_labels: break/continue affect only the innermost loop, three levels deep (expected values verified against gcc, LP64)
// expect: 2968
int main() {
    int i, j, k, r = 0;
    for (i = 0; i < 4; i++) {
        if (i == 2) continue;
        for (j = 0; j < 4; j++) {
            if (j > i) break;
            k = 0;
            while (1) {
                if (++k > 3) break;
                if (k == 2) continue;
                r += i * 100 + j * 10 + k;
            }
        }
    }
    return r;
}
