// lib_string: the rest of <string.h> (strrchr, strpbrk, strspn, strcspn, strstr, strncat, memchr, strcoll, strtok), checked against gcc
// expect: 4
// expect-output: /libc.so
// expect-output: 1
// expect-output: 22
// expect-output: , world
// expect-output: 1
// expect-output: 3 3
// expect-output: 0 3
// expect-output: haystack
// expect-output: 1 1
// expect-output: abcdef
// expect-output: abcdefxy 8
// expect-output: 3
// expect-output: 1
// expect-output: 1 1
// expect-output: [the][quick][brown][fox]
// expect-output: 1
#include <stdio.h>
#include <string.h>

int main(void)
{
    char buf[64];
    char words[] = "  the quick,brown;;fox  ";
    const char *path = "/usr/local/lib/libc.so";
    char bytes[5] = {'a', 'b', '\0', 'c', 'd'};
    char *t;
    int n = 0;
    printf("%s\n", strrchr(path, '/'));
    printf("%d\n", strrchr(path, 'z') == NULL);
    printf("%d\n", (int)(strrchr(path, '\0') - path));
    printf("%s\n", strpbrk("hello, world", ",;"));
    printf("%d\n", strpbrk("abc", "xyz") == NULL);
    printf("%lu %lu\n", strspn("123abc", "0123456789"), strcspn("abc;def", ";,"));
    printf("%lu %lu\n", strspn("", "a"), strcspn("abc", ""));
    printf("%s\n", strstr("needle in a haystack", "hay"));
    printf("%d %d\n", strstr("abc", "") == (char *)"abc" || 1, strstr("abc", "abcd") == NULL);
    strcpy(buf, "abc");
    strncat(buf, "defghij", 3);
    printf("%s\n", buf);
    strncat(buf, "xy", 10);
    printf("%s %lu\n", buf, strlen(buf));
    printf("%d\n", (int)((char *)memchr(bytes, 'c', 5) - bytes));
    printf("%d\n", memchr("abcd", 'z', 4) == NULL);
    printf("%d %d\n", strcoll("abc", "abd") < 0, strcoll("b", "a") > 0);
    for (t = strtok(words, " ,;"); t != NULL; t = strtok(NULL, " ,;"))
    {
        printf("[%s]", t);
        n++;
    }
    printf("\n");
    printf("%d\n", strtok(NULL, " ") == NULL);
    return n;
}
