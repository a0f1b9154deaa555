// struct_global_array: global array of structs with strings, lookup by name (expected values verified against gcc, LP64)
// expect: 64339
#include <string.h>
struct Entry { const char *name; int value; };
struct Entry table[] = {{"one", 1}, {"two", 2}, {"three", 3}, {"four", 4}};
int lookup(const char *n) {
    int i;
    for (i = 0; i < (int)(sizeof table / sizeof table[0]); i++)
        if (strcmp(table[i].name, n) == 0) return table[i].value;
    return -1;
}
int main() { return lookup("three") * 100 + lookup("four") * 10 + lookup("five") + (int)sizeof(table) * 1000; }
