// char_array_2d: two-dimensional char arrays of strings (expected values verified against gcc, LP64)
// expect: 321083384
#include <string.h>
char names[4][8] = {"ann", "bob", "carol", "dan"};
int main() {
    char grid[3][4] = {"ab", "cde", ""};
    int r = 0, i;
    for (i = 0; i < 4; i++) r = r * 10 + (int)strlen(names[i]);
    r += names[2][4] * 10000;
    r += (grid[2][0] == 0) + grid[1][2] * 0 + (int)strlen(grid[1]) * 10;
    return r + (int)sizeof(names) * 10000000;
}
