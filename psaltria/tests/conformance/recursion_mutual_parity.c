// recursion_mutual_parity: mutual recursion with forward declarations (expected values verified against gcc, LP64)
// expect: 111011
int is_odd(unsigned n);
int is_even(unsigned n) { return n == 0 ? 1 : is_odd(n - 1); }
int is_odd(unsigned n) { return n == 0 ? 0 : is_even(n - 1); }
int collatz(long n) { return n == 1 ? 0 : 1 + collatz(n % 2 ? 3 * n + 1 : n / 2); }
int main() { return is_even(100) + is_odd(77) * 10 + is_even(7) * 100 + collatz(27) * 1000; }
