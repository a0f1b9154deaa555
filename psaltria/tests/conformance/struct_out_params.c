// struct_out_params: returning several values through struct pointers (expected values verified against gcc, LP64)
// expect: -49087
struct MinMax { int min, max; long sum; };
void stats(const int *v, int n, struct MinMax *out) {
    int i;
    out->min = out->max = v[0];
    out->sum = 0;
    for (i = 0; i < n; i++) {
        if (v[i] < out->min) out->min = v[i];
        if (v[i] > out->max) out->max = v[i];
        out->sum += v[i];
    }
}
int main() {
    int v[6] = {4, -2, 9, 0, 7, -5};
    struct MinMax m;
    stats(v, 6, &m);
    return m.min * 10000 + m.max * 100 + (int)m.sum;
}
