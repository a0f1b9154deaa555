/* assert.h -- psaltria built-in header: a failed assertion traps, naming the expression and its
 * place. Unlike a guard, it may be included again with NDEBUG changed (C89 4.2). */
#undef assert
#ifdef NDEBUG
#define assert(e) ((void)0)
#else
void __psaltria_assert_fail(const char *expr, const char *file, int line);
#define assert(e) ((e) ? (void)0 : __psaltria_assert_fail(#e, __FILE__, __LINE__))
#endif
