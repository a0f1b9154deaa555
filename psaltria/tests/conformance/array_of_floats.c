// array_of_floats: conformance test (expected values verified against gcc, LP64)
// expect: 500
float w[4] = { 0.5f, 1.25f, 2.0f, -1.0f }; int main() { float s = 0; for (int i = 0; i < 4; i++) s += w[i] * (i + 1); return (int)(s * 100); }
