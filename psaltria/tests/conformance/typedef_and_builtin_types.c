// typedef_and_builtin_types: conformance test (expected values verified against gcc, LP64)
// expect: 65845
typedef unsigned char byte; typedef int (*unused_fp)(int); typedef struct { int a; } unused_s; int main() { byte b = 300; u8 c = 255; s8 d = -1; u16 e = 65535; s16 f = -2; u32 g = 7; s64 h = -3; u64 i = 4; f32 j = 1.5f; f64 k = 2.5; bool t = 5; return b + c + d + e + f + g + h + i + (int)(j + k) + t + true + false; }
