// Unterminated string and character literals are reported where they start; the
// literal swallows the rest of its line, so the `;` is then missing too.
// expect-error: 7:17: unterminated string literal
// expect-error: 7:23: expected `;`, found `int`
// expect-error: 8:9: unterminated character literal
// expect-error: 8:13: expected `;`, found `int`
const char *s = "abc;
int c = 'x;
int ok = 1;
