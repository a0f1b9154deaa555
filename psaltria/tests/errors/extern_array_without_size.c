// An array declared extern without a size that the unit never defines has no size at all.
// expect-error: 4:12: array `nowhere` is declared without a size and never defined

extern int nowhere[];
int main(void) { return nowhere[0]; }
