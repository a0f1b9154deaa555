// The address of a host function (a prototype with no definition, imported from the embedder) cannot be taken; a library function's can.
// expect-error: 8:26: cannot take the address of host function `host_add` (a prototype without a definition is an import of the host)
#include <string.h>
int host_add(int a, int b);
int main(void)
{
    size_t (*len)(const char *) = strlen;
    int (*f)(int, int) = host_add;
    return f(1, 2) + (int)len("x");
}
