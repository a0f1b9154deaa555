// pp_include_quotes: conformance test (expected values verified against gcc, LP64)
// expect: 28
#include "helpers.h"
int main() { return SQUARE(4) + MAX(3, 9) + helper_add(1, 2); }
