// pp_include_guard_twice: including a guarded header twice is harmless (expected values verified against gcc, LP64)
// expect: 4
#include "helpers.h"
#include "helpers.h"
#include <string.h>
#include <string.h>
int main() { return (int)strlen("four"); }
