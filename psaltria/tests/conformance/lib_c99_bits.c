// lib_c99_bits: <stdint.h> types and limits, snprintf (truncation, the full length returned, size 0), __func__, checked against gcc
// expect: 129
// expect-output: 4 -300 4294967295 -9223372036854775808 1
// expect-output: 1 8 65535 5000000000
// expect-output: 123456: 10 7
// expect-output: 2 123456:
// expect-output: ok 2
// expect-output: who 7
#include <stdio.h>
#include <stdint.h>
#include <string.h>

static const char *who(void)
{
    return __func__;
}

static int width(void)
{
    return (int)sizeof(__func__) + (__func__ == __func__);
}

int main(void)
{
    char buf[8];
    uint8_t u8 = 250;
    int16_t s16 = -300;
    uint32_t u32 = UINT32_MAX;
    int64_t big = INT64_MIN;
    uintptr_t p = (uintptr_t)buf;
    int n;
    u8 += 10;
    printf("%d %d %u %ld %d\n", u8, s16, u32, big, p != 0);
    printf("%d %d %lu %lu\n", (int)sizeof(int8_t), (int)sizeof(uint64_t), (unsigned long)UINT16_MAX,
           (unsigned long)INT64_C(5000000000));
    n = snprintf(buf, sizeof buf, "%d:%s", 123456, "xyz");
    printf("%s %d %d\n", buf, n, (int)strlen(buf));
    n = snprintf(buf, 0, "%d", 99);
    printf("%d %s\n", n, buf);
    n = snprintf(buf, sizeof buf, "ok");
    printf("%s %d\n", buf, n);
    printf("%s %d\n", who(), width());
    return n + (int)INT8_MAX;
}
