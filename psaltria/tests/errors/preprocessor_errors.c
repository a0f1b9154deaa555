// Preprocessor errors.
// expect-error: 6:10: cannot find include file `does_not_exist.h`
// expect-error: 7:2: #error custom failure
// expect-error: 11:9: macro `TWO` expects 2 argument(s), got 1
#define TWO(a, b) ((a) + (b))
#include "does_not_exist.h"
#error custom failure
#if 0
#error skipped
#endif
int x = TWO(1);
