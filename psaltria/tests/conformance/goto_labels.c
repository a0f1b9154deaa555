// goto_labels: conformance test (expected values verified against gcc, LP64)
// expect: 10
int main() { int i = 0, s = 0; loop: s += i; i++; if (i < 5) goto loop; goto done; s = 1000; done: return s; }
