// switch_duffs_device: Duff's device: case labels inside a do-while (expected values verified against gcc, LP64)
// expect: 9113
void copy(int *to, int *from, int count) {
    int n = (count + 7) / 8;
    switch (count % 8) {
    case 0: do { *to++ = *from++;
    case 7:      *to++ = *from++;
    case 6:      *to++ = *from++;
    case 5:      *to++ = *from++;
    case 4:      *to++ = *from++;
    case 3:      *to++ = *from++;
    case 2:      *to++ = *from++;
    case 1:      *to++ = *from++;
            } while (--n > 0);
    }
}
int main() {
    int a[20], b[20], i, r = 0;
    for (i = 0; i < 20; i++) { a[i] = i + 1; b[i] = 0; }
    copy(b, a, 13);
    for (i = 0; i < 20; i++) r += b[i];
    return r * 100 + b[12] + b[13];
}
