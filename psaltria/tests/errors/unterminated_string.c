// Unterminated string and character literals are reported where they start and
// (as in gcc) produce no token, so the declaration then lacks its initialiser.
// expect-error: 6:17: unterminated string literal
// expect-error: 7:1: expected expression, found `int`
// expect-error: 7:9: unterminated character literal
const char *s = "abc;
int c = 'x;
int ok = 1;
