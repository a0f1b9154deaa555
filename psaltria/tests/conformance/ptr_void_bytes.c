// ptr_void_bytes: void pointers, char access to int bytes (little-endian) (expected values verified against gcc, LP64)
// expect: 8222
int main() {
    unsigned int x = 0x11223344u;
    void *v = &x;
    unsigned char *b = (unsigned char *)v;
    int *ip = (int *)v;
    int r = b[0] + b[1] * 2 + b[3] * 3;
    b[0] = 0xff;
    r += (*ip == 0x112233ff);
    r += sizeof(void *) * 1000;
    return r;
}
