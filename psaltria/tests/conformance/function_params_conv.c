// function_params_conv: conformance test (expected values verified against gcc, LP64)
// expect: 46
double half(double x) { return x / 2; } int sq(int x) { return x * x; } unsigned char low(unsigned char c) { return c; } int main() { return (int)(half(7) * 10) + sq(3.7) + low(258); }
