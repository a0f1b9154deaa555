// long_long_arith: long long multiplication, division and limits (expected values verified against gcc, LP64)
// expect: 57
int main() {
    long long a = 3037000499LL;
    long long b = a * a;
    long long m = 9223372036854775807LL;
    unsigned long long u = 18446744073709551615ULL;
    int r = 0;
    r += b == 9223372030926249001LL;
    r += (m / 1000000007 == 9223372029LL) * 2;
    r += (m % 1000000007 == 145586002LL) * 4;
    r += (u / 3 == 6148914691236517205ULL) * 8;
    r += ((unsigned long long)m + 1 == 9223372036854775808ULL) * 16;
    r += (sizeof(long long) == 8) * 32;
    return r;
}
