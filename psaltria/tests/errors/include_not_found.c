// Include files that cannot be found, quoted and angle-bracketed; compilation
// continues after each.
// expect-error: 6:10: cannot find include file `nowhere.h`
// expect-error: 7:10: cannot find include file `sys/none.h`
// expect-error: 8:25: use of undeclared identifier `from_nowhere`
#include "nowhere.h"
#include <sys/none.h>
int main(void) { return from_nowhere; }
