// conv_int_to_float_rounding: integer to float conversions round to nearest (expected values verified against gcc, LP64)
// expect: 31
int main() {
    float f = 16777217;
    double d = 9007199254740993L;
    float g = 2147483647;
    long back = (long)g;
    return (f == 16777216.0f) + (d == 9007199254740992.0) * 2 + (back == 2147483648L) * 4
         + ((float)0.1 != 0.1) * 8 + ((double)(float)0.5 == 0.5) * 16;
}
