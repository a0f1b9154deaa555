// recursion_ackermann: conformance test (expected values verified against gcc, LP64)
// expect: 9
int ack(int m, int n) { if (m == 0) return n + 1; if (n == 0) return ack(m - 1, 1); return ack(m - 1, ack(m, n - 1)); } int main() { return ack(2, 3); }
