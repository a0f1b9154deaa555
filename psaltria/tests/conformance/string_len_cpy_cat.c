// string_len_cpy_cat: strlen strcpy strcat (expected values verified against gcc, LP64)
// expect: 12
// expect-output: Hello, world 12 1
// expect-output: Hello, there 9
#include <string.h>
#include <stdio.h>
int main() {
    char buf[32];
    char *r;
    strcpy(buf, "Hello");
    r = strcat(buf, ", ");
    strcat(buf, "world");
    printf("%s %d %d\n", buf, (int)strlen(buf), r == buf);
    strcpy(buf + 7, "there");
    printf("%s %d\n", buf, (int)strlen(buf + 3));
    return (int)strlen("") + (int)strlen(buf);
}
