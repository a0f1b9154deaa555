/* strings: a byte-string kernel: fill a buffer, hash it, count mirrored bytes,
 * copy it, compare it; the buffers allocated by the timed code (as the Lua version's tables
 * are). L = buffer length, N = rounds. */
#ifndef N
#define N 300
#endif
#define L 4096

#include <stdlib.h>

int main(void)
{
    unsigned int h = 5381;
    int k, i, same = 0, eq = 0;
    char *buf = malloc(L), *cpy = malloc(L);
    for (k = 0; k < N; k++) {
        for (i = 0; i < L; i++)
            buf[i] = (char)('a' + (i * k + k) % 26);
        for (i = 0; i < L; i++)
            h = h * 33 + (unsigned char)buf[i];
        for (i = 0; i < L / 2; i++)
            if (buf[i] == buf[L - 1 - i])
                same++;
        for (i = 0; i < L; i++)
            cpy[i] = buf[L - 1 - i];
        i = 0;
        while (i < L && cpy[i] == buf[L - 1 - i])
            i++;
        if (i == L)
            eq++;
    }
    free(buf);
    free(cpy);
    printf("%u %d %d\n", h, same, eq);
    return 0;
}
