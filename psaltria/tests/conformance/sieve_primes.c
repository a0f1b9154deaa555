// sieve_primes: sieve of Eratosthenes (expected values verified against gcc, LP64)
// expect: 168997
int main() {
    char comp[1000];
    int i, j, count = 0, last = 0;
    for (i = 0; i < 1000; i++) comp[i] = 0;
    for (i = 2; i * i < 1000; i++) if (!comp[i]) for (j = i * i; j < 1000; j += i) comp[j] = 1;
    for (i = 2; i < 1000; i++) if (!comp[i]) { count++; last = i; }
    return count * 1000 + last;
}
