/* mandelbrot: the Benchmarks Game's Mandelbrot set on an N x N grid over [-1.5,0.5]x[-1,1],
 * 50 iterations, escape at |z| > 2; prints the number of points in the set and a hash of the
 * bitmap's bytes. N = 400. */
#ifndef N
#define N 400
#endif

int main(void)
{
    int w = N, h = N, x, y, i, inside = 0, bits = 0, bit = 0;
    unsigned int hash = 5381;
    for (y = 0; y < h; y++) {
        double ci = 2.0 * y / h - 1.0;
        for (x = 0; x < w; x++) {
            double cr = 2.0 * x / w - 1.5, zr = 0.0, zi = 0.0, tr = 0.0, ti = 0.0;
            for (i = 0; i < 50 && tr + ti <= 4.0; i++) {
                zi = 2.0 * zr * zi + ci;
                zr = tr - ti + cr;
                tr = zr * zr;
                ti = zi * zi;
            }
            bits = bits << 1;
            if (tr + ti <= 4.0) {
                bits = bits | 1;
                inside++;
            }
            bit++;
            if (bit == 8 || x == w - 1) {
                hash = hash * 33 + (unsigned int)bits;
                bits = 0;
                bit = 0;
            }
        }
    }
    printf("%d %u\n", inside, hash);
    return 0;
}
