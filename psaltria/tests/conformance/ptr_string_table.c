// ptr_string_table: array of char pointers, sorting strings by pointer swap (expected values verified against gcc, LP64)
// expect: 1056634
#include <string.h>
int main() {
    char *w[5] = {"pear", "apple", "fig", "banana", "cherry"};
    int i, j, r = 0;
    for (i = 0; i < 5; i++)
        for (j = i + 1; j < 5; j++)
            if (strcmp(w[i], w[j]) > 0) { char *t = w[i]; w[i] = w[j]; w[j] = t; }
    for (i = 0; i < 5; i++) r = r * 10 + (int)strlen(w[i]);
    return r + (w[0][0] == 'a') * 1000000;
}
