// An unterminated block comment is reported where it starts.
// expect-error: 4:12: unterminated comment
int x = 1;
int y = 2; /* never closed
int z = 3;
