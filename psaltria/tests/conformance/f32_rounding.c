// f32_rounding: conformance test (expected values verified against gcc, LP64)
// expect: 4
int main() { float a = 0.1f, b = 0.2f; float c = a + b; double d = (double)a + (double)b; int r = 0; r += c == 0.3f; r += d != 0.3; float x = 1e8f; x = x + 1.0f; r += x == 1e8f; float big = 16777216.0f; big += 1; r += big == 16777216.0f; return r; }
