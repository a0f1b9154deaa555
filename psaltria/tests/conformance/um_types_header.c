// um_types_header: conformance test (expected values verified against gcc, LP64)
// expect: 210
#include <um_types.h>
UM_f32 scale(UM_f32 v, UM_int n) { return v * n; } int main() { UM_u8 b = 200; UM_bool ok = UM_TRUE; UM_uint u = 3; return (int)scale(1.5f, 4) + b + ok + u; }
