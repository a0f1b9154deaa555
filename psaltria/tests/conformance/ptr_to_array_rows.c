// ptr_to_array_rows: pointer to array rows: int (*p)[3] (expected values verified against gcc, LP64)
// expect: 624652
int m[3][3] = {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}};
int sum_row(int (*row)[3]) { return (*row)[0] + (*row)[1] + (*row)[2]; }
int main() {
    int (*p)[3] = m;
    int r = p[1][2] * 100;
    p++;
    r += (*p)[0] * 10;
    r += sum_row(&m[2]) * 1000;
    r += (int)sizeof(*p);
    return r + (int)(&m[2][0] - &m[0][0]) * 100000;
}
