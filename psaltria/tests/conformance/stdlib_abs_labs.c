// stdlib_abs_labs: abs and labs including extremes (expected values verified against gcc, LP64)
// expect: 11123055
#include <stdlib.h>
int main() {
    long r = 0;
    r += abs(-5) + abs(5) * 10 + abs(0) * 100;
    r += labs(-1234567890123L) % 1000 * 1000;
    r += (labs(-9000000000L) == 9000000000L) * 1000000;
    r += (abs(-2147483647) == 2147483647) * 10000000;
    return (int)r;
}
