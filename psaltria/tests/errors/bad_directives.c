// Unknown and malformed preprocessor directives.
// expect-error: 11:2: unknown preprocessing directive `#frobnicate`
// expect-error: 12:9: macro name must be an identifier
// expect-error: 13:2: #undef needs a macro name
// expect-error: 14:2: #endif without #if
// expect-error: 15:2: #else without #if
// expect-error: 16:10: #include expects "FILE" or <FILE>
// expect-error: 17:5: unexpected `)` in #if expression
// expect-error: 17:1: unterminated conditional directive
// expect-error: 18:1: unterminated conditional directive
#frobnicate now
#define 3 x
#undef
#endif
#else
#include 42
#if )
#if 1
