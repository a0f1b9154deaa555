// ptr_postinc_copy: *p++ = *q++ idioms, pre/post increment on pointers (expected values verified against gcc, LP64)
// expect: 7136
int main() {
    char src[] = "abcdef";
    char dst[8];
    char *p = dst, *q = src;
    while ((*p++ = *q++) != 0) ;
    int r = (int)(p - dst) * 1000;
    p = dst + 5;
    r += *p-- - 'a';
    r += (*--p - 'a') * 10;
    r += *++p == 'e';
    return r + (dst[6] == 0) * 100;
}
